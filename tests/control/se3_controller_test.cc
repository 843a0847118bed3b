#include "rotorlab/control/se3_controller.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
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

Vec3 Vee(const Mat3& S) {
  return Vec3(S(2, 1), S(0, 2), S(1, 0));
}

TEST(Se3Controller, HoverGivesExactlyHoverThrustZeroAttitudeErrorAndZeroTorque) {
  GeometricSe3Controller c(Se3Params{}, Context());
  const Command cmd = c.Compute(HoverInput());
  EXPECT_EQ(cmd.thrust_N, PaperAirframe().hover_thrust_N());
  EXPECT_EQ(cmd.tau_B.norm(), 0.0);
  EXPECT_EQ(c.attitude_error().norm(), 0.0);
  EXPECT_EQ(c.desired_attitude().R_d, Mat3::Identity());
  EXPECT_EQ(c.desired_attitude().w_d.norm(), 0.0);
  // Also at another heading, held.
  ControlInput in = HoverInput();
  in.state.euler.z() = 1.2;
  in.ref.yaw = 1.2;
  const Command cmd2 = c.Compute(in);
  EXPECT_NEAR(cmd2.thrust_N, PaperAirframe().hover_thrust_N(), 1e-12);
  EXPECT_LT(cmd2.tau_B.norm(), 1e-14);
  EXPECT_LT(c.attitude_error().norm(), 1e-15);
}

TEST(Se3Controller, SignsFollowTheConventions) {
  const double m_g = PaperAirframe().hover_thrust_N();
  {
    GeometricSe3Controller c(Se3Params{}, Context());
    ControlInput in = HoverInput();
    in.ref.p_W.x() += 0.1;
    EXPECT_GT(c.Compute(in).tau_B.y(), 0.0);
  }
  {
    GeometricSe3Controller c(Se3Params{}, Context());
    ControlInput in = HoverInput();
    in.ref.p_W.y() += 0.1;
    EXPECT_LT(c.Compute(in).tau_B.x(), 0.0);
  }
  {
    GeometricSe3Controller c(Se3Params{}, Context());
    ControlInput in = HoverInput();
    in.ref.yaw = 0.2;
    EXPECT_GT(c.Compute(in).tau_B.z(), 0.0);
  }
  {
    GeometricSe3Controller c(Se3Params{}, Context());
    ControlInput in = HoverInput();
    in.ref.p_W.z() += 0.1;
    EXPECT_GT(c.Compute(in).thrust_N, m_g);
  }
}

TEST(Se3Controller, ThrustIsTheDesiredForceOnTheCurrentAxisAndNeverNegative) {
  const ControllerContext ctx = Context();
  GeometricSe3Controller c(Se3Params{}, ctx);
  ControlInput in = HoverInput();
  in.state.euler = Vec3(0.3, 0.0, 0.0);
  in.ref.a_W = Vec3(1.0, 0.0, 0.0);
  const Command cmd = c.Compute(in);
  EXPECT_NEAR(cmd.thrust_N,
              ctx.model.mass_kg * c.desired_force_per_mass().dot(ThrustDirectionW(in.state.euler)),
              1e-12);
  // Far above the reference the vertical force is floored at 0.3 g; upside down it is never < 0.
  in.ref.p_W.z() -= 100.0;
  c.Compute(in);
  EXPECT_NEAR(c.desired_force_per_mass().z(), 0.3 * ctx.model.gravity_mps2, 1e-12);
  in.state.euler = Vec3(2.5, 0.0, 0.0);
  EXPECT_GE(c.Compute(in).thrust_N, 0.0);
}

TEST(Se3Controller, DisturbanceEstimatesAreSubtracted) {
  const ControllerContext ctx = Context();
  Se3Params p;
  p.desired_rate_feedforward = false;
  GeometricSe3Controller c(p, ctx);
  ControlInput in = HoverInput();
  in.dhat.translational = Vec3(0.0, 0.0, 1.0);
  in.dhat.rotational = Vec3(0.5, 0.0, -0.25);
  const Command cmd = c.Compute(in);
  EXPECT_NEAR(cmd.thrust_N, ctx.model.mass_kg * (ctx.model.gravity_mps2 - 1.0), 1e-12);
  EXPECT_NEAR(cmd.tau_B.x(), -0.5 * ctx.model.inertia_kgm2.x(), 1e-15);
  EXPECT_NEAR(cmd.tau_B.z(), 0.25 * ctx.model.inertia_kgm2.z(), 1e-15);
}

TEST(Se3Controller, OnTheReferenceTheTorqueIsTheFeedForward) {
  // The state sits exactly on the desired attitude and rate (R = R_d, Ω = Ω_d) of a yawing
  // reference: e_R = e_Ω = 0, so M = J Ω̇_d + Ω × JΩ.
  const ControllerContext ctx = Context();
  GeometricSe3Controller c(Se3Params{}, ctx);
  ControlInput in = HoverInput();
  in.ref.yaw = 0.4;
  in.ref.yaw_rate = 0.5;
  in.ref.yaw_acc = 0.3;
  in.state.euler = Vec3(0.0, 0.0, 0.4);
  in.state.w_B = Vec3(0.0, 0.0, 0.5);
  const Command cmd = c.Compute(in);
  EXPECT_LT(c.attitude_error().norm(), 1e-15);
  EXPECT_LT(c.rate_error().norm(), 1e-15);
  const Vec3& J = ctx.model.inertia_kgm2;
  EXPECT_LT((cmd.tau_B - Vec3(0.0, 0.0, J.z() * 0.3)).norm(), 1e-14);
}

TEST(Se3Controller, ResetAndCloneAreExact) {
  GeometricSe3Controller c(Se3Params{}, Context());
  ControlInput in = HoverInput();
  in.state.p_W = Vec3(0.4, -0.3, 0.7);
  in.state.w_B = Vec3(0.1, -0.2, 0.05);
  const Command first = c.Compute(in);
  for (int i = 0; i < 7; ++i) c.Compute(in);
  auto clone = c.Clone();
  const Command a = c.Compute(in), b = clone->Compute(in);
  EXPECT_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.tau_B, b.tau_B);
  c.Reset();
  const Command again = c.Compute(in);
  EXPECT_EQ(first.thrust_N, again.thrust_N);
  EXPECT_EQ(first.tau_B, again.tau_B);
  EXPECT_EQ(c.name(), "se3");
}

TEST(Se3Params, ValidationNamesTheKey) {
  EXPECT_TRUE(Se3Params{}.Validate().empty());
  Se3Params p;
  p.attitude_gain[1] = -2.0;
  p.min_vertical_accel_g = 0.0;
  const ValidationIssues issues = p.Validate();
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].key, "attitude_gain[1]");
  EXPECT_EQ(issues[1].key, "min_vertical_accel_g");
}

// In closed loop (the default helix, its 2-m initial error) Ω_d, computed analytically from the
// model's predicted acceleration and jerk, must be the rate at which the commanded R_d actually
// turns from one inner tick to the next.
TEST(Se3Controller, DesiredRateIsTheRateOfTheCommandedAttitudeInClosedLoop) {
  ScenarioParams s;
  s.estimation.state_source = StateSource::kTruth;
  s.horizon_s = 6.0;
  const ControllerContext ctx = MakeControllerContext(s);
  GeometricSe3Controller c(Se3Params{}, ctx);
  Simulation sim(s, c);
  SimLog log(LogCapacity(s));
  const int inner_every = s.rates.inner_every();
  Mat3 R_prev = Mat3::Identity();
  Vec3 w_prev = Vec3::Zero();
  double max_mismatch = 0.0, max_rate = 0.0;
  for (int n = 0; sim.Tick(log); ++n) {
    if (n % inner_every != 0) continue;  // the controller ran on this step
    const laws::DesiredAttitude& d = c.desired_attitude();
    const Vec3 w_fd = Vee(R_prev.transpose() * (d.R_d - R_prev)) / ctx.inner_dt_s;
    const Vec3 w_mid = 0.5 * (d.w_d + w_prev);
    if (sim.time() > 0.3) {  // after the step of the initial error has been taken up
      max_mismatch = std::max(max_mismatch, (w_fd - w_mid).norm());
      max_rate = std::max(max_rate, w_mid.norm());
    }
    R_prev = d.R_d;
    w_prev = d.w_d;
  }
  EXPECT_GT(max_rate, 0.3);
  EXPECT_LT(max_mismatch, 0.02);
}

double SteadyStateRms(const Se3Params& p, double* max_e) {
  ScenarioParams s;
  s.estimation.state_source = StateSource::kTruth;
  s.horizon_s = 60.0;
  GeometricSe3Controller c(p, MakeControllerContext(s));
  SimLog log;
  const SimResult r = Simulate(s, c, log);
  EXPECT_EQ(r.status.exit, SimExit::kCompleted);
  double sum_sq = 0.0;
  std::size_t n = 0;
  *max_e = 0.0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    if (log.at(i, LogColumn::kT) < 50.0) continue;
    const Vec3 e(log.at(i, LogColumn::kXRef) - log.at(i, LogColumn::kX),
                 log.at(i, LogColumn::kYRef) - log.at(i, LogColumn::kY),
                 log.at(i, LogColumn::kZRef) - log.at(i, LogColumn::kZ));
    sum_sq += e.squaredNorm();
    *max_e = std::max(*max_e, e.norm());
    ++n;
  }
  return std::sqrt(sum_sq / static_cast<double>(n));
}

// Closed loop on the default scenario: helix, truth states, no noise, 60 s.
TEST(Se3Controller, TracksTheDefaultHelix) {
  double max_e = 0.0;
  const double rms = SteadyStateRms(Se3Params{}, &max_e);
  std::cout << "se3: steady-state RMS |p - p_ref| over 50..60 s = " << rms << " m, max " << max_e
            << " m\n";
  EXPECT_LT(rms, 0.02);
  Se3Params no_ff;
  no_ff.desired_rate_feedforward = false;
  const double rms_no_ff = SteadyStateRms(no_ff, &max_e);
  std::cout << "se3 (no Omega_d feed-forward): RMS = " << rms_no_ff << " m, max " << max_e
            << " m\n";
  EXPECT_LT(rms_no_ff, 0.02);
}

}  // namespace
}  // namespace rotorlab
