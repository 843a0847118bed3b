#include "rotorlab/control/super_twisting_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "rotorlab/core/rotation.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

ControllerContext Context() {
  ControllerContext c;
  c.model = PaperAirframe();
  return c;
}

ControlInput HoverInput() {
  ControlInput in;
  in.state.p_W = Vec3(0.0, 0.0, 1.0);
  in.ref.p_W = in.state.p_W;
  return in;
}

TEST(SuperTwistingChannel, GainsFollowTheLipschitzBound) {
  const SuperTwistingChannel c(2.0, 9.0);
  EXPECT_EQ(c.lambda(), 2.0);
  EXPECT_DOUBLE_EQ(c.k1(), 4.5);
  EXPECT_DOUBLE_EQ(c.k2(), 9.9);
}

// The scalar double integrator ÿ = b u + d(t), r = 0, with an unknown disturbance whose rate is
// within the Lipschitz bound: |ḋ| = 0.8 ≤ L = 1. The sign convention of the law must drive s and ṡ
// to zero in finite time (and then e → 0 on the surface), from either side.
TEST(SuperTwistingChannel, DoubleIntegratorReachesTheSurfaceInFiniteTime) {
  for (double y0 : {1.0, -0.7}) {
    SuperTwistingChannel c(1.0, 1.0);
    const double b = 2.0, h = 1e-4;
    double y = y0, y_dot = 0.5;
    double last_outside = 0.0;  // last time with |s| ≥ 1e-5 or |ṡ| ≥ 1e-2
    double s_prev = 0.0;
    const int steps = 200000;  // 20 s
    for (int n = 0; n < steps; ++n) {
      const double t = n * h;
      const double d = 0.3 + 0.8 * std::sin(t);
      const double u = c.Step(b, 0.0, -y, -y_dot, 0.0, 0.0, h);
      const double s = c.s();
      const double s_dot = n > 0 ? (s - s_prev) / h : 0.0;
      if (std::abs(s) >= 1e-5 || std::abs(s_dot) >= 1e-2) last_outside = t;
      s_prev = s;
      // Exact integration of the double integrator over the step with u, d held.
      const double acc = b * u + d;
      y += h * y_dot + 0.5 * h * h * acc;
      y_dot += h * acc;
    }
    // s and ṡ are (to within the O(h) discretisation band) zero from some finite time on, and the
    // error then decays on the surface ė = −λe. A wrong sign anywhere in the law diverges instead.
    EXPECT_LT(last_outside, 8.0) << "y0 = " << y0;
    EXPECT_LT(std::abs(y), 1e-4) << y0;
    // The integral term has learned the disturbance: v = −Δ on the surface (ṡ = 0).
    EXPECT_NEAR(c.v(), -(0.3 + 0.8 * std::sin(steps * h)), 1e-2);
  }
}

TEST(SuperTwistingChannel, ControlIsContinuousAcrossTheSurface) {
  // The discontinuity sits in v̇ only: u(s = +ε) − u(s = −ε) → 0 with ε (∝ √ε).
  SuperTwistingChannel a(1.0, 4.0), b(1.0, 4.0);
  const double eps = 1e-10;
  const double up = a.Step(1.0, 0.0, 0.0, eps, 0.0, 0.0, 0.002);
  const double down = b.Step(1.0, 0.0, 0.0, -eps, 0.0, 0.0, 0.002);
  EXPECT_LT(std::abs(up - down), 1e-4);
}

TEST(SuperTwistingController, HoverGivesExactlyHoverThrustAndZeroTorque) {
  SuperTwistingController c(SuperTwistingParams{}, Context());
  ControlInput in = HoverInput();
  for (int i = 0; i < 100; ++i) {
    in.outer_tick = i % 5 == 0;
    const Command cmd = c.Compute(in);
    ASSERT_EQ(cmd.thrust_N, PaperAirframe().hover_thrust_N());
    ASSERT_EQ(cmd.tau_B.norm(), 0.0);
  }
  for (auto ch : {SuperTwistingController::kX, SuperTwistingController::kZ,
                  SuperTwistingController::kRoll, SuperTwistingController::kYaw}) {
    EXPECT_EQ(c.channel(ch).v(), 0.0);
  }
}

TEST(SuperTwistingController, SignsFollowTheConventions) {
  const double m_g = PaperAirframe().hover_thrust_N();
  {
    SuperTwistingController c(SuperTwistingParams{}, Context());
    ControlInput in = HoverInput();
    in.ref.p_W.x() += 0.1;
    EXPECT_GT(c.Compute(in).tau_B.y(), 0.0);
    EXPECT_GT(c.attitude_setpoint().theta_d, 0.0);
  }
  {
    SuperTwistingController c(SuperTwistingParams{}, Context());
    ControlInput in = HoverInput();
    in.ref.p_W.y() += 0.1;
    EXPECT_LT(c.Compute(in).tau_B.x(), 0.0);
    EXPECT_LT(c.attitude_setpoint().phi_d, 0.0);
  }
  {
    SuperTwistingController c(SuperTwistingParams{}, Context());
    ControlInput in = HoverInput();
    in.ref.yaw = 0.2;
    EXPECT_GT(c.Compute(in).tau_B.z(), 0.0);
  }
  {
    SuperTwistingController c(SuperTwistingParams{}, Context());
    ControlInput in = HoverInput();
    in.ref.p_W.z() += 0.1;
    EXPECT_GT(c.Compute(in).thrust_N, m_g);
  }
}

TEST(SuperTwistingController, OuterLawFeedsTheTanhMapping) {
  // One outer tick: u_c = r̈ + λė + k1 √|s| sign s (v = 0 on the first tick), then §6's mapping.
  const SuperTwistingParams p;
  const ControllerContext ctx = Context();
  SuperTwistingController c(p, ctx);
  ControlInput in = HoverInput();
  in.ref.p_W += Vec3(0.3, -0.2, 0.1);
  in.ref.v_W = Vec3(0.1, 0.0, 0.0);
  in.ref.a_W = Vec3(0.05, 0.02, 0.0);
  in.state.euler.z() = 0.3;
  c.Compute(in);
  Vec3 u;
  for (int i = 0; i < 3; ++i) {
    const double e = in.ref.p_W[i] - in.state.p_W[i];
    const double e_dot = in.ref.v_W[i];
    const double lambda = p.position_lambda[i];
    const double s = e_dot + lambda * e;
    u[i] = in.ref.a_W[i] + lambda * e_dot +
           1.5 * std::sqrt(p.position_lipschitz[i]) * std::sqrt(std::abs(s)) * (s > 0 ? 1 : -1);
  }
  const laws::AttitudeSetpoint expected = laws::MapTanh(
      u, 0.3, ctx.model.gravity_mps2,
      laws::TiltMappingLimits{p.max_tilt_rad, p.min_vertical_accel_g, p.min_cos_tilt});
  EXPECT_NEAR(c.attitude_setpoint().phi_d, expected.phi_d, 1e-14);
  EXPECT_NEAR(c.attitude_setpoint().theta_d, expected.theta_d, 1e-14);
  EXPECT_NEAR(c.attitude_setpoint().vertical_accel, expected.vertical_accel, 1e-14);
  // The integral terms moved by h k2 sign(s).
  EXPECT_NEAR(c.channel(SuperTwistingController::kY).v(),
              -ctx.outer_dt_s * 1.1 * p.position_lipschitz.y(), 1e-15);
}

TEST(SuperTwistingController, TiltSetpointStaysWithinTheMappingLimit) {
  SuperTwistingController c(SuperTwistingParams{}, Context());
  ControlInput in = HoverInput();
  in.ref.p_W = Vec3(80.0, -60.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    in.outer_tick = i % 5 == 0;
    c.Compute(in);
    ASSERT_LE(std::abs(c.attitude_setpoint().phi_d), SuperTwistingParams{}.max_tilt_rad);
    ASSERT_LE(std::abs(c.attitude_setpoint().theta_d), SuperTwistingParams{}.max_tilt_rad);
  }
}

TEST(SuperTwistingController, DisturbanceEstimatesAreSubtracted) {
  const ControllerContext ctx = Context();
  SuperTwistingController c(SuperTwistingParams{}, ctx);
  ControlInput in = HoverInput();
  in.dhat.translational = Vec3(0.0, 0.0, 1.0);
  in.dhat.rotational = Vec3(0.5, 0.0, -0.25);
  const Command cmd = c.Compute(in);
  EXPECT_NEAR(cmd.thrust_N, ctx.model.mass_kg * (ctx.model.gravity_mps2 - 1.0), 1e-12);
  EXPECT_NEAR(cmd.tau_B.x(), -0.5 * ctx.model.inertia_kgm2.x(), 1e-15);
  EXPECT_NEAR(cmd.tau_B.z(), 0.25 * ctx.model.inertia_kgm2.z(), 1e-15);
}

TEST(SuperTwistingController, ResetAndCloneAreExact) {
  SuperTwistingController c(SuperTwistingParams{}, Context());
  ControlInput in = HoverInput();
  in.state.p_W = Vec3(0.4, -0.3, 0.7);
  in.state.w_B = Vec3(0.1, -0.2, 0.05);
  const Command first = c.Compute(in);
  for (int i = 0; i < 37; ++i) {
    in.outer_tick = i % 5 == 0;
    c.Compute(in);
  }
  auto clone = c.Clone();
  for (int i = 0; i < 20; ++i) {
    in.outer_tick = i % 5 == 0;
    in.state.p_W.y() += 0.01;
    const Command a = c.Compute(in), b = clone->Compute(in);
    ASSERT_EQ(a.thrust_N, b.thrust_N);
    ASSERT_EQ(a.tau_B, b.tau_B);
  }
  c.Reset();
  in.state.p_W = Vec3(0.4, -0.3, 0.7);
  in.outer_tick = true;
  const Command again = c.Compute(in);
  EXPECT_EQ(first.thrust_N, again.thrust_N);
  EXPECT_EQ(first.tau_B, again.tau_B);
  EXPECT_EQ(c.name(), "stsmc");
}

TEST(SuperTwistingParams, ValidationNamesTheKey) {
  EXPECT_TRUE(SuperTwistingParams{}.Validate().empty());
  SuperTwistingParams p;
  p.attitude_lipschitz[2] = -1.0;
  p.position_lambda[0] = 0.0;
  const ValidationIssues issues = p.Validate();
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].key, "position_lambda[0]");
  EXPECT_EQ(issues[1].key, "attitude_lipschitz[2]");
}

// Closed loop on the default scenario: helix, truth states, no noise, 60 s.
TEST(SuperTwistingController, TracksTheDefaultHelix) {
  ScenarioParams s;
  s.estimation.state_source = StateSource::kTruth;
  s.horizon_s = 60.0;
  SuperTwistingController c(SuperTwistingParams{}, MakeControllerContext(s));
  SimLog log;
  const SimResult r = Simulate(s, c, log);
  ASSERT_EQ(r.status.exit, SimExit::kCompleted);
  double sum_sq = 0.0, max_e = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    if (log.at(i, LogColumn::kT) < 50.0) continue;
    const Vec3 e(log.at(i, LogColumn::kXRef) - log.at(i, LogColumn::kX),
                 log.at(i, LogColumn::kYRef) - log.at(i, LogColumn::kY),
                 log.at(i, LogColumn::kZRef) - log.at(i, LogColumn::kZ));
    sum_sq += e.squaredNorm();
    max_e = std::max(max_e, e.norm());
    ++n;
  }
  const double rms = std::sqrt(sum_sq / static_cast<double>(n));
  std::cout << "stsmc: steady-state RMS |p - p_ref| over 50..60 s = " << rms << " m, max " << max_e
            << " m\n";
  EXPECT_LT(rms, 0.02);
}

}  // namespace
}  // namespace rotorlab
