// The dual-loop sliding-mode cascade (spec §5, §6, §7.1, §8, §11.2): names, LQR surfaces, hover,
// signs and wiring of each channel, d̂ cancellation, rates, Clone/Reset, parameter validation.
#include "rotorlab/control/sliding_mode_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rotorlab/control/laws/lqr_design.h"
#include "rotorlab/core/rotation.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {
namespace {

ControllerContext Context() {
  ControllerContext c;
  c.model = PaperAirframe();
  return c;
}

SlidingModeParams AllDefaults(int i) {
  switch (i) {
    case 0:
      return SmcDefaults();
    case 1:
      return SmcSatDefaults();
    case 2:
      return FsmcDefaults();
    default:
      return DlsdfDefaults();
  }
}

ControlInput Hover(const Vec3& p = Vec3(0.5, -1.0, 2.0)) {
  ControlInput in;
  in.outer_tick = true;
  in.state.p_W = p;
  in.ref.p_W = p;
  return in;
}

TEST(SlidingModeController, NamesFollowTheReachingLaw) {
  const ControllerContext ctx = Context();
  EXPECT_EQ(SlidingModeController(SmcDefaults(), ctx).name(), "smc");
  EXPECT_EQ(SlidingModeController(SmcSatDefaults(), ctx).name(), "smc_sat");
  EXPECT_EQ(FuzzySlidingModeController(SmcDefaults(), ctx).name(), "fsmc");
  EXPECT_EQ(DlsdfSlidingModeController(SmcDefaults(), ctx).name(), "dlsdf");
  EXPECT_EQ(FuzzySlidingModeController(DlsdfDefaults(), ctx).params().reaching,
            ReachingLaw::kFuzzy2D);
  for (int i = 0; i < 4; ++i) {
    const auto c = MakeSlidingModeController(AllDefaults(i), ctx);
    EXPECT_EQ(c->name(), SlidingControllerName(AllDefaults(i).reaching));
    EXPECT_EQ(c->Clone()->name(), c->name());
  }
  EXPECT_NE(dynamic_cast<DlsdfSlidingModeController*>(
                MakeSlidingModeController(DlsdfDefaults(), ctx)->Clone().get()),
            nullptr);
}

TEST(SlidingModeController, InputGainsAreThePaperBMatrix) {
  // §2.1 / E10: 3.834, 3.834, 8.333.
  const SlidingModeController c(SmcDefaults(), Context());
  EXPECT_NEAR(c.input_gain(SlidingChannel::kRoll), 3.834, 1e-3);
  EXPECT_NEAR(c.input_gain(SlidingChannel::kPitch), 3.834, 1e-3);
  EXPECT_NEAR(c.input_gain(SlidingChannel::kYaw), 8.333, 1e-3);
  EXPECT_EQ(c.input_gain(SlidingChannel::kX), 1.0);
}

TEST(LqrSurface, SlopeRoundTripsWithTheWeight) {
  for (double b : {1.0, 3.834, 8.333}) {
    for (double lambda : {0.5, 0.8, 1.0, 4.0, 10.0}) {
      const double q = 4.0 * std::pow(lambda, 4) / (b * b);
      EXPECT_NEAR(laws::SlidingSlopeFromLqrWeight(b, q), lambda, 1e-13 * lambda);
    }
  }
}

TEST(LqrSurface, DefaultWeightsGiveTheSpecSlopes) {
  SlidingModeParams p = DlsdfDefaults();
  p.surface_from_lqr = true;
  // The λ written in the params is ignored (and not validated) when the surface comes from q.
  p.roll.lambda = -1.0;
  EXPECT_TRUE(p.Validate().empty());
  const SlidingModeController c(p, Context());
  const std::pair<SlidingChannel, double> expected[] = {
      {SlidingChannel::kX, 0.8},     {SlidingChannel::kY, 0.8},      {SlidingChannel::kZ, 1.0},
      {SlidingChannel::kRoll, 10.0}, {SlidingChannel::kPitch, 10.0}, {SlidingChannel::kYaw, 4.0}};
  for (const auto& [ch, lambda] : expected) {
    // The default q are rounded to 4-5 digits (§8), so λ matches to ~1e-4 relative.
    EXPECT_NEAR(c.gains(ch).lambda, lambda, 2e-4 * lambda);
    EXPECT_NEAR(c.gains(ch).lambda,
                laws::SlidingSlopeFromLqrWeight(c.input_gain(ch),
                                                ch <= SlidingChannel::kZ
                                                    ? p.lqr_q_position[static_cast<int>(ch)]
                                                    : p.lqr_q_attitude[static_cast<int>(ch) - 3]),
                1e-15 * lambda);
  }
  // The other gains are the params'.
  EXPECT_EQ(c.gains(SlidingChannel::kRoll).rho, p.roll.rho);
  EXPECT_EQ(c.gains(SlidingChannel::kYaw).k, p.yaw.k);
}

TEST(SlidingModeController, HoverGivesHoverThrustAndZeroTorqueForEveryFamily) {
  for (int i = 0; i < 4; ++i) {
    for (bool exact : {false, true}) {
      SlidingModeParams p = AllDefaults(i);
      p.exact_inverse_mapping = exact;
      auto c = MakeSlidingModeController(p, Context());
      ControlInput in = Hover();
      Command cmd;
      for (int n = 0; n < 20; ++n) {
        in.outer_tick = (n % 5 == 0);
        cmd = c->Compute(in);
      }
      EXPECT_EQ(cmd.thrust_N, PaperAirframe().hover_thrust_N()) << c->name();
      EXPECT_EQ(cmd.tau_B, Vec3::Zero()) << c->name();
    }
  }
}

TEST(SlidingModeController, DisturbanceEstimateIsSubtractedInEveryChannel) {
  // At zero error Ψ = 0 and s = 0, so u_c = −d̂_c/b_c exactly (§11.2).
  const QuadrotorParams m = PaperAirframe();
  for (int i = 0; i < 4; ++i) {
    auto c = MakeSlidingModeController(AllDefaults(i), Context());
    ControlInput in = Hover();
    in.dhat.translational = Vec3(0.0, 0.0, 1.0);
    in.dhat.rotational = Vec3(0.5, -0.25, 2.0);
    const Command cmd = c->Compute(in);
    EXPECT_NEAR(cmd.thrust_N, m.mass_kg * (m.gravity_mps2 - 1.0), 1e-12);
    EXPECT_NEAR(cmd.tau_B.x(), -m.inertia_kgm2.x() * 0.5, 1e-14);
    EXPECT_NEAR(cmd.tau_B.y(), m.inertia_kgm2.y() * 0.25, 1e-14);
    EXPECT_NEAR(cmd.tau_B.z(), -m.inertia_kgm2.z() * 2.0, 1e-14);
  }
  // A horizontal estimate tilts the setpoint against it: d̂_x > 0 → u_x < 0 → θ_d < 0.
  auto c = MakeSlidingModeController(DlsdfDefaults(), Context());
  ControlInput in = Hover();
  in.dhat.translational = Vec3(0.4, 0.0, 0.0);
  c->Compute(in);
  EXPECT_LT(c->attitude_setpoint().theta_d, 0.0);
  EXPECT_NEAR(c->channel(SlidingChannel::kX).u, -0.4, 1e-15);
}

TEST(SlidingModeController, OuterLawFeedsTheMappingAndTheFilteredInnerLaw) {
  // Vehicle 0.1 m off in y at rest, attitude level: e_y = 0.1, ė_y = 0. On the first tick the
  // filters are at rest, so the roll channel has e = ė = 0 and u = φ̈_c/b = ω_f² φ_d/b, i.e.
  // τ_x = J_φ ω_f² φ_d with φ_d = φ_max tanh(−u_y/(φ_max g)) (ψ = 0).
  for (int i = 0; i < 4; ++i) {
    const SlidingModeParams p = AllDefaults(i);
    auto c = MakeSlidingModeController(p, Context());
    ControlInput in = Hover();
    in.state.p_W.y() -= 0.1;
    const Command cmd = c->Compute(in);
    const laws::ChannelResult expected_y = laws::ComputeSlidingChannel(
        laws::ReachingOptions{p.reaching, p.t_norm, p.alpha}, p.y, {}, 0.1, 0.0, 0.0, 0.0);
    EXPECT_NEAR(c->channel(SlidingChannel::kY).u, expected_y.u, 1e-14);
    EXPECT_GT(expected_y.u, 0.0);
    const double phi_d = p.max_tilt_rad * std::tanh(-expected_y.u / (p.max_tilt_rad * 9.81));
    EXPECT_NEAR(c->attitude_setpoint().phi_d, phi_d, 1e-14);
    const double w_f = p.command_filter_omega_radps;
    EXPECT_NEAR(cmd.tau_B.x(), PaperAirframe().inertia_kgm2.x() * w_f * w_f * phi_d, 1e-12);
    EXPECT_LT(cmd.tau_B.x(), 0.0);  // negative roll pushes toward +y
    EXPECT_EQ(cmd.tau_B.y(), 0.0);
  }
}

TEST(SlidingModeController, ErrorSignsGiveCorrectingCommands) {
  // Below the reference: more thrust; behind in x: pitch torque toward +x (θ > 0 tilts thrust to
  // +x, spec §0); yaw short of the reference: positive yaw torque.
  for (int i = 0; i < 4; ++i) {
    {
      auto c = MakeSlidingModeController(AllDefaults(i), Context());
      ControlInput in = Hover();
      in.state.p_W.z() -= 0.1;
      EXPECT_GT(c->Compute(in).thrust_N, PaperAirframe().hover_thrust_N());
    }
    {
      auto c = MakeSlidingModeController(AllDefaults(i), Context());
      ControlInput in = Hover();
      in.state.p_W.x() -= 0.1;
      const Command cmd = c->Compute(in);
      EXPECT_GT(cmd.tau_B.y(), 0.0);
      EXPECT_EQ(cmd.tau_B.x(), 0.0);
    }
    {
      auto c = MakeSlidingModeController(AllDefaults(i), Context());
      ControlInput in = Hover();
      in.ref.yaw = 0.2;
      EXPECT_GT(c->Compute(in).tau_B.z(), 0.0);
    }
  }
}

TEST(SlidingModeController, AttitudeChannelsCloseTheDesignModelToTheReachingDynamics) {
  // On the design model φ̈ = a1 θ̇ψ̇ + b_φ U2 (etc., §2.4) at η̂ = 0, where η̇ = ω, the inner law
  // must give ṡ = −ρ s − k Ψ in each attitude channel: this checks the sign and index of every
  // coupling term f_c and of b_c. An airframe with J_φ ≠ J_θ makes a3 ≠ 0.
  ControllerContext ctx = Context();
  ctx.model.inertia_kgm2 = Vec3(0.05, 0.08, 0.12);
  const Vec3& J = ctx.model.inertia_kgm2;
  const double l = ctx.model.arm_length_m;
  const Vec3 a((J.y() - J.z()) / J.x(), (J.z() - J.x()) / J.y(), (J.x() - J.y()) / J.z());
  const Vec3 b(l / J.x(), l / J.y(), 1.0 / J.z());
  for (int i = 0; i < 4; ++i) {
    auto c = MakeSlidingModeController(AllDefaults(i), ctx);
    ControlInput in = Hover();
    in.state.w_B = Vec3(0.3, -0.5, 0.8);
    in.ref.yaw = 0.05;
    in.ref.yaw_rate = 0.2;
    in.ref.yaw_acc = -0.1;
    const Command cmd = c->Compute(in);
    const Vec3 w = in.state.w_B;
    const Vec3 U(cmd.tau_B.x() / l, cmd.tau_B.y() / l, cmd.tau_B.z());
    const Vec3 eta_ddot(a.x() * w.y() * w.z() + b.x() * U.x(),
                        a.y() * w.x() * w.z() + b.y() * U.y(),
                        a.z() * w.x() * w.y() + b.z() * U.z());
    const laws::FilteredCommand& rc = c->roll_command();
    const laws::FilteredCommand& pc = c->pitch_command();
    const Vec3 r_ddot(rc.x_ddot, pc.x_ddot, in.ref.yaw_acc);
    const SlidingChannel chans[] = {SlidingChannel::kRoll, SlidingChannel::kPitch,
                                    SlidingChannel::kYaw};
    for (int k = 0; k < 3; ++k) {
      const laws::ChannelResult& ch = c->channel(chans[k]);
      const SlidingChannelGains& g = c->gains(chans[k]);
      const double s_dot = r_ddot[k] - eta_ddot[k] + g.lambda * ch.e_dot;
      EXPECT_NEAR(s_dot, -g.rho * ch.s - g.k * ch.psi, 1e-12) << c->name() << " channel " << k;
    }
    EXPECT_NEAR(c->channel(SlidingChannel::kYaw).e, 0.05, 1e-15);
    EXPECT_NEAR(c->channel(SlidingChannel::kYaw).e_dot, 0.2 - 0.8, 1e-15);
  }
}

TEST(SlidingModeController, YawErrorIsWrapped) {
  auto c = MakeSlidingModeController(DlsdfDefaults(), Context());
  ControlInput in = Hover();
  in.ref.yaw = kPi - 0.05;
  in.state.euler.z() = -kPi + 0.05 + 4.0 * kPi;  // unwrapped yaw, 0.1 rad past the reference
  const Command cmd = c->Compute(in);
  EXPECT_NEAR(c->channel(SlidingChannel::kYaw).e, -0.1, 1e-12);
  EXPECT_LT(cmd.tau_B.z(), 0.0);
}

TEST(SlidingModeController, ThrustIsTiltCompensatedAtTheInnerRate) {
  auto c = MakeSlidingModeController(FsmcDefaults(), Context());
  ControlInput in = Hover();
  c->Compute(in);
  in.outer_tick = false;
  in.state.euler = Vec3(0.2, -0.1, 0.0);
  const Command cmd = c->Compute(in);
  EXPECT_NEAR(cmd.thrust_N * std::cos(0.2) * std::cos(-0.1), PaperAirframe().hover_thrust_N(),
              1e-12);
}

TEST(SlidingModeController, OuterLoopRunsOnlyOnOuterTicks) {
  auto c = MakeSlidingModeController(SmcDefaults(), Context());
  ControlInput in = Hover();
  in.ref.p_W.x() += 0.2;
  c->Compute(in);
  const laws::AttitudeSetpoint sp = c->attitude_setpoint();
  EXPECT_GT(sp.theta_d, 0.0);
  in.outer_tick = false;
  in.ref.p_W.x() -= 5.0;
  for (int i = 0; i < 4; ++i) c->Compute(in);
  EXPECT_EQ(c->attitude_setpoint().theta_d, sp.theta_d);
  in.outer_tick = true;
  c->Compute(in);
  EXPECT_LT(c->attitude_setpoint().theta_d, 0.0);
  // The very first call runs the outer loop even when it is not flagged.
  auto fresh = MakeSlidingModeController(SmcDefaults(), Context());
  ControlInput first = Hover();
  first.outer_tick = false;
  first.ref.p_W.x() += 0.2;
  fresh->Compute(first);
  EXPECT_EQ(fresh->attitude_setpoint().theta_d, sp.theta_d);
}

TEST(SlidingModeController, CloneAndResetReproduceTheRun) {
  for (int i = 0; i < 4; ++i) {
    auto a = MakeSlidingModeController(AllDefaults(i), Context());
    ControlInput in = Hover();
    in.state.p_W += Vec3(0.3, -0.2, 0.1);
    in.state.w_B = Vec3(0.1, 0.2, -0.1);
    const Command first = a->Compute(in);
    for (int n = 1; n < 23; ++n) {
      in.outer_tick = (n % 5 == 0);
      a->Compute(in);
    }
    auto b = a->Clone();
    for (int n = 0; n < 30; ++n) {
      in.outer_tick = (n % 5 == 0);
      in.state.euler.x() += 0.001;
      const Command ca = a->Compute(in), cb = b->Compute(in);
      ASSERT_EQ(ca.thrust_N, cb.thrust_N);
      ASSERT_EQ(ca.tau_B, cb.tau_B);
    }
    a->Reset();
    ControlInput again = Hover();
    again.state.p_W += Vec3(0.3, -0.2, 0.1);
    again.state.w_B = Vec3(0.1, 0.2, -0.1);
    const Command after_reset = a->Compute(again);
    EXPECT_EQ(after_reset.thrust_N, first.thrust_N);
    EXPECT_EQ(after_reset.tau_B, first.tau_B);
  }
}

TEST(SlidingModeController, FiniteAndPositiveThrustForWildInputs) {
  for (int i = 0; i < 4; ++i) {
    auto c = MakeSlidingModeController(AllDefaults(i), Context());
    ControlInput in = Hover();
    for (int n = 0; n < 300; ++n) {
      in.outer_tick = (n % 5 == 0);
      in.state.p_W = Vec3(std::sin(n), std::cos(3 * n), std::sin(0.1 * n)) * 50.0;
      in.state.v_W = Vec3(std::cos(n), -std::sin(n), 0.3) * 20.0;
      in.state.euler = Vec3(0.6 * std::sin(n), -0.6 * std::cos(n), 3.0 * std::sin(0.7 * n));
      in.state.w_B = Vec3(std::sin(2 * n), std::cos(5 * n), 0.5) * 5.0;
      const Command cmd = c->Compute(in);
      ASSERT_TRUE(std::isfinite(cmd.thrust_N));
      ASSERT_TRUE(cmd.tau_B.allFinite());
      ASSERT_GT(cmd.thrust_N, 0.0);
      ASSERT_LE(cmd.thrust_N, 2.0 * 2.75 * std::max(9.81 + 200.0, 0.3 * 9.81));
      ASSERT_LE(std::abs(c->attitude_setpoint().phi_d), 0.5235987755982988);
      ASSERT_LE(std::abs(c->attitude_setpoint().theta_d), 0.5235987755982988);
    }
  }
}

TEST(SlidingModeParams, DefaultsAreTheSpecGainsAndValid) {
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(AllDefaults(i).Validate().empty());
  EXPECT_EQ(SmcDefaults().reaching, ReachingLaw::kSign);
  EXPECT_EQ(FsmcDefaults().reaching, ReachingLaw::kFuzzy2D);
  EXPECT_EQ(DlsdfDefaults().reaching, ReachingLaw::kSignedDistance);
  const SlidingModeParams p = DlsdfDefaults();
  EXPECT_EQ(p.x.lambda, 0.8);
  EXPECT_EQ(p.z.rho, 1.5);
  EXPECT_EQ(p.roll.k, 3.0);
  EXPECT_EQ(p.pitch.lambda, 10.0);
  EXPECT_EQ(p.yaw.rho, 6.0);
  EXPECT_EQ(p.yaw.beta_r, 0.2);
  EXPECT_EQ(p.t_norm, fuzzy::TNorm::kProduct);
}

TEST(SlidingModeParams, ValidationNamesTheKey) {
  SlidingModeParams p = SmcDefaults();
  p.x.lambda = 0.0;
  p.roll.phi_s = -1.0;
  p.yaw.beta_r = 1.0;  // β λ = 1: the rotated switching line is no longer stable
  p.alpha = 0.0;
  p.min_cos_tilt = 0.0;
  p.command_filter_omega_radps = std::nan("");
  const ValidationIssues issues = p.Validate();
  auto has = [&](std::string_view key) {
    for (const auto& i : issues) {
      if (i.key == key) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("x.lambda"));
  EXPECT_TRUE(has("roll.phi_s"));
  EXPECT_TRUE(has("yaw.beta_r"));
  EXPECT_TRUE(has("alpha"));
  EXPECT_TRUE(has("min_cos_tilt"));
  EXPECT_TRUE(has("command_filter_omega_radps"));
  EXPECT_EQ(issues.size(), 6u);
  p = SmcDefaults();
  p.surface_from_lqr = true;
  p.lqr_q_attitude[2] = 0.0;
  ASSERT_EQ(p.Validate().size(), 1u);
  EXPECT_EQ(p.Validate()[0].key, "lqr_q_attitude[2]");
}

}  // namespace
}  // namespace rotorlab
