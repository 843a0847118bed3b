#include "rotorlab/dynamics/mixer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rotorlab/core/rng.h"

namespace rotorlab {
namespace {

// The eq. (15) matrix acting on (U1, U2, U3, U4) with U2 = tau_x/l, U3 = tau_y/l.
Eigen::Matrix4d MixMatrix(const QuadrotorParams& p) {
  const double kt = p.thrust_coeff, kd = p.drag_coeff;
  Eigen::Matrix4d M;
  M << kt, kt, kt, kt, 0, -kt, 0, kt, -kt, 0, kt, 0, -kd, kd, -kd, kd;
  return M;
}

Eigen::Vector4d AsU(const QuadrotorParams& p, const Command& c) {
  return {c.thrust_N, c.tau_B.x() / p.arm_length_m, c.tau_B.y() / p.arm_length_m, c.tau_B.z()};
}

Command CommandOf(double thrust, const Vec3& tau) {
  Command c;
  c.thrust_N = thrust;
  c.tau_B = tau;
  return c;
}

TEST(Mixer, SquaredSpeedsInvertTheMixMatrix) {
  for (const QuadrotorParams& p : {PaperAirframe(), RealisticAirframe()}) {
    const Mixer mixer(p);
    const Command c = CommandOf(30.0, Vec3(0.4, -0.7, 0.9));
    const Vec4 w = mixer.SquaredSpeeds(c);
    const Eigen::Vector4d U = AsU(p, c);
    EXPECT_LT((MixMatrix(p) * w - U).norm(), 1e-12 * U.norm());
    // The spec's closed form, rotor 1.
    const double kt = p.thrust_coeff, kd = p.drag_coeff;
    EXPECT_NEAR(w[0], U[0] / (4 * kt) - U[2] / (2 * kt) - U[3] / (4 * kd), 1e-12 * w.norm());
  }
}

// T-M2: U -> w -> U is exact (to rounding) when no rotor is clipped.
TEST(Mixer, RoundTripIsExactWhenUnsaturated) {
  for (const QuadrotorParams& p : {PaperAirframe(), RealisticAirframe()}) {
    const Mixer mixer(p);
    Rng rng(7);
    const double mg = p.hover_thrust_N();
    for (int i = 0; i < 200; ++i) {
      // Within these bounds every rotor stays in (0, F_max) for both airframes.
      const Command c = CommandOf(mg * rng.Uniform(0.6, 1.4),
                                  Vec3(rng.Uniform(-0.5, 0.5), rng.Uniform(-0.5, 0.5),
                                       rng.Uniform(-0.5, 0.5) * p.drag_coeff / p.thrust_coeff));
      const MixerOutput out = mixer.Mix(c);
      ASSERT_FALSE(out.saturated) << i;
      EXPECT_NEAR(out.achieved.thrust_N, c.thrust_N, 1e-12 * mg);
      EXPECT_LT((out.achieved.tau_B - c.tau_B).norm(), 1e-12 * mg);
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(out.rotor_thrust_N[k], p.thrust_coeff * std::pow(out.rotor_speed_cmd[k], 2),
                    1e-12 * mg);
      }
    }
  }
}

TEST(Mixer, HoverCommandGivesHoverSpeed) {
  const QuadrotorParams p = PaperAirframe();
  const MixerOutput out = Mixer(p).Mix(CommandOf(p.hover_thrust_N(), Vec3::Zero()));
  EXPECT_FALSE(out.saturated);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(out.rotor_speed_cmd[k], p.hover_rotor_speed(), 1e-12);
}

// T-M2: when saturated every rotor is inside its limits and the flag is set.
TEST(Mixer, ClipsEachRotorAndFlagsSaturation) {
  QuadrotorParams p = PaperAirframe();
  p.min_rotor_thrust_N = 1.0;
  const Mixer mixer(p);
  const double w_min = p.min_rotor_thrust_N / p.thrust_coeff;
  const double w_max = p.max_rotor_thrust_N / p.thrust_coeff;
  const double mg = p.hover_thrust_N();
  const Command cases[] = {
      CommandOf(3.0 * mg, Vec3::Zero()),    // all four above F_max
      CommandOf(mg, Vec3(5.0, 0.0, 0.0)),   // rotor 2 below F_min, rotor 4 above F_max
      CommandOf(mg, Vec3(0.0, -4.0, 0.0)),  // rotor 1 above, rotor 3 below
      CommandOf(mg, Vec3(0.0, 0.0, 15.0)),  // yaw: rotors 1, 3 below F_min
      CommandOf(0.0, Vec3::Zero()),         // all below F_min
      CommandOf(-mg, Vec3(1.0, 1.0, 1.0)),
  };
  for (const Command& c : cases) {
    const MixerOutput out = mixer.Mix(c);
    EXPECT_TRUE(out.saturated);
    for (int k = 0; k < 4; ++k) {
      const double w = out.rotor_speed_cmd[k] * out.rotor_speed_cmd[k];
      EXPECT_GE(w, w_min * (1 - 1e-14));
      EXPECT_LE(w, w_max * (1 + 1e-14));
      EXPECT_GE(out.rotor_thrust_N[k], p.min_rotor_thrust_N);
      EXPECT_LE(out.rotor_thrust_N[k], p.max_rotor_thrust_N);
    }
    // The achieved command is what the clipped rotors produce.
    const Command f = mixer.Forward(out.rotor_speed_cmd);
    EXPECT_NEAR(out.achieved.thrust_N, f.thrust_N, 1e-12 * mg);
    EXPECT_LT((out.achieved.tau_B - f.tau_B).norm(), 1e-12 * mg);
  }
  // Full-thrust case: each rotor at exactly F_max.
  const MixerOutput top = mixer.Mix(cases[0]);
  EXPECT_NEAR(top.achieved.thrust_N, 4.0 * p.max_rotor_thrust_N, 1e-12 * mg);
}

TEST(Mixer, RotorExactlyOnALimitIsNotSaturated) {
  for (const QuadrotorParams& p : {PaperAirframe(), RealisticAirframe()}) {
    const Mixer mixer(p);
    const double fmax = p.max_rotor_thrust_N;
    Rng rng(11);
    // One rotor at F_max, its opposite at F_min = 0, the others anywhere inside: M^-1 M rounds
    // the limit rotors to either side of the bound, which must not count as saturation.
    for (int trial = 0; trial < 200; ++trial) {
      const int k = trial % 4;
      Vec4 thrust(rng.Uniform(0.1, 0.9), rng.Uniform(0.1, 0.9), rng.Uniform(0.1, 0.9),
                  rng.Uniform(0.1, 0.9));
      thrust *= fmax;
      thrust[k] = fmax;
      thrust[(k + 2) % 4] = 0.0;
      const Command c = mixer.Forward((thrust / p.thrust_coeff).cwiseSqrt());
      const MixerOutput out = mixer.Mix(c);
      EXPECT_FALSE(out.saturated) << p.name << " " << trial;
      EXPECT_NEAR(out.rotor_thrust_N[k], fmax, 1e-12 * fmax);
      EXPECT_NEAR(out.rotor_thrust_N[(k + 2) % 4], 0.0, 1e-12 * fmax);
      // Beyond the limit by more than rounding is saturated.
      Command beyond = c;
      beyond.thrust_N += 1e-6 * fmax;
      EXPECT_TRUE(mixer.Mix(beyond).saturated);
    }
  }
}

TEST(Mixer, NonFiniteCommandIsSaturatedAndOutputFinite) {
  const Mixer mixer(PaperAirframe());
  const MixerOutput out = mixer.Mix(CommandOf(std::nan(""), Vec3::Zero()));
  EXPECT_TRUE(out.saturated);
  EXPECT_TRUE(out.rotor_speed_cmd.allFinite());
}

// T-M2 / D4: effectiveness scales rotor i's thrust and drag in the forward map.
TEST(Mixer, ForwardAppliesEffectiveness) {
  const QuadrotorParams p = RealisticAirframe();
  const Mixer mixer(p);
  const Vec4 omega(510.0, 490.0, 505.0, 495.0);
  const Vec4 eta(0.8, 1.0, 0.9, 1.0);
  const Command c = mixer.Forward(omega, eta);
  Vec4 F, Q;
  for (int k = 0; k < 4; ++k) {
    F[k] = eta[k] * p.thrust_coeff * omega[k] * omega[k];
    Q[k] = eta[k] * p.drag_coeff * omega[k] * omega[k];
  }
  EXPECT_NEAR(c.thrust_N, F.sum(), 1e-12);
  EXPECT_NEAR(c.tau_B.x(), p.arm_length_m * (F[3] - F[1]), 1e-12);
  EXPECT_NEAR(c.tau_B.y(), p.arm_length_m * (F[2] - F[0]), 1e-12);
  EXPECT_NEAR(c.tau_B.z(), -Q[0] + Q[1] - Q[2] + Q[3], 1e-12);
  // Healthy default equals eta = 1.
  const Command h = mixer.Forward(omega);
  const Command h1 = mixer.Forward(omega, Vec4::Ones());
  EXPECT_EQ(h.thrust_N, h1.thrust_N);
  EXPECT_EQ(h.tau_B, h1.tau_B);
  EXPECT_GT(h.thrust_N, c.thrust_N);
}

TEST(Mixer, TorqueSignsOfPlusLayout) {
  // Spec §0: tau_x = l (F4 - F2), tau_y = l (F3 - F1), CCW rotors 1, 3 give -z yaw reaction.
  const QuadrotorParams p = PaperAirframe();
  const Mixer mixer(p);
  const double wh = std::pow(p.hover_rotor_speed(), 2);
  auto with = [&](int k, double scale) {
    Vec4 w = Vec4::Constant(wh);
    w[k] *= scale;
    return mixer.Forward(w.cwiseSqrt());
  };
  EXPECT_GT(with(3, 1.1).tau_B.x(), 0.0);
  EXPECT_LT(with(1, 1.1).tau_B.x(), 0.0);
  EXPECT_GT(with(2, 1.1).tau_B.y(), 0.0);
  EXPECT_LT(with(0, 1.1).tau_B.y(), 0.0);
  EXPECT_LT(with(0, 1.1).tau_B.z(), 0.0);
  EXPECT_GT(with(1, 1.1).tau_B.z(), 0.0);
}

}  // namespace
}  // namespace rotorlab
