// Position estimator (spec §9): T-E1 exact tracking, T-E2 Riccati fixed point and NIS, T-E3 GPS
// outage, delayed (buffered) fixes, altitude fixes, the bias state and the acceleration helpers.
#include "rotorlab/estimation/position_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "rotorlab/core/rng.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

constexpr double kDt = 0.01;   // outer loop
constexpr int kGpsEvery = 10;  // 10 Hz

// Truth of a point mass under piecewise-constant acceleration: exact ZOH kinematics.
struct Truth {
  Vec3 p = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  void Step(const Vec3& a, double dt) {
    p += dt * v + 0.5 * dt * dt * a;
    v += dt * a;
  }
};

Vec3 SinusoidalAcceleration(double t) {
  return {std::sin(1.3 * t), 0.7 * std::cos(0.4 * t) - 0.2, 0.2 * std::sin(2.0 * t + 0.5) + 0.1};
}

Vec3 GaussianVec(Rng& rng, const Vec3& sigma) {
  return {sigma.x() * rng.Gaussian(), sigma.y() * rng.Gaussian(), sigma.z() * rng.Gaussian()};
}

// ---- an independent two-state filter for the reference values ----
struct Kf2 {
  Eigen::Matrix2d P;
  double q = 0.0;
  void Predict(double dt) {
    Eigen::Matrix2d F;
    F << 1.0, dt, 0.0, 1.0;
    Eigen::Matrix2d Q;
    Q << dt * dt * dt * dt / 4.0, dt * dt * dt / 2.0, dt * dt * dt / 2.0, dt * dt;
    P = F * P * F.transpose() + q * Q;
  }
  Eigen::Vector2d Update(double r) {  // returns the gain
    const double S = P(0, 0) + r;
    const Eigen::Vector2d K = P.col(0) / S;
    Eigen::Matrix2d IKH = Eigen::Matrix2d::Identity();
    IKH.col(0) -= K;
    P = IKH * P;
    return K;
  }
};

// Posterior fixed point of the periodic Riccati recursion "predict `steps` times, update once".
Eigen::Matrix2d PeriodicRiccatiFixedPoint(double q, double dt, int steps, double r) {
  Kf2 kf{Eigen::Matrix2d::Identity(), q};
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Matrix2d before = kf.P;
    for (int k = 0; k < steps; ++k) kf.Predict(dt);
    kf.Update(r);
    if ((kf.P - before).cwiseAbs().maxCoeff() <= 1e-16 * kf.P.cwiseAbs().maxCoeff()) break;
  }
  return kf.P;
}

double MaxRelativeDifference(const Eigen::Matrix2d& a, const Eigen::Matrix2d& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// ---------------------------------------------------------------- T-E1

TEST(PositionEstimatorTE1, NoiseFreeTracksArbitraryAccelerationExactly) {
  for (const bool with_bias : {false, true}) {
    SCOPED_TRACE(with_bias ? "bias state" : "two states");
    PositionEstimatorParams params;
    params.estimate_accel_bias = with_bias;
    PositionEstimator pe(params);
    Truth truth{Vec3(1.0, -2.0, 3.0), Vec3(0.5, -0.3, 0.2)};
    pe.Initialize(truth.p, truth.v, 0.0);
    double max_p = 0.0, max_v = 0.0;
    for (int k = 0; k < 3000; ++k) {
      const Vec3 a = SinusoidalAcceleration(k * kDt);
      pe.Predict(a, kDt);
      truth.Step(a, kDt);
      if ((k + 1) % kGpsEvery == 0) {
        ASSERT_EQ(pe.CorrectPosition(truth.p, pe.time()), FixStatus::kApplied);
        EXPECT_LT(pe.last_innovation(0).innovation_m, 1e-9);
      }
      max_p = std::max(max_p, (pe.p_W() - truth.p).cwiseAbs().maxCoeff());
      max_v = std::max(max_v, (pe.v_W() - truth.v).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(max_p, 1e-9);
    EXPECT_LT(max_v, 1e-9);
    EXPECT_LT(pe.accel_bias_W().cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(PositionEstimatorTE1, FirstFixInitialisesExactlyFromRest) {
  PositionEstimator pe;
  EXPECT_FALSE(pe.initialized());
  EXPECT_FALSE(pe.estimate().has_value());
  Truth truth{Vec3(0.3, 0.2, 1.0), Vec3::Zero()};
  ASSERT_EQ(pe.CorrectPosition(truth.p, 0.0), FixStatus::kApplied);
  ASSERT_TRUE(pe.initialized());
  const PositionEstimate e0 = *pe.estimate();
  EXPECT_EQ(e0.p_W, truth.p);
  EXPECT_EQ(e0.v_W, Vec3::Zero());
  const PositionEstimatorParams& p = pe.params();
  for (int c = 0; c < 3; ++c) {
    EXPECT_DOUBLE_EQ(pe.axis_covariance(c)(0, 0), p.gps_sigma_m[c] * p.gps_sigma_m[c]);
    EXPECT_DOUBLE_EQ(pe.axis_covariance(c)(1, 1), 0.01);
    EXPECT_EQ(pe.axis_covariance(c)(0, 1), 0.0);
    EXPECT_EQ(pe.axis_covariance(c)(2, 2), 0.0);  // no bias state
    EXPECT_DOUBLE_EQ(e0.sigma_p_m[c], p.gps_sigma_m[c]);
    EXPECT_FALSE(pe.last_innovation(c).valid);  // initialising is not an update
  }
  double max_err = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 a = SinusoidalAcceleration(k * kDt);
    pe.Predict(a, kDt);
    truth.Step(a, kDt);
    if ((k + 1) % kGpsEvery == 0) pe.CorrectPosition(truth.p, pe.time());
    max_err = std::max(max_err, (pe.p_W() - truth.p).norm() + (pe.v_W() - truth.v).norm());
  }
  EXPECT_LT(max_err, 1e-9);
}

TEST(PositionEstimator, NoEstimateBeforeEveryAxisHasAFix) {
  PositionEstimator pe;
  pe.Predict(Vec3(1.0, 2.0, 3.0), kDt);
  EXPECT_FALSE(pe.initialized());
  EXPECT_EQ(pe.p_W(), Vec3::Zero());  // inputs before the first fix are not integrated
  ASSERT_EQ(pe.CorrectAltitude(2.5, pe.time()), FixStatus::kApplied);
  EXPECT_TRUE(pe.axis_initialized(2));
  EXPECT_FALSE(pe.axis_initialized(0));
  EXPECT_FALSE(pe.initialized());
  EXPECT_FALSE(pe.estimate().has_value());
  EXPECT_DOUBLE_EQ(pe.axis_covariance(2)(0, 0), 0.02 * 0.02);  // the altimeter's σ
}

// ---------------------------------------------------------------- T-E2

// With a fix on every predict step, the steady state is the alpha-beta filter of Kalata (1984):
// tracking index λ = σ_a T²/σ_m, α = −(λ² + 8λ − (λ+4)√(λ²+8λ))/8, β = (λ² + 4λ − λ√(λ²+8λ))/4,
// P⁺ = σ_m² [[α, β/T], [β/T, β(α − β/2)/((1 − α) T²)]].
TEST(PositionEstimatorTE2, CovarianceConvergesToClosedFormAlphaBetaSteadyState) {
  const double T = 0.1;
  PositionEstimatorParams params;
  PositionEstimator pe(params);
  Rng rng(11);
  pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), 0.0);
  for (int k = 0; k < 3000; ++k) {
    pe.Predict(Vec3::Zero(), T);
    pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), pe.time());
  }
  const double sigma_a = std::sqrt(params.accel_noise_intensity());
  for (int c = 0; c < 3; ++c) {
    const double sm = params.gps_sigma_m[c];
    const double lambda = sigma_a * T * T / sm;
    const double r = std::sqrt(lambda * lambda + 8.0 * lambda);
    const double alpha = -(lambda * lambda + 8.0 * lambda - (lambda + 4.0) * r) / 8.0;
    const double beta = (lambda * lambda + 4.0 * lambda - lambda * r) / 4.0;
    Eigen::Matrix2d expected;
    expected << alpha, beta / T, beta / T, beta * (alpha - beta / 2.0) / ((1.0 - alpha) * T * T);
    expected *= sm * sm;
    const Eigen::Matrix2d P = pe.axis_covariance(c).topLeftCorner<2, 2>();
    EXPECT_LT(MaxRelativeDifference(P, expected), 1e-9) << "axis " << c << "\n" << P;
    EXPECT_LT(MaxRelativeDifference(
                  P, PeriodicRiccatiFixedPoint(params.accel_noise_intensity(), T, 1, sm * sm)),
              1e-9);
  }
}

TEST(PositionEstimatorTE2, CovarianceConvergesToPeriodicRiccatiFixedPointAtDefaultRates) {
  PositionEstimatorParams params;
  PositionEstimator pe(params);
  Rng rng(12);
  pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), 0.0);
  for (int k = 0; k < 100 * 60; ++k) {  // 60 s
    pe.Predict(Vec3::Zero(), kDt);
    if ((k + 1) % kGpsEvery == 0)
      pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), pe.time());
  }
  for (int c = 0; c < 3; ++c) {
    const double r = params.gps_sigma_m[c] * params.gps_sigma_m[c];
    const Eigen::Matrix2d expected =
        PeriodicRiccatiFixedPoint(params.accel_noise_intensity(), kDt, kGpsEvery, r);
    const Eigen::Matrix2d P = pe.axis_covariance(c).topLeftCorner<2, 2>();
    EXPECT_LT(MaxRelativeDifference(P, expected), 1e-9) << "axis " << c << "\n" << P;
    // The fixed point is one: one more period maps it onto itself.
    Kf2 kf{expected, params.accel_noise_intensity()};
    for (int k = 0; k < kGpsEvery; ++k) kf.Predict(kDt);
    kf.Update(r);
    EXPECT_LT(MaxRelativeDifference(kf.P, expected), 1e-12);
    EXPECT_LT(expected(0, 0), r);  // fusing beats the GPS alone
  }
}

// Wilson–Hilferty interval (two-sided, normal quantile z) of the mean of n χ²(1) samples.
std::pair<double, double> ChiSquareMeanInterval(int n, double z = 1.959963984540054) {
  const double a = 2.0 / (9.0 * n);
  return {std::pow(1.0 - a - z * std::sqrt(a), 3), std::pow(1.0 - a + z * std::sqrt(a), 3)};
}

// When the truth matches the filter's noise model (white accelerometer noise of intensity q_a held
// over each step, Gaussian GPS noise), the innovations are white and ν²/S is χ²(1): the mean NIS
// lies in the 95% interval of the mean of n χ²(1) samples.
TEST(PositionEstimatorTE2, MeanNisWithinChiSquareBoundsWhenTheModelHolds) {
  PositionEstimatorParams params;
  PositionEstimator pe(params);
  Rng rng(2024);
  const double sigma_a = std::sqrt(params.accel_noise_intensity());
  pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), 0.0);
  const int burn_in = 50;
  const int fixes = 4000;
  double nis_sum = 0.0;
  int n = 0;
  for (int f = 0; f < burn_in + fixes; ++f) {
    for (int k = 0; k < kGpsEvery; ++k) {
      pe.Predict(GaussianVec(rng, Vec3::Constant(sigma_a)), kDt);  // truth at rest
    }
    ASSERT_EQ(pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), pe.time()),
              FixStatus::kApplied);
    if (f >= burn_in) {
      nis_sum += pe.last_nis().sum();
      n += 3;
    }
  }
  const auto [lo, hi] = ChiSquareMeanInterval(n);
  const double mean = nis_sum / n;
  EXPECT_GT(mean, lo);
  EXPECT_LT(mean, hi);
}

// With GPS noise only (truth at rest, a perfect accelerometer) q_a overstates the prediction error
// and the filter is slightly conservative: E[NIS] = (Σ⁻11 + σ²)/S < 1, with Σ the actual error
// covariance of the steady-state filter (a Lyapunov recursion with the filter's own gains and no
// process noise). The innovations are then nearly white, so the mean NIS lies in E times the 99%
// χ² interval.
double ExpectedNisGpsNoiseOnly(double q, double r) {
  Kf2 kf{PeriodicRiccatiFixedPoint(q, kDt, kGpsEvery, r), q};
  Eigen::Matrix2d F;
  F << 1.0, kGpsEvery * kDt, 0.0, 1.0;
  Eigen::Matrix2d sigma = Eigen::Matrix2d::Zero();
  double expected = 0.0;
  for (int i = 0; i < 1000; ++i) {  // Σ contracts by ~(1 − α)² per period
    for (int k = 0; k < kGpsEvery; ++k) kf.Predict(kDt);
    const double S = kf.P(0, 0) + r;
    const Eigen::Vector2d K = kf.Update(r);
    sigma = F * sigma * F.transpose();
    expected = (sigma(0, 0) + r) / S;
    Eigen::Matrix2d IKH = Eigen::Matrix2d::Identity();
    IKH.col(0) -= K;
    sigma = IKH * sigma * IKH.transpose() + r * K * K.transpose();
  }
  return expected;
}

TEST(PositionEstimatorTE2, GpsNoiseOnlyMeanNisMatchesTheSuboptimalFilterExpectation) {
  PositionEstimatorParams params;
  PositionEstimator pe(params);
  Rng rng(7);
  pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), 0.0);
  Vec3 nis_sum = Vec3::Zero();
  int n = 0;
  for (int f = 0; f < 8050; ++f) {
    for (int k = 0; k < kGpsEvery; ++k) pe.Predict(Vec3::Zero(), kDt);
    pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), pe.time());
    if (f >= 50) {
      nis_sum += pe.last_nis();
      ++n;
    }
  }
  const auto [lo, hi] = ChiSquareMeanInterval(n, 2.5758293035489);
  for (int c = 0; c < 3; ++c) {
    const double r = params.gps_sigma_m[c] * params.gps_sigma_m[c];
    const double expected = ExpectedNisGpsNoiseOnly(params.accel_noise_intensity(), r);
    EXPECT_LT(expected, 1.0);
    EXPECT_GT(expected, 0.9);
    const double mean = nis_sum[c] / n;
    EXPECT_GT(mean, expected * lo) << "axis " << c << ", expected " << expected;
    EXPECT_LT(mean, expected * hi) << "axis " << c << ", expected " << expected;
  }
}

// ---------------------------------------------------------------- T-E3

// During an outage P11 follows P⁻ = F P Fᵀ + Q iterated, in closed form after n steps:
//   P11(n) = P11 + 2nΔ P12 + (nΔ)² P22 + q_a Δ⁴ n(4n² − 1)/12.
TEST(PositionEstimatorTE3, OutageCovarianceGrowsAsPredictedAndShrinksAtTheNextFix) {
  PositionEstimatorParams params;
  PositionEstimator pe(params);
  Rng rng(3);
  pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), 0.0);
  for (int k = 0; k < 3000; ++k) {
    pe.Predict(Vec3::Zero(), kDt);
    if ((k + 1) % kGpsEvery == 0)
      pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), pe.time());
  }
  std::array<Eigen::Matrix3d, 3> P0;
  for (int c = 0; c < 3; ++c) P0[c] = pe.axis_covariance(c);
  const double q = params.accel_noise_intensity();
  const int outage = 500;  // 5 s
  double previous = pe.sigma_p_m().x();
  for (int n = 1; n <= outage; ++n) {
    pe.Predict(Vec3::Zero(), kDt);
    for (int c = 0; c < 3; ++c) {
      const double nd = n * kDt;
      const double expected = P0[c](0, 0) + 2.0 * nd * P0[c](0, 1) + nd * nd * P0[c](1, 1) +
                              q * std::pow(kDt, 4) * n * (4.0 * n * n - 1.0) / 12.0;
      ASSERT_NEAR(pe.axis_covariance(c)(0, 0), expected, 1e-12 * expected) << "n = " << n;
    }
    EXPECT_GT(pe.sigma_p_m().x(), previous);
    previous = pe.sigma_p_m().x();
  }
  const double before = pe.axis_covariance(0)(0, 0);
  const double r = params.gps_sigma_m.x() * params.gps_sigma_m.x();
  ASSERT_GT(before, r);
  pe.CorrectPosition(GaussianVec(rng, params.gps_sigma_m), pe.time());
  const double after = pe.axis_covariance(0)(0, 0);
  EXPECT_NEAR(after, before * r / (before + r), 1e-15);
  EXPECT_LT(after, r);
}

// ---------------------------------------------------------------- delayed fixes

void ExpectSameFilter(const PositionEstimator& a, const PositionEstimator& b, double tol) {
  for (int c = 0; c < 3; ++c) {
    ASSERT_EQ(a.axis_initialized(c), b.axis_initialized(c));
    EXPECT_LE((a.axis_state(c) - b.axis_state(c)).cwiseAbs().maxCoeff(), tol) << "axis " << c;
    EXPECT_LE((a.axis_covariance(c) - b.axis_covariance(c)).cwiseAbs().maxCoeff(), tol)
        << "axis " << c;
  }
}

// A fix measured at t_m and delivered L steps later gives, once processed, exactly the filter that
// took it at t_m and then predicted with the same inputs.
TEST(PositionEstimatorDelayed, BufferedUpdateEqualsUndelayedUpdate) {
  for (const int latency : {1, 5, 10, 37, kPositionHistorySteps}) {
    SCOPED_TRACE(latency);
    PositionEstimatorParams params;
    params.estimate_accel_bias = latency == 5;  // the replay carries the bias state too
    PositionEstimator delayed(params), direct(params);
    Rng rng(100 + latency);
    Truth truth{Vec3(0.5, -1.0, 2.0), Vec3::Zero()};
    std::vector<std::pair<double, Vec3>> pending;  // (t_m, fix) waiting for delivery
    int delivered = 0;
    int compared = 0;
    const int steps = 1500;
    for (int k = 0; k < steps; ++k) {
      if (k % kGpsEvery == 0 && k < steps - kPositionHistorySteps - 1) {
        const Vec3 fix = truth.p + GaussianVec(rng, params.gps_sigma_m);
        ASSERT_EQ(direct.CorrectPosition(fix, direct.time()), FixStatus::kApplied);
        pending.emplace_back(delayed.time(), fix);
      }
      // Deliver what was measured `latency` steps ago.
      while (!pending.empty() && pending.front().first <= delayed.time() - latency * kDt + 1e-9) {
        ASSERT_EQ(delayed.CorrectPosition(pending.front().second, pending.front().first),
                  FixStatus::kApplied);
        pending.erase(pending.begin());
        ++delivered;
        // Once both hold the same fixes (always for latency < the GPS period) they agree.
        if (pending.empty()) {
          ExpectSameFilter(delayed, direct, 1e-12);
          EXPECT_LT((delayed.last_nis() - direct.last_nis()).cwiseAbs().maxCoeff(), 1e-12)
              << "the NIS is that of the fix at t_m";
          ++compared;
        }
      }
      const Vec3 a = SinusoidalAcceleration(k * kDt);
      const Vec3 a_meas = a + GaussianVec(rng, Vec3::Constant(0.05));
      delayed.Predict(a_meas, kDt);
      direct.Predict(a_meas, kDt);
      truth.Step(a, kDt);
    }
    EXPECT_GT(delivered, 140);
    EXPECT_TRUE(pending.empty());
    EXPECT_GT(compared, 0);
    ExpectSameFilter(delayed, direct, 1e-12);
  }
}

// The first fix may itself be late: the filter initialises at t_m and re-propagates the inputs it
// stored before it had an estimate.
TEST(PositionEstimatorDelayed, DelayedFirstFixInitialisesInThePast) {
  PositionEstimator delayed, direct;
  const Vec3 fix(1.0, 2.0, 3.0);
  direct.CorrectPosition(fix, 0.0);
  for (int k = 0; k < 8; ++k) {
    const Vec3 a = SinusoidalAcceleration(k * kDt);
    delayed.Predict(a, kDt);
    direct.Predict(a, kDt);
  }
  EXPECT_FALSE(delayed.initialized());
  ASSERT_EQ(delayed.CorrectPosition(fix, 0.0), FixStatus::kApplied);
  EXPECT_TRUE(delayed.initialized());
  ExpectSameFilter(delayed, direct, 0.0);
}

// GPS with latency interleaved with an undelayed altimeter: arrival order differs from measurement
// order, yet the result equals taking every fix at its measurement time.
TEST(PositionEstimatorDelayed, OutOfOrderFixesEqualTimeOrderedProcessing) {
  PositionEstimator delayed, ordered;
  Rng rng(5);
  Truth truth{Vec3(0.0, 0.0, 1.0), Vec3::Zero()};
  const int latency = 7;
  std::vector<std::pair<double, Vec3>> pending;
  for (int k = 0; k < 800; ++k) {
    const double t = delayed.time();
    if (k % kGpsEvery == 0) {
      const Vec3 fix = truth.p + GaussianVec(rng, Vec3(0.1, 0.1, 0.15));
      ordered.CorrectPosition(fix, t);
      pending.emplace_back(t, fix);
    }
    if (k % 2 == 0) {  // 50 Hz LiDAR
      const double z = truth.p.z() + 0.02 * rng.Gaussian();
      const FixStatus s = delayed.CorrectAltitude(z, t);
      // Before the first GPS fix arrives the altimeter alone initialises z.
      ASSERT_EQ(s, FixStatus::kApplied);
      ordered.CorrectAltitude(z, t);
    }
    while (!pending.empty() && pending.front().first <= t - latency * kDt + 1e-9) {
      ASSERT_EQ(delayed.CorrectPosition(pending.front().second, pending.front().first),
                FixStatus::kApplied);
      pending.erase(pending.begin());
      ExpectSameFilter(delayed, ordered, 1e-12);
    }
    const Vec3 a = SinusoidalAcceleration(k * kDt);
    delayed.Predict(a, kDt);
    ordered.Predict(a, kDt);
    truth.Step(a, kDt);
  }
}

TEST(PositionEstimatorDelayed, FixOutsideTheHistoryIsDropped) {
  PositionEstimator pe;
  pe.CorrectPosition(Vec3::Zero(), 0.0);
  for (int k = 0; k < kPositionHistorySteps + 10; ++k) pe.Predict(Vec3::Zero(), kDt);
  EXPECT_EQ(pe.history_steps(), kPositionHistorySteps);
  const double oldest = pe.time() - kPositionHistorySteps * kDt;
  const PositionEstimator before = pe;
  EXPECT_EQ(pe.CorrectPosition(Vec3::Ones(), oldest - kDt), FixStatus::kTooOld);
  EXPECT_EQ(pe.CorrectPosition(Vec3::Ones(), pe.time() + kDt), FixStatus::kInFuture);
  EXPECT_EQ(pe.CorrectPosition(Vec3(NAN, 0.0, 0.0), pe.time()), FixStatus::kInvalid);
  EXPECT_EQ(pe.CorrectPosition(Vec3::Ones(), Vec3(0.1, 0.0, 0.1), pe.time()), FixStatus::kInvalid);
  EXPECT_EQ(pe.CorrectAxis(3, 1.0, 0.1, pe.time()), FixStatus::kInvalid);
  EXPECT_EQ(pe.CorrectPosition(Vec3::Ones(), std::nan("")), FixStatus::kTooOld);
  ExpectSameFilter(pe, before, 0.0);
  EXPECT_EQ(pe.CorrectPosition(Vec3::Ones(), oldest), FixStatus::kApplied);  // just reachable
}

TEST(PositionEstimatorDelayed, FixInsideAStepIsTakenAtThatStepsStart) {
  PositionEstimator a, b;
  a.CorrectPosition(Vec3::Zero(), 0.0);
  b.CorrectPosition(Vec3::Zero(), 0.0);
  for (int k = 0; k < 20; ++k) {
    a.Predict(Vec3(0.1, 0.0, 0.0), kDt);
    b.Predict(Vec3(0.1, 0.0, 0.0), kDt);
  }
  const double t_step = 12 * kDt;
  ASSERT_EQ(a.CorrectPosition(Vec3(0.3, 0.1, 0.0), t_step + 0.6 * kDt), FixStatus::kApplied);
  ASSERT_EQ(b.CorrectPosition(Vec3(0.3, 0.1, 0.0), t_step), FixStatus::kApplied);
  ExpectSameFilter(a, b, 0.0);
}

TEST(PositionEstimatorDelayed, StepAcceptsALimitedNumberOfFixesPerAxis) {
  PositionEstimator pe;
  for (int i = 0; i < kMaxFixesPerAxisStep; ++i) {
    EXPECT_EQ(pe.CorrectAltitude(1.0, 0.0), FixStatus::kApplied);
  }
  EXPECT_EQ(pe.CorrectAltitude(1.0, 0.0), FixStatus::kTooManyFixes);
  EXPECT_EQ(pe.CorrectPosition(Vec3::Ones(), 0.0), FixStatus::kTooManyFixes);
  EXPECT_FALSE(pe.axis_initialized(0));  // all three axes or none
  pe.Predict(Vec3::Zero(), kDt);
  EXPECT_EQ(pe.CorrectAltitude(1.0, pe.time()), FixStatus::kApplied);
}

// ---------------------------------------------------------------- altitude, bias, misc

TEST(PositionEstimator, AltitudeFixIsAScalarKalmanUpdateWithTheLidarSigma) {
  PositionEstimator pe;
  pe.CorrectPosition(Vec3(0.0, 0.0, 1.0), 0.0);
  for (int k = 0; k < 5; ++k) pe.Predict(Vec3(0.0, 0.0, 0.2), kDt);
  const Eigen::Matrix3d P = pe.axis_covariance(2);
  const Eigen::Vector3d x = pe.axis_state(2);
  const Eigen::Matrix3d Px = pe.axis_covariance(0);
  const double z = 1.05, r = 0.02 * 0.02;
  ASSERT_EQ(pe.CorrectAltitude(z, pe.time()), FixStatus::kApplied);
  const double S = P(0, 0) + r;
  EXPECT_NEAR(pe.axis_state(2)(0), x(0) + P(0, 0) / S * (z - x(0)), 1e-15);
  EXPECT_NEAR(pe.axis_state(2)(1), x(1) + P(1, 0) / S * (z - x(0)), 1e-15);
  EXPECT_NEAR(pe.axis_covariance(2)(0, 0), P(0, 0) * r / S, 1e-13 * r);
  EXPECT_NEAR(pe.last_innovation(2).variance_m2, S, 1e-13 * S);
  EXPECT_EQ(pe.axis_covariance(0), Px);  // x untouched
}

TEST(PositionEstimator, BiasStateLearnsAConstantAccelerometerBias) {
  PositionEstimatorParams params;
  params.estimate_accel_bias = true;
  PositionEstimator pe(params);
  const Vec3 bias(0.1, -0.05, 0.2);
  Truth truth{Vec3(1.0, 1.0, 1.0), Vec3::Zero()};
  pe.CorrectPosition(truth.p, 0.0);
  EXPECT_DOUBLE_EQ(pe.axis_covariance(0)(2, 2), 0.01);
  for (int k = 0; k < 6000; ++k) {
    const Vec3 a = SinusoidalAcceleration(k * kDt);
    pe.Predict(a + bias, kDt);
    truth.Step(a, kDt);
    if ((k + 1) % kGpsEvery == 0) pe.CorrectPosition(truth.p, pe.time());
  }
  // Noise-free fixes: the errors decay ~7x every 10 s (measured 2e-8 at 60 s).
  EXPECT_LT((pe.accel_bias_W() - bias).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((pe.p_W() - truth.p).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((pe.v_W() - truth.v).cwiseAbs().maxCoeff(), 1e-5);

  // Without the bias state the same bias leaves a lasting velocity error.
  PositionEstimator plain;
  Truth t2{Vec3(1.0, 1.0, 1.0), Vec3::Zero()};
  plain.CorrectPosition(t2.p, 0.0);
  for (int k = 0; k < 6000; ++k) {
    plain.Predict(bias, kDt);
    t2.Step(Vec3::Zero(), kDt);
    if ((k + 1) % kGpsEvery == 0) plain.CorrectPosition(t2.p, plain.time());
  }
  EXPECT_GT((plain.v_W() - t2.v).cwiseAbs().maxCoeff(), 0.1);
}

TEST(PositionEstimator, DiscreteModelMatchesTheSpec) {
  PositionEstimatorParams params;
  params.estimate_accel_bias = true;
  params.accel_bias_walk_mps2_per_sqrt_s = 0.003;
  const PositionEstimator pe(params);
  const double d = 0.02, q = 0.01;  // (2 * 0.05)^2
  const PositionEstimator::AxisModel m = pe.DiscreteAxisModel(d);
  Eigen::Matrix3d F, Q;
  F << 1, d, -d * d / 2, 0, 1, -d, 0, 0, 1;
  Q << q * std::pow(d, 4) / 4, q * std::pow(d, 3) / 2, 0, q * std::pow(d, 3) / 2, q * d * d, 0, 0,
      0, 0.003 * 0.003 * d;
  EXPECT_LT((m.F - F).cwiseAbs().maxCoeff(), 1e-18);
  EXPECT_LT((m.G - Eigen::Vector3d(d * d / 2, d, 0)).cwiseAbs().maxCoeff(), 1e-18);
  EXPECT_LT((m.Q - Q).cwiseAbs().maxCoeff(), 1e-20);
  // The bias state couples in with the sign of a_true = a_meas − b.
  const PositionEstimator plain;
  EXPECT_EQ(plain.DiscreteAxisModel(d).F(0, 2), 0.0);
  EXPECT_EQ(plain.DiscreteAxisModel(d).Q(2, 2), 0.0);
}

TEST(PositionEstimator, ResetForgetsEverything) {
  PositionEstimator pe;
  pe.CorrectPosition(Vec3::Ones(), 0.0);
  pe.Predict(Vec3::Ones(), kDt);
  pe.Reset(2.0);
  EXPECT_FALSE(pe.initialized());
  EXPECT_EQ(pe.time(), 2.0);
  EXPECT_EQ(pe.history_steps(), 0);
  EXPECT_EQ(pe.p_W(), Vec3::Zero());
  EXPECT_EQ(pe.CorrectPosition(Vec3::Ones(), 1.99), FixStatus::kTooOld);
}

TEST(PositionEstimator, RejectsInvalidParamsAndSteps) {
  PositionEstimatorParams bad;
  bad.gps_sigma_m.y() = -0.1;
  EXPECT_THROW(PositionEstimator{bad}, std::invalid_argument);
  PositionEstimator pe;
  EXPECT_THROW(pe.Predict(Vec3::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(pe.Predict(Vec3::Zero(), std::nan("")), std::invalid_argument);
}

// ---------------------------------------------------------------- acceleration helpers

TEST(AccelerationHelpers, ImuAccelerationRecoversTheWorldAcceleration) {
  const double g = 9.81;
  EXPECT_LT(WorldAccelerationFromImu(Vec3::Zero(), Vec3(0.0, 0.0, g), g).norm(), 1e-15);
  // f_B = Rᵀ (a_W + g e3) for any attitude.
  const Vec3 euler(0.3, -0.2, 2.5), a_W(0.4, -1.1, 0.7);
  const Vec3 f_B = RotationZYX(euler).transpose() * (a_W + Vec3(0.0, 0.0, g));
  EXPECT_LT((WorldAccelerationFromImu(euler, f_B, g) - a_W).norm(), 1e-14);
}

TEST(AccelerationHelpers, ModelBasedAccelerationIsThrustMinusGravityPlusDisturbance) {
  const double g = 9.81, m = 2.75;
  const Vec3 dhat(0.1, -0.2, 0.3);
  EXPECT_LT((ModelBasedAcceleration(m * g, m, Vec3::Zero(), g, dhat) - dhat).norm(), 1e-15);
  const Vec3 euler(0.1, 0.2, -0.7);
  const Vec3 expected = (30.0 / m) * RotationZYX(euler).col(2) - Vec3(0.0, 0.0, g) + dhat;
  EXPECT_LT((ModelBasedAcceleration(30.0, m, euler, g, dhat) - expected).norm(), 1e-14);
  EXPECT_LT((AppliedAccelerationW(30.0, m, euler, g) + dhat - expected).norm(), 1e-14);
}

}  // namespace
}  // namespace rotorlab
