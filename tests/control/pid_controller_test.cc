#include "rotorlab/control/pid_controller.h"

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

TEST(PidController, HoverGivesExactlyHoverThrustAndZeroTorque) {
  PidController c(PidParams{}, Context());
  ControlInput in = HoverInput();
  for (int i = 0; i < 100; ++i) {
    in.outer_tick = i % 5 == 0;
    const Command cmd = c.Compute(in);
    ASSERT_EQ(cmd.thrust_N, PaperAirframe().hover_thrust_N());
    ASSERT_EQ(cmd.tau_B.norm(), 0.0);
  }
  EXPECT_EQ(c.velocity_integrator(), Vec3::Zero());
  EXPECT_EQ(c.rate_integrator(), Vec3::Zero());
}

TEST(PidController, SignsFollowTheConventions) {
  const double m_g = PaperAirframe().hover_thrust_N();
  {
    PidController c(PidParams{}, Context());
    ControlInput in = HoverInput();
    in.ref.p_W.x() += 0.1;  // reference ahead in +x: pitch toward +x (positive theta)
    EXPECT_GT(c.Compute(in).tau_B.y(), 0.0);
  }
  {
    PidController c(PidParams{}, Context());
    ControlInput in = HoverInput();
    in.ref.p_W.y() += 0.1;  // toward +y: negative roll
    EXPECT_LT(c.Compute(in).tau_B.x(), 0.0);
  }
  {
    PidController c(PidParams{}, Context());
    ControlInput in = HoverInput();
    in.ref.yaw = 0.2;
    EXPECT_GT(c.Compute(in).tau_B.z(), 0.0);
  }
  {
    PidController c(PidParams{}, Context());
    ControlInput in = HoverInput();
    in.ref.p_W.z() += 0.1;
    EXPECT_GT(c.Compute(in).thrust_N, m_g);
  }
}

TEST(PidController, FeedForwardOfVelocityAndAcceleration) {
  PidController c(PidParams{}, Context());
  ControlInput in = HoverInput();
  in.ref.v_W = Vec3(0.5, -0.2, 0.1);
  in.state.v_W = in.ref.v_W;
  in.ref.a_W = Vec3(1.0, 0.0, 0.0);
  c.Compute(in);
  EXPECT_EQ(c.velocity_setpoint(), in.ref.v_W);
  // Zero velocity error: f = a_ref + g e3 (the D term sees â = 0 on the first tick, so it adds
  // K_dv a_ref).
  const double g = PaperAirframe().gravity_mps2;
  const double kd = PidParams{}.velocity_d.x();
  EXPECT_NEAR(c.thrust_setpoint().x(), 1.0 * (1.0 + kd), 1e-12);
  EXPECT_NEAR(c.thrust_setpoint().z(), g, 1e-12);
  const Vec3 z_d = c.attitude_setpoint() * Vec3::UnitZ();
  EXPECT_NEAR(std::atan2(z_d.x(), z_d.z()), std::atan(1.0 * (1.0 + kd) / g), 1e-12);
}

TEST(PidController, VelocitySetpointIsLimited) {
  PidParams p;
  p.max_velocity_xy_mps = 2.0;
  p.max_velocity_up_mps = 1.0;
  p.max_velocity_down_mps = 0.5;
  PidController c(p, Context());
  ControlInput in = HoverInput();
  in.ref.p_W = Vec3(30.0, 40.0, 100.0);
  c.Compute(in);
  EXPECT_NEAR(c.velocity_setpoint().head<2>().norm(), 2.0, 1e-12);
  EXPECT_NEAR(c.velocity_setpoint().x() / c.velocity_setpoint().y(), 0.75, 1e-12);
  EXPECT_EQ(c.velocity_setpoint().z(), 1.0);
  in.ref.p_W = Vec3(0.0, 0.0, -100.0);
  c.Compute(in);
  EXPECT_EQ(c.velocity_setpoint().z(), -0.5);
}

TEST(PidController, TiltLimitIsRespected) {
  PidParams p;
  p.max_tilt_rad = 0.3;
  PidController c(p, Context());
  ControlInput in = HoverInput();
  in.ref.p_W = Vec3(100.0, -50.0, 1.0);
  in.ref.a_W = Vec3(20.0, 0.0, 0.0);
  c.Compute(in);
  const Vec3 f = c.thrust_setpoint();
  EXPECT_NEAR(std::atan2(f.head<2>().norm(), f.z()), 0.3, 1e-12);
  const Vec3 z_d = c.attitude_setpoint() * Vec3::UnitZ();
  EXPECT_NEAR(std::acos(z_d.z()), 0.3, 1e-9);
}

TEST(PidController, VerticalIntegratorStopsWhileThrustIsSaturated) {
  // Far below the reference the thrust is at its maximum: the z integrator must not wind up.
  PidController c(PidParams{}, Context());
  ControlInput in = HoverInput();
  in.ref.p_W.z() += 50.0;
  for (int i = 0; i < 500; ++i) {
    in.outer_tick = true;
    c.Compute(in);
  }
  const PidParams p;
  const double f_max =
      p.max_thrust_frac * 4.0 * PaperAirframe().max_rotor_thrust_N / PaperAirframe().mass_kg;
  EXPECT_NEAR(c.thrust_setpoint().z(), f_max, 1e-12);
  EXPECT_EQ(c.velocity_integrator().z(), 0.0);
  // Climbing fast above the reference: thrust at its minimum, and again no wind-up.
  PidController d(PidParams{}, Context());
  in.ref.p_W.z() -= 100.0;
  in.state.v_W.z() = 5.0;
  for (int i = 0; i < 500; ++i) d.Compute(in);
  EXPECT_NEAR(d.thrust_setpoint().z(), p.min_thrust_frac * f_max / p.max_thrust_frac, 1e-12);
  EXPECT_EQ(d.velocity_integrator().z(), 0.0);
}

TEST(PidController, HorizontalIntegratorDoesNotWindUpWhileTiltIsSaturated) {
  // Far behind in x: the tilt limit cuts the horizontal demand. Plain integration of e_v > 0 would
  // run the x integrator into its +3 m/s² clamp; the tracking anti-windup holds it where the
  // unsaturated demand meets the limit, I = f_lim − K_v e_v / 2 (< 0 here).
  PidController c(PidParams{}, Context());
  ControlInput in = HoverInput();
  in.ref.p_W.x() += 100.0;
  for (int i = 0; i < 2000; ++i) c.Compute(in);
  const PidParams p;
  const double f_lim = c.thrust_setpoint().z() * std::tan(p.max_tilt_rad);
  EXPECT_NEAR(c.thrust_setpoint().x(), f_lim, 1e-9);
  EXPECT_GT(c.velocity_setpoint().x(), 0.0);
  EXPECT_NEAR(c.velocity_integrator().x(),
              f_lim - p.velocity_p.x() * c.velocity_setpoint().x() / 2.0, 1e-3);
  EXPECT_LT(c.velocity_integrator().x(), 0.0);
}

TEST(PidController, IntegratorsAreClampedToTheirLimits) {
  PidParams p;
  p.velocity_integrator_limit_mps2 = Vec3(0.2, 0.3, 0.4);
  p.rate_integrator_limit_radps2 = Vec3(1.0, 2.0, 3.0);
  PidController c(p, Context());
  ControlInput in = HoverInput();
  // A small, persistent error that saturates nothing but integrates forever.
  in.ref.p_W += Vec3(0.05, -0.05, 0.05);
  in.state.w_B = Vec3(-0.05, 0.05, -0.05);
  for (int i = 0; i < 20000; ++i) {
    in.outer_tick = i % 5 == 0;
    c.Compute(in);
  }
  EXPECT_EQ(c.velocity_integrator(), Vec3(0.2, -0.3, 0.4));
  EXPECT_EQ(c.rate_integrator().cwiseAbs(), Vec3(1.0, 2.0, 3.0));
}

TEST(PidController, RateIntegratorStopsWhileTorqueIsSaturated) {
  PidParams p;
  p.max_rate_radps = Vec3(50.0, 50.0, 50.0);
  PidController c(p, Context());
  ControlInput in = HoverInput();
  in.state.w_B = Vec3(-20.0, 0.0, 0.0);  // a huge roll-rate error saturates the roll torque
  Command cmd;
  for (int i = 0; i < 50; ++i) cmd = c.Compute(in);
  EXPECT_EQ(cmd.tau_B.x(), c.torque_limit().x());
  EXPECT_EQ(c.rate_integrator().x(), 0.0);
  // Same error sign but small enough not to saturate: the integrator grows.
  in.state.w_B = Vec3(-0.1, 0.0, 0.0);
  for (int i = 0; i < 50; ++i) c.Compute(in);
  EXPECT_GT(c.rate_integrator().x(), 0.0);
}

TEST(PidController, DisturbanceEstimatesAreSubtracted) {
  const ControllerContext ctx = Context();
  PidController c(PidParams{}, ctx);
  ControlInput in = HoverInput();
  in.dhat.translational = Vec3(0.0, 0.0, 1.0);
  in.dhat.rotational = Vec3(0.5, 0.0, -0.25);
  const Command cmd = c.Compute(in);
  EXPECT_NEAR(cmd.thrust_N, ctx.model.mass_kg * (ctx.model.gravity_mps2 - 1.0), 1e-12);
  EXPECT_NEAR(cmd.tau_B.x(), -0.5 * ctx.model.inertia_kgm2.x(), 1e-15);
  EXPECT_NEAR(cmd.tau_B.z(), 0.25 * ctx.model.inertia_kgm2.z(), 1e-15);
}

TEST(PidController, OuterLoopHoldsBetweenOuterTicks) {
  PidController c(PidParams{}, Context());
  ControlInput in = HoverInput();
  in.ref.p_W.x() += 0.2;
  const double thrust = c.Compute(in).thrust_N;
  const Vec3 f = c.thrust_setpoint();
  in.outer_tick = false;
  in.ref.p_W = Vec3(-5.0, 3.0, 0.0);
  EXPECT_EQ(c.Compute(in).thrust_N, thrust);
  EXPECT_EQ(c.thrust_setpoint(), f);
}

TEST(PidController, ResetAndCloneAreExact) {
  PidController c(PidParams{}, Context());
  ControlInput in = HoverInput();
  in.state.p_W = Vec3(0.4, -0.3, 0.7);
  in.state.w_B = Vec3(0.1, -0.2, 0.05);
  const Command first = c.Compute(in);
  for (int i = 0; i < 37; ++i) {
    in.outer_tick = i % 5 == 0;
    in.state.v_W.x() += 0.01;
    in.state.w_B.y() += 0.01;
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
  in.state.v_W.setZero();
  in.state.w_B = Vec3(0.1, -0.2, 0.05);
  in.outer_tick = true;
  const Command again = c.Compute(in);
  EXPECT_EQ(first.thrust_N, again.thrust_N);
  EXPECT_EQ(first.tau_B, again.tau_B);
  EXPECT_EQ(c.name(), "pid");
}

TEST(PidParams, ValidationNamesTheKey) {
  EXPECT_TRUE(PidParams{}.Validate().empty());
  PidParams p;
  p.velocity_p[2] = -1.0;
  p.yaw_weight = 1.5;
  const ValidationIssues issues = p.Validate();
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].key, "velocity_p[2]");
  EXPECT_EQ(issues[1].key, "yaw_weight");
  PidParams q;
  q.min_thrust_frac = 0.5;
  q.max_thrust_frac = 0.4;
  ASSERT_EQ(q.Validate().size(), 1u);
  EXPECT_EQ(q.Validate()[0].key, "max_thrust_frac");
}

// Closed loop on the default scenario: helix, truth states, no noise, 60 s.
TEST(PidController, TracksTheDefaultHelix) {
  ScenarioParams s;
  s.estimation.state_source = StateSource::kTruth;
  s.horizon_s = 60.0;
  PidController c(PidParams{}, MakeControllerContext(s));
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
  std::cout << "pid: steady-state RMS |p - p_ref| over 50..60 s = " << rms << " m, max " << max_e
            << " m\n";
  EXPECT_LT(rms, 0.02);
}

}  // namespace
}  // namespace rotorlab
