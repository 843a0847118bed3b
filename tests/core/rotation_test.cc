#include "rotorlab/core/rotation.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace rotorlab {
namespace {

TEST(Rotation, MatchesAxisAngleComposition) {
  for (double phi : {-1.2, -0.3, 0.0, 0.4, 1.1}) {
    for (double theta : {-1.0, 0.0, 0.7}) {
      for (double psi : {-3.0, 0.0, 2.0}) {
        const Mat3 expected = (Eigen::AngleAxisd(psi, Vec3::UnitZ()) *
                               Eigen::AngleAxisd(theta, Vec3::UnitY()) *
                               Eigen::AngleAxisd(phi, Vec3::UnitX()))
                                  .toRotationMatrix();
        const Vec3 eta(phi, theta, psi);
        EXPECT_LT((RotationZYX(eta) - expected).norm(), 1e-14);
        EXPECT_LT((ThrustDirectionW(eta) - expected.col(2)).norm(), 1e-14);
      }
    }
  }
}

TEST(Rotation, SignConventionsOfSpec) {
  // +theta tilts thrust toward +x; +phi toward -y (spec §0).
  EXPECT_GT(ThrustDirectionW(Vec3(0, 0.1, 0)).x(), 0.0);
  EXPECT_LT(ThrustDirectionW(Vec3(0.1, 0, 0)).y(), 0.0);
}

TEST(Rotation, EulerRateMatrixMatchesFiniteDifference) {
  // R' = R [w]x for eta' = W w: check by differencing R along eta' = W w.
  const Vec3 eta(0.3, -0.4, 1.0), w(0.5, -0.2, 0.7);
  const Vec3 eta_dot = EulerRateMatrix(eta) * w;
  const double h = 1e-6;
  const Mat3 dR = (RotationZYX(eta + h * eta_dot) - RotationZYX(eta - h * eta_dot)) / (2 * h);
  Mat3 wx;
  wx << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  EXPECT_LT((dR - RotationZYX(eta) * wx).norm(), 1e-8);
}

TEST(Rotation, WrapAngle) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.5), 0.5);
  EXPECT_NEAR(WrapAngle(2 * kPi + 0.5), 0.5, 1e-15);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-15);
  EXPECT_NEAR(WrapAngle(kPi), kPi, 1e-15);
  EXPECT_NEAR(WrapAngle(-3 * kPi / 2), kPi / 2, 1e-15);
}

TEST(Rotation, Tilt) {
  EXPECT_NEAR(TiltAngle(Vec3(0.2, 0, 1.0)), 0.2, 1e-14);
  EXPECT_NEAR(TiltAngle(Vec3::Zero()), 0.0, 1e-14);
}

}  // namespace
}  // namespace rotorlab
