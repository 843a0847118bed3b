#include "rotorlab/core/rotation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace rotorlab {
namespace {

TEST(Rotation, MatchesAxisAngleComposition) {
  for (double phi : {-1.2, -0.3, 0.0, 0.4, 1.1}) {
    for (double theta : {-1.0, 0.0, 0.7}) {
      for (double psi : {-3.0, 0.0, 2.0}) {
        const Mat3 expected =
            (Eigen::AngleAxisd(psi, Vec3::UnitZ()) * Eigen::AngleAxisd(theta, Vec3::UnitY()) *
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

// The definition WrapAngle had before its fast path (issue 8): the same bits everywhere.
double WrapAngleByRemainder(double a) {
  a = std::remainder(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

TEST(Rotation, WrapAngleFastPathIsTheRemainderDefinition) {
  std::vector<double> angles = {0.0,
                                -0.0,
                                kPi,
                                -kPi,
                                2.0 * kPi,
                                -2.0 * kPi,
                                3.0 * kPi,
                                1e300,
                                -1e-300,
                                std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  for (double edge : {kPi, -kPi, 2.0 * kPi, -2.0 * kPi}) {
    angles.push_back(std::nextafter(edge, 0.0));
    angles.push_back(std::nextafter(edge, 10.0 * edge));
  }
  for (int k = -2000; k <= 2000; ++k) angles.push_back(0.00731 * k * k * (k < 0 ? -1 : 1));
  for (double a : angles) {
    const double got = WrapAngle(a), want = WrapAngleByRemainder(a);
    if (std::isnan(want)) {
      EXPECT_TRUE(std::isnan(got)) << a;
    } else {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want)) << a;
    }
  }
}

// RotationZYX and ThrustDirectionW from a shared EulerTrig (the simulator's step) give the bits of
// the closed form written out from the angles.
TEST(Rotation, SharedTrigonometryGivesTheClosedFormBits) {
  for (double phi : {-1.2, -0.3, 0.0, 0.4, 1.1}) {
    for (double theta : {-1.0, -0.0, 0.7}) {
      for (double psi : {-3.0, 0.0, 2.0, 7.5}) {
        const double cf = std::cos(phi), sf = std::sin(phi), ct = std::cos(theta),
                     st = std::sin(theta), cp = std::cos(psi), sp = std::sin(psi);
        Mat3 closed;
        // clang-format off
        closed << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
                  sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
                  -st,     ct * sf,                ct * cf;
        // clang-format on
        const Vec3 eta(phi, theta, psi);
        const EulerTrig trig = CalcEulerTrig(eta);
        EXPECT_EQ(RotationZYX(trig), closed);
        EXPECT_EQ(RotationZYX(eta), closed);
        EXPECT_EQ(ThrustDirectionW(trig), Vec3(closed.col(2)));
        EXPECT_EQ(ThrustDirectionW(eta), Vec3(closed.col(2)));
      }
    }
  }
}

TEST(Rotation, SmallAngleSinCosIsTheLibraryToTheLastBits) {
  // A dense grid over the whole range, both signs, and the tiny angles where sin d = d.
  double worst_sin = 0.0, worst_cos = 0.0;
  for (int i = -20000; i <= 20000; ++i) {
    for (double d : {kSmallAngleMaxRad * i / 20000.0, 1e-9 * i}) {
      double s = 0.0, c = 0.0;
      SmallAngleSinCos(d, s, c);
      if (d != 0.0)
        worst_sin = std::max(worst_sin, std::abs(s - std::sin(d)) / std::abs(std::sin(d)));
      worst_cos = std::max(worst_cos, std::abs(c - std::cos(d)));
    }
  }
  const double eps = std::numeric_limits<double>::epsilon();  // 2^-52
  EXPECT_LE(worst_sin, eps) << "relative error of sin, in units of 2^-52: " << worst_sin / eps;
  EXPECT_LE(worst_cos, eps) << "absolute error of cos, in units of 2^-52: " << worst_cos / eps;
  double s = 1.0, c = 0.0;
  SmallAngleSinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

TEST(Rotation, EulerTrigAfterAnIncrementIsTheTrigOfTheSum) {
  // Angles all round the circle (and beyond: yaw is not wrapped) and increments up to the bound.
  double worst = 0.0;
  for (double phi : {-1.4, -0.3, 0.0, 0.4, 1.1}) {
    for (double theta : {-1.2, -0.0, 0.7}) {
      for (double psi : {-7.0, -3.1, 0.0, 2.0, 3.14159, 12.5}) {
        const Vec3 eta(phi, theta, psi);
        const EulerTrig trig = CalcEulerTrig(eta);
        for (double d : {-kSmallAngleMaxRad, -1e-3, -2e-7, 0.0, 5e-5, 0.02, kSmallAngleMaxRad}) {
          const Vec3 delta(d, -0.5 * d, 0.9 * d);
          const EulerTrig a = EulerTrigAfter(eta, trig, delta);
          // The reference in extended precision: the double sum eta + delta would itself be off
          // by up to half an ulp of the angle (9e-16 at |psi| = 12.5).
          for (int axis = 0; axis < 3; ++axis) {
            const long double angle = static_cast<long double>(eta[axis]) + delta[axis];
            const double c[] = {a.cf, a.ct, a.cp}, sn[] = {a.sf, a.st, a.sp};
            worst = std::max(worst, static_cast<double>(std::abs(c[axis] - std::cos(angle))));
            worst = std::max(worst, static_cast<double>(std::abs(sn[axis] - std::sin(angle))));
          }
        }
      }
    }
  }
  // |sin|, |cos| <= 1: two roundings of the products and one of the sum, plus the series'.
  EXPECT_LE(worst, 2.0 * std::numeric_limits<double>::epsilon()) << worst;
}

TEST(Rotation, EulerTrigAfterALargeIncrementUsesTheLibrary) {
  const Vec3 eta(0.3, -0.2, 1.0);
  const EulerTrig trig = CalcEulerTrig(eta);
  for (const Vec3& delta : {Vec3(0.07, 0.0, 0.0), Vec3(0.0, -0.1, 0.0), Vec3(0.0, 0.0, 2.0),
                            Vec3(std::nan(""), 0.0, 0.0)}) {
    const EulerTrig a = EulerTrigAfter(eta, trig, delta);
    const EulerTrig b = CalcEulerTrig(eta + delta);
    for (const auto m : {&EulerTrig::cf, &EulerTrig::ct, &EulerTrig::cp, &EulerTrig::sf,
                         &EulerTrig::st, &EulerTrig::sp}) {
      if (std::isnan(b.*m)) {
        EXPECT_TRUE(std::isnan(a.*m));
      } else {
        EXPECT_EQ(a.*m, b.*m);
      }
    }
  }
}

TEST(Rotation, Tilt) {
  EXPECT_NEAR(TiltAngle(Vec3(0.2, 0, 1.0)), 0.2, 1e-14);
  EXPECT_NEAR(TiltAngle(Vec3::Zero()), 0.0, 1e-14);
}

}  // namespace
}  // namespace rotorlab
