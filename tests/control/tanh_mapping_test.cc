// Outer-loop tanh mapping and its exact-inverse alternative (spec §6, §17.2 T-C5).
#include "rotorlab/control/laws/tanh_mapping.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rotorlab/core/rng.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab::laws {
namespace {

constexpr double kMass = 2.75;
constexpr double kG = 9.81;
constexpr double kMaxTilt = 0.5235987755982988;  // 30°

TEST(TanhMapping, HoverIsExact) {
  const TiltMappingLimits limits;
  const ThrustAndAttitude h = MapTanhWithThrust(Vec3::Zero(), 0.7, 0.0, 0.0, kMass, kG, limits);
  EXPECT_EQ(h.thrust_N, kMass * kG);
  EXPECT_EQ(h.phi_d, 0.0);
  EXPECT_EQ(h.theta_d, 0.0);
  const ThrustAndAttitude x = MapExactInverse(Vec3::Zero(), -2.0, kMass, kG, limits);
  EXPECT_EQ(x.thrust_N, kMass * kG);
  EXPECT_EQ(x.phi_d, 0.0);
  EXPECT_EQ(x.theta_d, 0.0);
}

TEST(TanhMapping, TiltAndThrustBoundsHoldForAnyInput) {
  const TiltMappingLimits limits;
  Rng rng(42);
  for (int i = 0; i < 20000; ++i) {
    // Magnitudes from 1e-3 to 1e4 m/s², any direction; measured angles anywhere in ±1.5 rad.
    const double scale = std::pow(10.0, rng.Uniform(-3.0, 4.0));
    const Vec3 u = scale * Vec3(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    const double yaw = rng.Uniform(-kPi, kPi);
    const double phi_hat = rng.Uniform(-1.5, 1.5), theta_hat = rng.Uniform(-1.5, 1.5);
    const AttitudeSetpoint sp = MapTanh(u, yaw, kG, limits);
    // tanh saturates to exactly 1.0 in double precision for huge arguments, hence ≤.
    ASSERT_LE(std::abs(sp.phi_d), kMaxTilt);
    ASSERT_LE(std::abs(sp.theta_d), kMaxTilt);
    ASSERT_GE(sp.vertical_accel, 0.3 * kG);
    const double thrust =
        TiltCompensatedThrust(kMass, sp.vertical_accel, phi_hat, theta_hat, limits.min_cos_tilt);
    ASSERT_LE(thrust, 2.0 * kMass * sp.vertical_accel * (1.0 + 1e-15));
    ASSERT_GE(thrust, kMass * sp.vertical_accel);
    const ThrustAndAttitude x = MapExactInverse(u, yaw, kMass, kG, limits);
    ASSERT_LE(std::abs(x.phi_d), kMaxTilt * (1.0 + 1e-15));
    ASSERT_LE(std::abs(x.theta_d), kMaxTilt * (1.0 + 1e-15));
  }
  // Strictly inside the limit while the argument is moderate.
  const AttitudeSetpoint sp = MapTanh(Vec3(30.0, -30.0, 0.0), 0.0, kG, limits);
  EXPECT_LT(std::abs(sp.theta_d), kMaxTilt);
  EXPECT_LT(std::abs(sp.phi_d), kMaxTilt);
}

TEST(TanhMapping, SmallSignalLimitIsTheLinearInverse) {
  // θ_d = θ_max tanh(x/θ_max) = x − x³/(3θ_max²) + O(x⁵) with x = a_f/g (u_z = 0), and likewise
  // φ_d with x = −a_l/g: the linear inverse to relative order (x/θ_max)²/3 (1.3e-8 at 1e-3 m/s²).
  const TiltMappingLimits limits;
  auto cubic = [](double x) { return x - x * x * x / (3.0 * kMaxTilt * kMaxTilt); };
  for (double yaw : {0.0, 0.9, -2.4}) {
    const double a = 1e-3;
    const Vec3 u(a * 0.6, -a * 0.8, 0.0);
    const double a_f = u.x() * std::cos(yaw) + u.y() * std::sin(yaw);
    const double a_l = -u.x() * std::sin(yaw) + u.y() * std::cos(yaw);
    const AttitudeSetpoint sp = MapTanh(u, yaw, kG, limits);
    EXPECT_NEAR(sp.theta_d, a_f / kG, 2e-8 * std::abs(a_f / kG));
    EXPECT_NEAR(sp.phi_d, -a_l / kG, 2e-8 * std::abs(a_l / kG));
    EXPECT_NEAR(sp.theta_d, cubic(a_f / kG), 1e-15 * std::abs(a_f / kG));
    EXPECT_NEAR(sp.phi_d, cubic(-a_l / kG), 1e-15 * std::abs(a_l / kG));
    EXPECT_EQ(sp.vertical_accel, kG);
  }
}

TEST(TanhMapping, SmallSignalThrustVectorIsTheRequestedAcceleration) {
  // Sign conventions: with the setpoint attitude, U1 R e3 / m − g e3 ≈ u (first order in u).
  const TiltMappingLimits limits;
  for (double yaw : {0.0, 0.5, 2.0, -1.2}) {
    const Vec3 u(0.02, -0.015, 0.01);
    const AttitudeSetpoint sp = MapTanh(u, yaw, kG, limits);
    const Vec3 eta(sp.phi_d, sp.theta_d, yaw);
    const double thrust =
        TiltCompensatedThrust(kMass, sp.vertical_accel, sp.phi_d, sp.theta_d, limits.min_cos_tilt);
    const Vec3 a = ThrustDirectionW(eta) * thrust / kMass - Vec3(0, 0, kG);
    EXPECT_LT((a - u).norm(), 1e-5 * u.norm());
  }
}

TEST(TanhMapping, VerticalFloorAndTiltCompensation) {
  const TiltMappingLimits limits;
  // A large downward request is floored at w_min = 0.3 g.
  EXPECT_DOUBLE_EQ(MapTanh(Vec3(0, 0, -50.0), 0.0, kG, limits).vertical_accel, 0.3 * kG);
  // U1 cos φ cos θ = m w while the tilt is above the c_min floor; the floor caps it at 2 m w.
  const double w = 11.0;
  EXPECT_EQ(TiltCompensatedThrust(kMass, w, 0.3, -0.2, 0.5),
            TiltCompensatedThrustFromCos(kMass, w, std::cos(0.3), std::cos(-0.2), 0.5));
  EXPECT_NEAR(TiltCompensatedThrust(kMass, w, 0.3, -0.2, 0.5) * std::cos(0.3) * std::cos(-0.2),
              kMass * w, 1e-12);
  EXPECT_DOUBLE_EQ(TiltCompensatedThrust(kMass, w, 1.2, 0.9, 0.5), 2.0 * kMass * w);
}

TEST(ExactInverseMapping, ThrustVectorEqualsTheSaturatedAcceleration) {
  const TiltMappingLimits limits;
  for (double yaw : {0.0, 0.7, -2.9}) {
    for (const Vec3& u : {Vec3(1.0, -2.0, 0.5), Vec3(-0.3, 0.1, -1.0), Vec3(20.0, 5.0, 3.0)}) {
      const ThrustAndAttitude m = MapExactInverse(u, yaw, kMass, kG, limits);
      const double w = std::max(u.z() + kG, 0.3 * kG);
      // Expected: each heading-frame component saturated to w tan θ_max by tanh.
      const double c = std::cos(yaw), s = std::sin(yaw), a_max = w * std::tan(kMaxTilt);
      const double a_f = a_max * std::tanh((u.x() * c + u.y() * s) / a_max);
      const double a_l = a_max * std::tanh((-u.x() * s + u.y() * c) / a_max);
      const Vec3 expected(a_f * c - a_l * s, a_f * s + a_l * c, w);
      const Vec3 f = ThrustDirectionW(Vec3(m.phi_d, m.theta_d, yaw)) * m.thrust_N / kMass;
      EXPECT_LT((f - expected).norm(), 1e-12 * expected.norm());
    }
  }
}

}  // namespace
}  // namespace rotorlab::laws
