// D2 wind (spec §13): drag on the relative velocity, the 1-cosine gust, and Dryden turbulence
// (MIL-F-8785C scales, variances, correlation functions, seeding).

#include "rotorlab/disturbance/wind_disturbance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rotorlab/disturbance/dryden_turbulence.h"
#include "test_util.h"

namespace rotorlab {
namespace {

using disturbance_test::ApplyOnce;
using disturbance_test::HoverState;

StateVector MovingState(const Vec3& v_W, double altitude_m = 1.0) {
  StateVector x = HoverState(altitude_m);
  Velocity(x) = v_W;
  return x;
}

WindDisturbance Make(const WindParams& p, std::uint64_t seed = 1, int index = 0) {
  WindDisturbance d(p, index);
  d.Reset(seed);
  return d;
}

TEST(Wind, DragOnRelativeVelocityFromStart) {
  WindParams p;  // mean (3, 0, 0) from 25 s, gust in y over [40, 43)
  auto d = Make(p);
  const Vec3 v(0.5, -1.0, 0.2);
  const StateVector x = MovingState(v);
  EXPECT_EQ(ApplyOnce(d, 24.999, 0.001, x).force_W, Vec3::Zero());
  const Vec3 expected = p.drag_coeff_Nspm.cwiseProduct(p.mean_wind_mps - v);
  for (double t : {25.0, 30.0, 39.999, 43.0, 99.0}) {
    EXPECT_NEAR((ApplyOnce(d, t, 0.001, x).force_W - expected).norm(), 0.0, 1e-15) << t;
  }
  // Closed form by hand: C = (0.25, 0.25, 0.35), v_w - v = (2.5, 1.0, -0.2).
  EXPECT_NEAR((expected - Vec3(0.625, 0.25, -0.07)).norm(), 0.0, 1e-15);
  EXPECT_EQ(ApplyOnce(d, 30.0, 0.001, x).torque_B, Vec3::Zero());
}

TEST(Wind, OneMinusCosineGustPeaksAtMidWindow) {
  WindParams p;
  p.gust_direction = Vec3(0.0, 2.0, 0.0);  // normalised on use
  auto d = Make(p);
  const Vec3 v(0.1, 0.2, 0.0);
  const StateVector x = MovingState(v);
  const Vec3 steady = p.drag_coeff_Nspm.cwiseProduct(p.mean_wind_mps - v);
  const Vec3 unit_y = Vec3::UnitY();
  auto gust_force = [&](double t) { return (ApplyOnce(d, t, 0.001, x).force_W - steady).eval(); };
  // Peak A at t_g + T_g/2, A/2 at a quarter of the window, zero at its start and outside.
  EXPECT_NEAR((gust_force(41.5) - p.drag_coeff_Nspm.cwiseProduct(4.0 * unit_y)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((gust_force(40.75) - p.drag_coeff_Nspm.cwiseProduct(2.0 * unit_y)).norm(), 0.0,
              1e-12);
  EXPECT_NEAR(gust_force(40.0).norm(), 0.0, 1e-15);
  EXPECT_EQ(gust_force(39.99), Vec3::Zero());
  EXPECT_EQ(gust_force(43.0), Vec3::Zero());
  EXPECT_EQ(gust_force(50.0), Vec3::Zero());
  // Symmetric about the middle.
  EXPECT_NEAR((gust_force(41.0) - gust_force(42.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.last_wind_W().y(), 0.5 * 4.0 * (1.0 - std::cos(2.0 * kPi * 2.0 / 3.0)), 1e-12);
}

TEST(Wind, GustBeforeStartActsOnlyInItsWindow) {
  WindParams p;
  p.start_s = 50.0;
  auto d = Make(p);
  const Vec3 v(0.3, 0.0, 0.0);
  const StateVector x = MovingState(v);
  EXPECT_EQ(ApplyOnce(d, 39.0, 0.001, x).force_W, Vec3::Zero());
  const Vec3 air = 4.0 * Vec3::UnitY() - v;  // no mean wind yet
  EXPECT_NEAR((ApplyOnce(d, 41.5, 0.001, x).force_W - p.drag_coeff_Nspm.cwiseProduct(air)).norm(),
              0.0, 1e-12);
  EXPECT_EQ(ApplyOnce(d, 45.0, 0.001, x).force_W, Vec3::Zero());
}

TEST(Dryden, LowAltitudeScalesMatchMilF8785C) {
  // 10 ft floor: (0.177 + 0.00823)^-0.4 = 1.962978, L_u = 10 ft / 0.18523^1.2 = 23.0548 m.
  auto s = DrydenTurbulence::LowAltitudeScales(7.7, 1.0);
  EXPECT_NEAR(s.sigma_mps[2], 0.77, 1e-12);
  EXPECT_NEAR(s.sigma_mps[0], 0.77 * 1.9629781673, 1e-9);
  EXPECT_EQ(s.sigma_mps[0], s.sigma_mps[1]);
  EXPECT_NEAR(s.length_m[2], 3.048, 1e-12);
  EXPECT_NEAR(s.length_m[0], 23.0548006116, 1e-8);
  EXPECT_EQ(s.length_m[0], s.length_m[1]);
  // 100 m = 328.08 ft, inside the range.
  s = DrydenTurbulence::LowAltitudeScales(7.7, 100.0);
  EXPECT_NEAR(s.sigma_mps[0], 0.77 * 1.3799771353, 1e-9);
  EXPECT_NEAR(s.length_m[0], 262.794137166, 1e-7);
  EXPECT_NEAR(s.length_m[2], 100.0, 1e-12);
  // At 1000 ft the denominator is exactly 1: isotropic, sigma_u = sigma_w, L_u = L_w = 1000 ft.
  s = DrydenTurbulence::LowAltitudeScales(7.7, 5000.0);
  EXPECT_NEAR(s.sigma_mps[0], 0.77, 1e-12);
  EXPECT_NEAR(s.length_m[0], 304.8, 1e-9);
  EXPECT_NEAR(s.length_m[2], 304.8, 1e-9);
}

struct Moments {
  Vec3 var = Vec3::Zero();
  std::vector<Vec3> samples;
  Vec3 mean = Vec3::Zero();
};

Moments Simulate(double dt, long long steps, double airspeed, double altitude, std::uint64_t seed) {
  DrydenTurbulence dryden(7.7);
  Rng rng(seed);
  Moments m;
  m.samples.reserve(static_cast<size_t>(steps));
  for (long long n = 0; n < steps; ++n)
    m.samples.push_back(dryden.Step(dt, airspeed, altitude, rng));
  for (const auto& s : m.samples) m.mean += s;
  m.mean /= static_cast<double>(steps);
  for (const auto& s : m.samples) m.var += (s - m.mean).cwiseAbs2();
  m.var /= static_cast<double>(steps - 1);
  return m;
}

// Normalised autocorrelation of component c at `lag` samples.
double AutoCorrelation(const Moments& m, int c, int lag) {
  double sum = 0.0;
  const size_t n = m.samples.size() - static_cast<size_t>(lag);
  for (size_t i = 0; i < n; ++i) {
    sum += (m.samples[i][c] - m.mean[c]) * (m.samples[i + lag][c] - m.mean[c]);
  }
  return sum / static_cast<double>(n) / m.var[c];
}

// V = 30 m/s at 1 m (10 ft floor): T_u = T_v = 23.05/30 = 0.768 s, T_w = 3.048/30 = 0.1016 s.
// 4000 s is ~2600 T_u, so the variance estimates carry a few per cent of sampling error.
TEST(Dryden, VariancesAndCorrelationFunctionsMatchTheModel) {
  const double dt = 0.02, airspeed = 30.0, altitude = 1.0;
  const auto s = DrydenTurbulence::LowAltitudeScales(7.7, altitude);
  const Moments m = Simulate(dt, 200000, airspeed, altitude, 2024);
  for (int c = 0; c < 3; ++c) {
    const double sigma2 = s.sigma_mps[c] * s.sigma_mps[c];
    EXPECT_NEAR(m.var[c], sigma2, 0.10 * sigma2) << c;
    EXPECT_NEAR(m.mean[c], 0.0, 0.1 * s.sigma_mps[c]) << c;
  }
  // Longitudinal: R_u(tau)/sigma^2 = exp(-tau/T), checked near T and 3T.
  const double t_u = s.length_m[0] / airspeed;
  auto r_u = [&](int lag) { return std::exp(-lag * dt / t_u); };
  const int lag_u = static_cast<int>(std::lround(t_u / dt));
  EXPECT_NEAR(AutoCorrelation(m, 0, lag_u), r_u(lag_u), 0.06);
  EXPECT_NEAR(AutoCorrelation(m, 0, 3 * lag_u), r_u(3 * lag_u), 0.06);
  EXPECT_NEAR(r_u(lag_u), std::exp(-1.0), 0.02);  // the lag really is about one L/V
  // Lateral and vertical: R(tau)/sigma^2 = (1 - tau/(2T)) exp(-tau/T): e^-1/2 at T, 0 at 2T.
  auto r_2 = [&](int lag, double t) {
    return (1.0 - lag * dt / (2 * t)) * std::exp(-lag * dt / t);
  };
  for (int c : {1, 2}) {
    const double t = s.length_m[c] / airspeed;
    const int lag = static_cast<int>(std::lround(t / dt));
    EXPECT_NEAR(AutoCorrelation(m, c, 1), r_2(1, t), 0.03) << c;
    EXPECT_NEAR(AutoCorrelation(m, c, lag), r_2(lag, t), 0.06) << c;
    EXPECT_NEAR(AutoCorrelation(m, c, 2 * lag), r_2(2 * lag, t), 0.06) << c;
    EXPECT_NEAR(r_2(lag, t), 0.5 * std::exp(-1.0), 0.03) << c;
  }
  // Components are independent.
  double cross = 0.0;
  for (const auto& x : m.samples) cross += (x[0] - m.mean[0]) * (x[2] - m.mean[2]);
  cross /= static_cast<double>(m.samples.size()) * std::sqrt(m.var[0] * m.var[2]);
  EXPECT_NEAR(cross, 0.0, 0.05);
}

// The discretisation is exact in distribution, so a step as long as 2 T_w still gives sigma^2 and
// the lag-one correlation of the continuous model.
TEST(Dryden, CoarseStepKeepsTheStatistics) {
  const double dt = 0.2, airspeed = 30.0, altitude = 1.0;
  const auto s = DrydenTurbulence::LowAltitudeScales(7.7, altitude);
  const Moments m = Simulate(dt, 40000, airspeed, altitude, 77);
  for (int c = 0; c < 3; ++c) {
    const double sigma2 = s.sigma_mps[c] * s.sigma_mps[c];
    EXPECT_NEAR(m.var[c], sigma2, 0.08 * sigma2) << c;
  }
  const double t_u = s.length_m[0] / airspeed;
  const double t_w = s.length_m[2] / airspeed;
  EXPECT_NEAR(AutoCorrelation(m, 0, 1), std::exp(-dt / t_u), 0.03);
  EXPECT_NEAR(AutoCorrelation(m, 2, 1), (1.0 - dt / (2 * t_w)) * std::exp(-dt / t_w), 0.03);
}

WindParams TurbulentWind() {
  WindParams p;
  p.start_s = 0.0;
  p.gust_amplitude_mps = 0.0;
  p.mean_wind_mps = Vec3(0.0, 3.0, 0.0);  // along y: u is along y_W, v along -x_W
  p.turbulence = TurbulenceModel::kDryden;
  return p;
}

TEST(Wind, TurbulenceIsInTheMeanWindFrame) {
  const WindParams p = TurbulentWind();
  auto d = Make(p, 3);
  EXPECT_NEAR((d.turbulence_frame_W().col(0) - Vec3::UnitY()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((d.turbulence_frame_W().col(1) + Vec3::UnitX()).norm(), 0.0, 1e-15);
  // Flying at 27 m/s into the wind: V = 30 m/s, the same correlation times as above.
  const Vec3 v(0.0, -27.0, 0.0);
  const StateVector x = MovingState(v);
  const auto s = DrydenTurbulence::LowAltitudeScales(p.turbulence_w20_mps, 1.0);
  const double dt = 0.05;  // exact discretisation: a coarse step keeps the statistics
  const long long steps = 60000;
  Vec3 sum = Vec3::Zero(), sq = Vec3::Zero();
  for (long long n = 0; n < steps; ++n) {
    const Vec3 turb_force =
        ApplyOnce(d, n * dt, dt, x).force_W - p.drag_coeff_Nspm.cwiseProduct(p.mean_wind_mps - v);
    const Vec3 turb = turb_force.cwiseQuotient(p.drag_coeff_Nspm);  // turbulence velocity, world
    sum += turb;
    sq += turb.cwiseAbs2();
  }
  const Vec3 mean = sum / static_cast<double>(steps);
  const Vec3 var = sq / static_cast<double>(steps) - mean.cwiseAbs2();
  const double su2 = s.sigma_mps[0] * s.sigma_mps[0], sw2 = s.sigma_mps[2] * s.sigma_mps[2];
  EXPECT_NEAR(var.y(), su2, 0.12 * su2);  // u along the wind (y_W)
  EXPECT_NEAR(var.x(), su2, 0.12 * su2);  // v across it; sigma_v = sigma_u
  EXPECT_NEAR(var.z(), sw2, 0.12 * sw2);
  EXPECT_LT(sw2, 0.5 * su2);  // so z would fail if the frame were wrong
}

TEST(Wind, NoTurbulenceBeforeStartAndSeededStream) {
  WindParams p = TurbulentWind();
  p.start_s = 1.0;
  auto a = Make(p, 10, 0);
  auto b = Make(p, 10, 0);
  auto c = Make(p, 11, 0);
  auto e = Make(p, 10, 2);
  const StateVector x = HoverState();
  std::vector<Vec3> fa, fb, fc, fe;
  for (int n = 0; n < 3000; ++n) {
    const double t = n * 0.001;
    fa.push_back(ApplyOnce(a, t, 0.001, x).force_W);
    fb.push_back(ApplyOnce(b, t, 0.001, x).force_W);
    fc.push_back(ApplyOnce(c, t, 0.001, x).force_W);
    fe.push_back(ApplyOnce(e, t, 0.001, x).force_W);
    if (n < 1000) {
      ASSERT_EQ(fa.back(), Vec3::Zero()) << n;
    }
  }
  EXPECT_EQ(fa, fb);
  EXPECT_NE(fa, fc);
  EXPECT_NE(fa, fe);
  // Reset restarts; Clone continues.
  a.Reset(10);
  std::vector<Vec3> again;
  for (int n = 0; n < 3000; ++n) again.push_back(ApplyOnce(a, n * 0.001, 0.001, x).force_W);
  EXPECT_EQ(fa, again);
  auto copy = a.Clone();
  EXPECT_EQ(copy->name(), "wind");
  for (int n = 3000; n < 4000; ++n) {
    ASSERT_EQ(ApplyOnce(a, n * 0.001, 0.001, x).force_W,
              ApplyOnce(*copy, n * 0.001, 0.001, x).force_W);
  }
}

}  // namespace
}  // namespace rotorlab
