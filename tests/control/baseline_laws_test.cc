// The baselines' pure laws (laws/thrust_vector.h, laws/attitude_geometry.h): the thrust-vector
// limits and attitude of pid and pd, PX4's quaternion attitude P, the SE(3) desired attitude and
// attitude error, and the rigid-body torque; their signs, limits and closed forms.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "rotorlab/control/laws/attitude_geometry.h"
#include "rotorlab/control/laws/thrust_vector.h"
#include "rotorlab/core/rng.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab::laws {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Quaterniond FromEuler(const Vec3& euler) {
  return Eigen::Quaterniond(RotationZYX(euler));
}

Vec3 Vee(const Mat3& S) {
  return Vec3(S(2, 1), S(0, 2), S(1, 0));
}

// ---- thrust vector (pid, pd) ----

TEST(LimitThrustVector, TiltIsCappedAndVerticalHasPriority) {
  const double tilt = 0.4;
  const LimitedThrust a = LimitThrustVector(Vec3(30.0, -40.0, 9.0), tilt, 1.0, 100.0);
  EXPECT_NEAR(std::atan2(a.f.head<2>().norm(), a.f.z()), tilt, 1e-12);
  EXPECT_EQ(a.f.z(), 9.0);
  // Direction of the horizontal part is kept.
  EXPECT_NEAR(a.f.x() / a.f.y(), 30.0 / -40.0, 1e-12);
  // Magnitude limit: the vertical part is kept, the horizontal part gives way.
  const LimitedThrust b = LimitThrustVector(Vec3(5.0, 0.0, 12.0), 1.2, 1.0, 13.0);
  EXPECT_EQ(b.f.z(), 12.0);
  EXPECT_NEAR(b.f.norm(), 13.0, 1e-12);
  EXPECT_FALSE(b.vertical_at_max);
  const LimitedThrust c = LimitThrustVector(Vec3(1.0, 0.0, 20.0), 1.2, 1.0, 13.0);
  EXPECT_TRUE(c.vertical_at_max);
  EXPECT_EQ(c.f, Vec3(0.0, 0.0, 13.0));
  const LimitedThrust d = LimitThrustVector(Vec3(0.0, 0.0, -5.0), 1.2, 2.0, 13.0);
  EXPECT_TRUE(d.vertical_at_min);
  EXPECT_EQ(d.f, Vec3(0.0, 0.0, 2.0));
  // Inside all limits nothing changes.
  const Vec3 f(0.3, -0.2, 9.0);
  EXPECT_EQ(LimitThrustVector(f, 0.5, 1.0, 20.0).f, f);
}

// For any force: f_min ≤ f_z ≤ f_max, the tilt within the cap, |f| ≤ f_max whenever the vertical
// part leaves room, the horizontal direction kept, and a second pass changes nothing.
TEST(LimitThrustVector, LimitsHoldForAnyForce) {
  Rng rng(7);
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::pow(10.0, rng.Uniform(-2.0, 3.0));
    const Vec3 f = scale * Vec3(rng.Gaussian(), rng.Gaussian(), rng.Gaussian());
    const double tilt = rng.Uniform(0.05, 1.4);
    const double f_min = rng.Uniform(0.0, 5.0);
    const double f_max = f_min + rng.Uniform(0.0, 40.0);
    const LimitedThrust l = LimitThrustVector(f, tilt, f_min, f_max);
    ASSERT_GE(l.f.z(), f_min);
    ASSERT_LE(l.f.z(), f_max);
    const double h = l.f.head<2>().norm();
    ASSERT_LE(h, l.f.z() * std::tan(tilt) * (1.0 + 1e-14));
    ASSERT_LE(l.f.norm(), f_max * (1.0 + 1e-14));
    ASSERT_EQ(l.vertical_at_min, f.z() < f_min);
    ASSERT_EQ(l.vertical_at_max, f.z() > f_max);
    // Only shortened: each horizontal component keeps its sign and does not grow.
    for (int k = 0; k < 2; ++k) {
      ASSERT_LE(std::abs(l.f[k]), std::abs(f[k]));
      ASSERT_GE(l.f[k] * f[k], 0.0);
    }
    const LimitedThrust again = LimitThrustVector(l.f, tilt, f_min, f_max);
    ASSERT_NEAR((again.f - l.f).norm(), 0.0, 1e-13 * (1.0 + l.f.norm()));
  }
}

// f_max = ∞ is the pd form: the floor and the tilt cap only, the magnitude unbounded.
TEST(LimitThrustVector, InfiniteMaximumLeavesTheFloorAndTheTiltCap) {
  const double tilt = 0.5, g = 9.81;
  const LimitedThrust big = LimitThrustVector(Vec3(0.0, 0.0, 1e6), tilt, 0.3 * g, kInf);
  EXPECT_EQ(big.f, Vec3(0.0, 0.0, 1e6));
  EXPECT_FALSE(big.vertical_at_max);
  const LimitedThrust low = LimitThrustVector(Vec3(40.0, 30.0, -50.0), tilt, 0.3 * g, kInf);
  EXPECT_EQ(low.f.z(), 0.3 * g);
  EXPECT_TRUE(low.vertical_at_min);
  EXPECT_NEAR(std::atan2(low.f.head<2>().norm(), low.f.z()), tilt, 1e-12);
  EXPECT_NEAR(low.f.x() / low.f.y(), 40.0 / 30.0, 1e-12);
}

TEST(AttitudeFromThrustDirection, RecoversTheThrustAxisAndHeading) {
  for (double yaw : {-2.5, -0.3, 0.0, 1.0, 3.0}) {
    const Vec3 f(1.5, -2.0, 9.0);
    const Vec3 eta = AttitudeFromThrustDirection(f, yaw);
    EXPECT_LT((ThrustDirectionW(eta) - f.normalized()).norm(), 1e-12);
    EXPECT_NEAR(WrapAngle(eta.z() - yaw), 0.0, 1e-12);
  }
  EXPECT_LT(AttitudeFromThrustDirection(Vec3(0, 0, 1), 0.0).norm(), 1e-15);
}

// Signs (spec §0, z up, ZYX): thrust tilted toward +x is a positive pitch, toward +y a negative
// roll; the tilt of the attitude is the angle of f from the vertical.
TEST(AttitudeFromThrustDirection, SignsAndTiltFollowTheConventions) {
  const double a = 0.4;
  const Vec3 forward = AttitudeFromThrustDirection(Vec3(a, 0.0, 1.0), 0.0);
  EXPECT_GT(forward.y(), 0.0);
  EXPECT_NEAR(forward.x(), 0.0, 1e-15);
  const Vec3 left = AttitudeFromThrustDirection(Vec3(0.0, a, 1.0), 0.0);
  EXPECT_LT(left.x(), 0.0);
  EXPECT_NEAR(left.y(), 0.0, 1e-15);
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 f(rng.Gaussian(), rng.Gaussian(), rng.Uniform(0.1, 3.0));
    const Vec3 eta = AttitudeFromThrustDirection(f, rng.Uniform(-kPi, kPi));
    ASSERT_NEAR(TiltAngle(eta), std::acos(f.z() / f.norm()), 1e-12);
  }
}

// ---- attitude on rotations (pid, se3) and the rigid-body torque (pid, se3, pd) ----

TEST(AttitudeRateSetpoint, ZeroErrorGivesZeroRate) {
  const Eigen::Quaterniond q = FromEuler(Vec3(0.1, -0.2, 1.0));
  EXPECT_LT(AttitudeRateSetpoint(q, q, Vec3(6.5, 6.5, 2.8), 0.4).norm(), 1e-14);
}

TEST(AttitudeRateSetpoint, SmallErrorsGiveTheGainsTimesTheAngle) {
  const Vec3 k(6.5, 5.0, 2.8);
  const double a = 1e-4;
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  // Yaw: the yaw weight is compensated, so the small-angle gain is k_z.
  const Vec3 yaw = AttitudeRateSetpoint(q, FromEuler(Vec3(0, 0, a)), k, 0.4);
  EXPECT_NEAR(yaw.z(), k.z() * a, 1e-10);
  EXPECT_NEAR(yaw.head<2>().norm(), 0.0, 1e-14);
  const Vec3 roll = AttitudeRateSetpoint(q, FromEuler(Vec3(a, 0, 0)), k, 0.4);
  EXPECT_NEAR(roll.x(), k.x() * a, 1e-10);
  EXPECT_NEAR(roll.tail<2>().norm(), 0.0, 1e-14);
  const Vec3 pitch = AttitudeRateSetpoint(q, FromEuler(Vec3(0, -a, 0)), k, 0.4);
  EXPECT_NEAR(pitch.y(), -k.y() * a, 1e-10);
}

TEST(AttitudeRateSetpoint, TiltIsCorrectedBeforeYaw) {
  const Vec3 k(6.5, 6.5, 2.8);
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond q_d = FromEuler(Vec3(0.3, -0.2, 2.0));
  // Yaw weight 0: the target is the pure tilt of the current thrust axis onto the desired one,
  // whatever the yaw error (its axis e3 x z_d is horizontal, so no yaw rate).
  const Eigen::Quaterniond tilt =
      Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), q_d * Vec3::UnitZ());
  const Vec3 no_yaw = AttitudeRateSetpoint(q, q_d, k, 0.0);
  EXPECT_LT((no_yaw - k.cwiseProduct(2.0 * tilt.vec())).norm(), 1e-14);
  EXPECT_NEAR(no_yaw.z(), 0.0, 1e-15);
  // Yaw weight 1: the full quaternion error.
  const Vec3 full = AttitudeRateSetpoint(q, q_d, k, 1.0);
  EXPECT_LT((full - k.cwiseProduct(2.0 * q_d.vec())).norm(), 1e-12);
  // A pure-yaw error (same thrust axis) never commands roll or pitch.
  const Eigen::Quaterniond tilted = FromEuler(Vec3(0.2, 0.1, 0.0));
  const Vec3 pure_yaw = AttitudeRateSetpoint(
      tilted, tilted * Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Vec3::UnitZ())), k, 0.4);
  EXPECT_NEAR(pure_yaw.x(), 0.0, 1e-12);
  EXPECT_NEAR(pure_yaw.y(), 0.0, 1e-12);
  EXPECT_GT(pure_yaw.z(), 0.0);
}

// For any attitudes: each component within 2 K_i (K_z/yaw_weight for yaw), the same for q_d and
// −q_d (one rotation), and zero when q_d = q.
TEST(AttitudeRateSetpoint, BoundedAndBlindToTheQuaternionSign) {
  const Vec3 k(6.5, 5.0, 2.8);
  Rng rng(11);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Quaterniond q =
        FromEuler(Vec3(rng.Uniform(-1.4, 1.4), rng.Uniform(-1.4, 1.4), rng.Uniform(-kPi, kPi)));
    const Eigen::Quaterniond q_d =
        FromEuler(Vec3(rng.Uniform(-1.4, 1.4), rng.Uniform(-1.4, 1.4), rng.Uniform(-kPi, kPi)));
    const double yaw_weight = rng.Uniform(0.05, 1.0);
    const Vec3 w = AttitudeRateSetpoint(q, q_d, k, yaw_weight);
    ASSERT_LE(std::abs(w.x()), 2.0 * k.x() * (1.0 + 1e-14));
    ASSERT_LE(std::abs(w.y()), 2.0 * k.y() * (1.0 + 1e-14));
    ASSERT_LE(std::abs(w.z()), 2.0 * k.z() / yaw_weight * (1.0 + 1e-14));
    const Eigen::Quaterniond minus_q_d(-q_d.w(), -q_d.x(), -q_d.y(), -q_d.z());
    ASSERT_LT((AttitudeRateSetpoint(q, minus_q_d, k, yaw_weight) - w).norm(), 1e-9);
    ASSERT_LT(AttitudeRateSetpoint(q, q, k, yaw_weight).norm(), 1e-12);
  }
}

TEST(DesiredAttitudeFromForce, ThrustAxisAlongTheForceAndZyxYawEqualsTheReference) {
  for (double yaw : {-2.8, -0.4, 0.0, 0.9, 3.1}) {
    const Vec3 F(1.5, -2.0, 9.0);
    const DesiredAttitude d = DesiredAttitudeFromForce(F, Vec3::Zero(), Vec3::Zero(), yaw, 0, 0);
    EXPECT_LT((d.R_d.transpose() * d.R_d - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(d.R_d.determinant(), 1.0, 1e-14);
    EXPECT_LT((d.R_d.col(2) - F.normalized()).norm(), 1e-14);
    // ZYX yaw of R_d: atan2(R10, R00).
    EXPECT_NEAR(WrapAngle(std::atan2(d.R_d(1, 0), d.R_d(0, 0)) - yaw), 0.0, 1e-12);
  }
}

TEST(DesiredAttitudeFromForce, TiltedForceGivesTheClosedFormAttitude) {
  // F = (a, 0, g) at yaw 0: a pure pitch θ = atan(a/g). F = (0, a, g): a pure roll φ = −atan(a/g)
  // (+φ tilts the thrust toward −y, spec §0). At yaw ψ the tilt is expressed in the heading frame.
  const double g = 9.81, a = 3.0;
  const DesiredAttitude pitch =
      DesiredAttitudeFromForce(Vec3(a, 0, g), Vec3::Zero(), Vec3::Zero(), 0.0, 0, 0);
  EXPECT_LT((pitch.R_d - RotationZYX(Vec3(0, std::atan(a / g), 0))).norm(), 1e-14);
  const DesiredAttitude roll =
      DesiredAttitudeFromForce(Vec3(0, a, g), Vec3::Zero(), Vec3::Zero(), 0.0, 0, 0);
  EXPECT_LT((roll.R_d - RotationZYX(Vec3(-std::atan(a / g), 0, 0))).norm(), 1e-14);
  const double psi = 0.7;
  const Vec3 forward(std::cos(psi), std::sin(psi), 0.0);
  const DesiredAttitude headed =
      DesiredAttitudeFromForce(a * forward + Vec3(0, 0, g), Vec3::Zero(), Vec3::Zero(), psi, 0, 0);
  EXPECT_LT((headed.R_d - RotationZYX(Vec3(0, std::atan(a / g), psi))).norm(), 1e-14);
}

TEST(DesiredAttitudeFromForce, AngularVelocityAndAccelerationMatchFiniteDifferences) {
  // A smooth, non-trivial force and heading history.
  auto F = [](double t) {
    return Vec3(2.0 * std::sin(1.3 * t), -1.5 * std::cos(0.7 * t), 9.81 + std::sin(2.1 * t));
  };
  auto F_dot = [](double t) {
    return Vec3(2.6 * std::cos(1.3 * t), 1.05 * std::sin(0.7 * t), 2.1 * std::cos(2.1 * t));
  };
  auto F_ddot = [](double t) {
    return Vec3(-3.38 * std::sin(1.3 * t), 0.735 * std::cos(0.7 * t), -4.41 * std::sin(2.1 * t));
  };
  auto yaw = [](double t) { return 0.5 * std::sin(0.9 * t) + 0.3 * t; };
  auto yaw_rate = [](double t) { return 0.45 * std::cos(0.9 * t) + 0.3; };
  auto yaw_acc = [](double t) { return -0.405 * std::sin(0.9 * t); };
  auto At = [&](double t) {
    return DesiredAttitudeFromForce(F(t), F_dot(t), F_ddot(t), yaw(t), yaw_rate(t), yaw_acc(t));
  };
  const double h = 1e-5;
  for (double t : {0.0, 0.8, 2.5, 4.1}) {
    const DesiredAttitude d = At(t);
    const Mat3 R_dot = (At(t + h).R_d - At(t - h).R_d) / (2.0 * h);
    EXPECT_LT((d.w_d - Vee(d.R_d.transpose() * R_dot)).norm(), 1e-8) << t;
    const Vec3 w_dot = (At(t + h).w_d - At(t - h).w_d) / (2.0 * h);
    EXPECT_LT((d.w_dot_d - w_dot).norm(), 1e-7) << t;
    EXPECT_GT(d.w_d.norm(), 0.05);  // the test exercises non-zero rates
  }
}

TEST(AttitudeError, IsSineOfTheAngleAboutTheAxis) {
  const Mat3 R_d = RotationZYX(Vec3(0.2, -0.1, 0.5));
  const Vec3 axis = Vec3(1.0, -2.0, 0.5).normalized();
  for (double angle : {1e-3, 0.3, 1.2}) {
    const Mat3 R = R_d * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((AttitudeError(R, R_d) - std::sin(angle) * axis).norm(), 1e-14);
  }
  EXPECT_LT(AttitudeError(R_d, R_d).norm(), 1e-16);
}

// e_R is antisymmetric in its arguments and never longer than 1 (sin of the angle).
TEST(AttitudeError, IsAntisymmetricAndBounded) {
  Rng rng(5);
  for (int i = 0; i < 2000; ++i) {
    const Mat3 R =
        RotationZYX(Vec3(rng.Uniform(-kPi, kPi), rng.Uniform(-1.5, 1.5), rng.Uniform(-kPi, kPi)));
    const Mat3 R_d =
        RotationZYX(Vec3(rng.Uniform(-kPi, kPi), rng.Uniform(-1.5, 1.5), rng.Uniform(-kPi, kPi)));
    const Vec3 e = AttitudeError(R, R_d);
    ASSERT_LT((e + AttitudeError(R_d, R)).norm(), 1e-14);
    ASSERT_LE(e.norm(), 1.0 + 1e-14);
  }
}

// Euler's equation: with τ the body turns at α, J ω̇ = τ − ω × Jω; no gyroscopic torque at rest
// or about a principal axis.
TEST(TorqueForAngularAcceleration, InvertsEulersEquation) {
  const Vec3 J(0.0652, 0.0652, 0.12);
  const Vec3 alpha(1.0, -2.0, 0.5);
  EXPECT_EQ(TorqueForAngularAcceleration(J, Vec3::Zero(), alpha), J.cwiseProduct(alpha));
  EXPECT_EQ(TorqueForAngularAcceleration(J, Vec3(0.0, 0.0, 3.0), Vec3::Zero()), Vec3::Zero());
  const Vec3 w(0.7, -1.3, 2.2);
  const Vec3 tau = TorqueForAngularAcceleration(J, w, alpha);
  const Vec3 w_dot = (tau - w.cross(J.cwiseProduct(w))).cwiseQuotient(J);
  EXPECT_LT((w_dot - alpha).norm(), 1e-14);
  // The gyroscopic part: J_θ = J_φ here, so the roll-pitch coupling is (J_ψ − J_θ) q r etc.
  const Vec3 gyro = TorqueForAngularAcceleration(J, w, Vec3::Zero());
  EXPECT_NEAR(gyro.x(), (J.z() - J.y()) * w.y() * w.z(), 1e-15);
  EXPECT_NEAR(gyro.z(), 0.0, 1e-15);
}

}  // namespace
}  // namespace rotorlab::laws
