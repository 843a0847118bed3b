// Linear ESO (spec §10.1, §10.4, T-E4): error-matrix polynomial (s + ω)³, the discrete maps of
// both discretisations, step / ramp / constant disturbance responses on an ideal double integrator,
// angle wrapping and validation.
#include "rotorlab/estimation/linear_eso.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

// det(sI − M) = s³ + c1 s² + c2 s + c3 for a 3×3 M, from the invariants (trace, principal
// minors, determinant), independent of any eigen-solver.
Eigen::Vector3d CharPoly3(const Eigen::Matrix3d& M) {
  const double minors = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0) + M(0, 0) * M(2, 2) -
                        M(0, 2) * M(2, 0) + M(1, 1) * M(2, 2) - M(1, 2) * M(2, 1);
  return {-M.trace(), minors, -M.determinant()};
}

void ExpectRelNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double rel) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a(i), b(i), rel * std::abs(b(i))) << "entry " << i;
}

// The discrete map z+ = Φ z + Γ (y, f + u) of the implementation, probed with unit inputs (the
// update is linear).
struct ProbedMap {
  Eigen::Matrix3d Phi;
  Eigen::Matrix<double, 3, 2> Gamma;
};
ProbedMap Probe(LinearEso eso, double h) {
  ProbedMap m;
  for (int i = 0; i < 3; ++i) {
    eso.SetState(Eigen::Vector3d::Unit(i));
    eso.Update(0.0, 0.0, 0.0, h);
    m.Phi.col(i) = eso.state();
  }
  eso.SetState(Eigen::Vector3d::Zero());
  eso.Update(1.0, 0.0, 0.0, h);
  m.Gamma.col(0) = eso.state();
  eso.SetState(Eigen::Vector3d::Zero());
  eso.Update(0.0, 0.25, 0.75, h);  // f and u enter the same way
  m.Gamma.col(1) = eso.state();
  return m;
}

TEST(LinearEsoTE4, ErrorMatrixHasTripleRootAtMinusOmega) {
  for (const double w : {2.0, 4.0, 30.0, 60.0}) {
    const Eigen::Vector3d beta = LinearEso::Gains(w);
    ExpectRelNear(beta, Eigen::Vector3d(3 * w, 3 * w * w, w * w * w), 1e-15);
    // (s + ω)³ = s³ + 3ω s² + 3ω² s + ω³.
    ExpectRelNear(CharPoly3(LinearEso::ErrorMatrix(w)),
                  Eigen::Vector3d(3 * w, 3 * w * w, w * w * w), 1e-14);
    // H = A_e − L C with the shift matrix A_e and C = [1 0 0].
    Eigen::Matrix3d A_e = Eigen::Matrix3d::Zero();
    A_e(0, 1) = A_e(1, 2) = 1.0;
    const Eigen::Matrix3d LC = beta * Eigen::RowVector3d(1.0, 0.0, 0.0);
    EXPECT_EQ(LinearEso::ErrorMatrix(w), A_e - LC);
  }
}

TEST(LinearEsoTE4, EulerMapIsIdentityPlusHTimesTheContinuousDynamics) {
  const double w = 4.0, h = 0.01;
  const LinearEso eso({w, h, EsoDiscretisation::kEuler, false});
  const ProbedMap m = Probe(eso, h);
  const Eigen::Matrix3d H_est = (m.Phi - Eigen::Matrix3d::Identity()) / h;
  EXPECT_LT((H_est - LinearEso::ErrorMatrix(w)).cwiseAbs().maxCoeff(), 1e-9);
  ExpectRelNear(CharPoly3(H_est), Eigen::Vector3d(3 * w, 3 * w * w, w * w * w), 1e-9);
  EXPECT_LT((m.Gamma.col(0) - h * LinearEso::Gains(w)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((m.Gamma.col(1) - Eigen::Vector3d(0.0, h, 0.0)).cwiseAbs().maxCoeff(), 1e-15);
}

// e^{Ht} = e^{−ωt} (I + tN + t²N²/2) with N = H + ωI nilpotent (Cayley–Hamilton), and
// Γ = ∫₀ʰ e^{Hs} ds [L, e2] = (J0 I + J1 N + J2 N²/2) [L, e2], J_n = ∫₀ʰ sⁿ e^{−ωs} ds.
TEST(LinearEsoTE4, ZohMapIsTheExactExponential) {
  for (const double w : {4.0, 30.0}) {
    for (const double h : {0.002, 0.01, 0.05}) {
      SCOPED_TRACE(w * h);
      const LinearEso eso({w, h, EsoDiscretisation::kZoh, false});
      const ProbedMap m = Probe(eso, h);
      const Eigen::Matrix3d N = LinearEso::ErrorMatrix(w) + w * Eigen::Matrix3d::Identity();
      EXPECT_LT((N * N * N).cwiseAbs().maxCoeff(), 1e-9 * w * w * w);
      const double a = std::exp(-w * h);
      const Eigen::Matrix3d Phi = a * (Eigen::Matrix3d::Identity() + h * N + 0.5 * h * h * N * N);
      // The closed form cancels terms of size h²|N²|/2, so the tolerance scales with them.
      const double scale =
          1.0 + h * N.cwiseAbs().maxCoeff() + 0.5 * h * h * (N * N).cwiseAbs().maxCoeff();
      EXPECT_LT((m.Phi - Phi).cwiseAbs().maxCoeff(), 1e-14 * scale);
      // det(λI − Φ) = (λ − e^{−ωh})³.
      ExpectRelNear(CharPoly3(m.Phi), Eigen::Vector3d(-3 * a, 3 * a * a, -a * a * a), 1e-10);
      const double x = w * h;
      const double J0 = (1.0 - a) / w;
      const double J1 = (1.0 - a * (1.0 + x)) / (w * w);
      const double J2 = (2.0 - a * (2.0 + 2.0 * x + x * x)) / (w * w * w);
      const Eigen::Matrix3d I_int = J0 * Eigen::Matrix3d::Identity() + J1 * N + 0.5 * J2 * N * N;
      Eigen::Matrix<double, 3, 2> B;
      B.col(0) = LinearEso::Gains(w);
      B.col(1) = Eigen::Vector3d(0.0, 1.0, 0.0);
      const Eigen::Matrix<double, 3, 2> Gamma = I_int * B;
      EXPECT_LT((m.Gamma.col(0) - Gamma.col(0)).cwiseAbs().maxCoeff(),
                1e-10 * Gamma.col(0).cwiseAbs().maxCoeff());
      EXPECT_LT((m.Gamma.col(1) - Gamma.col(1)).cwiseAbs().maxCoeff(),
                1e-10 * Gamma.col(1).cwiseAbs().maxCoeff());
      // Held inputs: the discrete fixed point is the continuous one, z = −H⁻¹ B (y, f+u).
      const Eigen::Matrix<double, 3, 2> z_ss_d =
          (Eigen::Matrix3d::Identity() - m.Phi).inverse() * m.Gamma;
      const Eigen::Matrix<double, 3, 2> z_ss_c = -LinearEso::ErrorMatrix(w).inverse() * B;
      EXPECT_LT((z_ss_d - z_ss_c).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
}

// ---- responses on an ideal double integrator ÿ = u + d ----
// The plant is integrated exactly for u and d held over each step h (ZOH), with a stabilising
// known input u = −k1 y − k2 ẏ (from the truth) that the ESO receives as u^mod: the ESO's error
// dynamics do not depend on u, so d̂ follows the open-loop closed forms of §10.4.
struct EsoRun {
  std::vector<double> t, d, d_hat, d_hat_rate;
};

template <class Disturbance>
EsoRun Simulate(EsoDiscretisation disc, double w, double h, double t_end, Disturbance d_of_t) {
  LinearEso eso({w, h, disc, false});
  double y = 0.3, v = 0.0;
  eso.Reset(y);
  EsoRun run;
  const int n = static_cast<int>(std::round(t_end / h));
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const double u = -1.0 * y - 2.0 * v;
    const double d = d_of_t(t);
    eso.Update(y, 0.0, u, h);
    const double acc = u + d;
    y += h * v + 0.5 * h * h * acc;
    v += h * acc;
    run.t.push_back(t + h);
    run.d.push_back(d_of_t(t + h));
    run.d_hat.push_back(eso.d_hat());
    run.d_hat_rate.push_back(eso.d_hat_rate());
  }
  return run;
}

// d̂/d = 1 − e^{−x}(1 + x + x²/2), x = ωt (D̂/D = ω³/(s + ω)³).
double StepClosedForm(double x) {
  return 1.0 - std::exp(-x) * (1.0 + x + 0.5 * x * x);
}

TEST(LinearEsoTE4, StepResponseMatchesTheClosedFormAndReaches90PercentAt5p322OverOmega) {
  // The 90% point of the closed form, by bisection: x90 = 5.3223.
  double lo = 1.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (StepClosedForm(mid) < 0.9 ? lo : hi) = mid;
  }
  const double x90 = 0.5 * (lo + hi);
  EXPECT_NEAR(x90, 5.322, 5e-4);

  const double w = 4.0, h = 1e-4, d0 = 1.5;  // ω h = 4e-4
  for (const auto disc : {EsoDiscretisation::kEuler, EsoDiscretisation::kZoh}) {
    SCOPED_TRACE(EsoDiscretisationName(disc));
    const EsoRun run = Simulate(disc, w, h, 4.0, [&](double) { return d0; });
    double max_err = 0.0, t90 = -1.0;
    for (std::size_t k = 0; k < run.t.size(); ++k) {
      max_err = std::max(max_err, std::abs(run.d_hat[k] / d0 - StepClosedForm(w * run.t[k])));
      if (t90 < 0.0 && run.d_hat[k] >= 0.9 * d0) t90 = run.t[k];
    }
    // Discretisation error O(ω h) of the step size (measured ≈ 0.13 ω h Euler, 0.07 ω h ZOH):
    // tolerance ω h/2 = 2e-4; the 90% time within two steps.
    EXPECT_LT(max_err, 0.5 * w * h);
    EXPECT_NEAR(t90, x90 / w, 2.0 * h);
  }
}

TEST(LinearEsoTE4, RampDisturbanceLagsBy3DdotOverOmega) {
  const double w = 4.0, h = 1e-4, rate = 0.8;  // ḋ [m/s³]
  for (const auto disc : {EsoDiscretisation::kEuler, EsoDiscretisation::kZoh}) {
    SCOPED_TRACE(EsoDiscretisationName(disc));
    const EsoRun run = Simulate(disc, w, h, 12.0, [&](double t) { return 0.2 + rate * t; });
    const double lag = run.d.back() - run.d_hat.back();
    EXPECT_NEAR(lag, 3.0 * rate / w, 1e-3 * 3.0 * rate / w);
    // The adaptation signal ḋ̂ = β3 e_o tends to ḋ. ZOH holds y over the step, i.e. sees it
    // delayed by h/2 on average, which offsets e_o by ẏ h/2 and ḋ̂ by β3 ẏ h/2 (here ẏ → ḋ/k1).
    const double hold_bias =
        disc == EsoDiscretisation::kZoh ? std::pow(w, 3) * rate * h / 2.0 : 0.0;
    EXPECT_NEAR(run.d_hat_rate.back(), rate + hold_bias, 1e-3 * rate);
  }
}

TEST(LinearEsoTE4, ConstantDisturbanceErrorVanishes) {
  const double w = 4.0, d0 = -0.7;
  for (const auto disc : {EsoDiscretisation::kEuler, EsoDiscretisation::kZoh}) {
    SCOPED_TRACE(EsoDiscretisationName(disc));
    // At the outer-loop rate itself: the fixed point is exact, not only for small h.
    const EsoRun run = Simulate(disc, w, 0.01, 30.0, [&](double) { return d0; });
    EXPECT_LT(std::abs(run.d_hat.back() - d0), 1e-9);
    EXPECT_LT(std::abs(run.d_hat_rate.back()), 1e-9);
    // And it decays: no error is left well before the end.
    EXPECT_LT(std::abs(run.d_hat[run.d_hat.size() / 2] - d0), 1e-4);
  }
}

TEST(LinearEso, KnownDynamicsEnterLikeTheInput) {
  LinearEso a({30.0, 0.002, EsoDiscretisation::kEuler, false});
  LinearEso b = a;
  a.Reset(0.1);
  b.Reset(0.1);
  for (int k = 0; k < 100; ++k) {
    const double y = 0.1 + 0.01 * k;
    a.Update(y, 0.3, -0.1, 0.002);
    b.Update(y, 0.0, 0.2, 0.002);
  }
  EXPECT_LT((a.state() - b.state()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(LinearEso, WrappedAngleCrossesPiWithoutATransient) {
  const double h = 0.002;
  for (const auto disc : {EsoDiscretisation::kEuler, EsoDiscretisation::kZoh}) {
    SCOPED_TRACE(EsoDiscretisationName(disc));
    LinearEso wrapped({30.0, h, disc, true});
    LinearEso plain({30.0, h, disc, false});
    const double psi0 = kPi - 0.2;
    wrapped.Reset(psi0);
    plain.Reset(psi0);
    for (int k = 0; k < 1000; ++k) {  // ψ = psi0 + 0.5 t + 0.1 t², through +π at t ≈ 0.35 s
      const double t = k * h;
      const double psi = psi0 + 0.5 * t + 0.1 * t * t;
      wrapped.Update(WrapAngle(psi), 0.0, 0.2, h);
      plain.Update(psi, 0.0, 0.2, h);
      ASSERT_NEAR(wrapped.d_hat(), plain.d_hat(), 1e-9) << "t = " << t;
    }
    EXPECT_NEAR(wrapped.z1(), plain.z1(), 1e-9);  // z1 is the unwrapped angle
    EXPECT_GT(std::abs(WrapAngle(plain.z1()) - plain.z1()), 6.0);
  }
}

TEST(LinearEso, ResetAndRateSignal) {
  LinearEso eso({4.0, 0.01, EsoDiscretisation::kEuler, false});
  eso.SetState(Eigen::Vector3d(1.0, 2.0, 3.0));
  eso.Reset(0.5);
  EXPECT_EQ(eso.state(), Eigen::Vector3d(0.5, 0.0, 0.0));
  EXPECT_EQ(eso.d_hat_rate(), 0.0);
  eso.Update(0.7, 0.0, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(eso.d_hat_rate(), 64.0 * 0.2);  // β3 e_o = ω³ (y − z1)
  EXPECT_DOUBLE_EQ(eso.d_hat(), 0.01 * 64.0 * 0.2);
}

TEST(LinearEso, ValidatesBandwidthStepAndDiscretisation) {
  EXPECT_TRUE(LinearEsoParams{}.Validate().empty());
  // Euler at ω h = 0.3 is refused; ZOH at the same step is fine.
  const ValidationIssues too_fast = (LinearEsoParams{30.0, 0.01}).Validate();
  ASSERT_EQ(too_fast.size(), 1u);
  EXPECT_EQ(too_fast[0].key, "bandwidth_radps");
  EXPECT_THROW(LinearEso(LinearEsoParams{30.0, 0.01}), std::invalid_argument);
  EXPECT_TRUE((LinearEsoParams{30.0, 0.01, EsoDiscretisation::kZoh}).Validate().empty());
  EXPECT_TRUE((LinearEsoParams{10.0, 0.01}).Validate().empty());  // ω h = 0.1 exactly
  EXPECT_FALSE((LinearEsoParams{-4.0, 0.01}).Validate().empty());
  EXPECT_FALSE((LinearEsoParams{0.0, 0.01}).Validate().empty());
  EXPECT_FALSE((LinearEsoParams{std::nan(""), 0.01}).Validate().empty());
  EXPECT_FALSE((LinearEsoParams{4.0, 0.0}).Validate().empty());
  EXPECT_FALSE((LinearEsoParams{4.0, 0.01, static_cast<EsoDiscretisation>(7)}).Validate().empty());
}

}  // namespace
}  // namespace rotorlab
