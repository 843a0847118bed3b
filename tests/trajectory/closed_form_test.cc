// Closed-form values and shape invariants of each trajectory (spec §4).

#include <gtest/gtest.h>

#include <cmath>

#include "rotorlab/trajectory/circle_trajectory.h"
#include "rotorlab/trajectory/diamond_trajectory.h"
#include "rotorlab/trajectory/helix_trajectory.h"
#include "rotorlab/trajectory/hover_trajectory.h"
#include "rotorlab/trajectory/lemniscate_trajectory.h"
#include "trajectory_test_util.h"

namespace rotorlab {
namespace {

constexpr double kTight = 1e-12;

// ---------------------------------------------------------------- helix

TEST(Helix, DefaultMatchesSpecNumbers) {
  const HelixTrajectory helix{HelixParams{}};
  for (const double t : {0.0, 3.3, 12.5, 60.0}) {
    const Reference r = helix.Sample(t);
    // Spec §4.1: speed 0.503 m/s (horizontal, r w), centripetal acceleration 0.126 m/s^2.
    EXPECT_NEAR(r.v_W.head<2>().norm(), 0.503, 5e-4);
    EXPECT_NEAR(r.v_W.head<2>().norm(), 2.0 * 2.0 * kPi / 25.0, kTight);
    EXPECT_NEAR(r.a_W.norm(), 0.126, 5e-4);
    EXPECT_NEAR(r.a_W.norm(), 2.0 * std::pow(2.0 * kPi / 25.0, 2), kTight);
    // Centripetal: a points from the point to the axis.
    const Vec3 radial(r.p_W.x(), r.p_W.y(), 0.0);
    EXPECT_NEAR(r.a_W.dot(radial), -r.a_W.norm() * radial.norm(), kTight);
    EXPECT_NEAR(radial.norm(), 2.0, kTight);
    EXPECT_NEAR(r.p_W.z(), 1.0 + 0.1 * t, kTight);
    EXPECT_DOUBLE_EQ(r.v_W.z(), 0.1);
    EXPECT_EQ(r.yaw, 0.0);
    EXPECT_EQ(r.yaw_rate, 0.0);
  }
  // p(0) = (r, 0, z0): the initial error from the origin is (2, 0, 1) (spec §4 initial condition).
  const Reference r0 = helix.Sample(0.0);
  EXPECT_NEAR((r0.p_W - Vec3(2.0, 0.0, 1.0)).norm(), 0.0, kTight);
  // One turn every 25 s.
  EXPECT_NEAR((helix.Sample(25.0).p_W - Vec3(2.0, 0.0, 3.5)).norm(), 0.0, 1e-12);
}

TEST(Helix, CenterPhaseAndHeadingFollowPath) {
  const HelixParams p = testing::FastHelix();
  const HelixTrajectory helix{p};
  for (const double t : {0.0, 0.9, 4.2}) {
    const Reference r = helix.Sample(t);
    const double theta = p.angular_rate_radps * t + p.phase_rad;
    EXPECT_NEAR(r.p_W.x(), p.center_m.x() + p.radius_m * std::cos(theta), kTight);
    EXPECT_NEAR(r.p_W.y(), p.center_m.y() + p.radius_m * std::sin(theta), kTight);
    EXPECT_NEAR(r.p_W.z(), p.center_m.z() + p.z0_m + p.climb_rate_mps * t, kTight);
    EXPECT_NEAR(r.yaw, theta + kPi / 2, kTight);
    EXPECT_EQ(r.yaw_rate, p.angular_rate_radps);
    EXPECT_EQ(r.yaw_acc, 0.0);
    // The heading is the direction of the horizontal velocity.
    const Vec3 heading(std::cos(r.yaw), std::sin(r.yaw), 0.0);
    const Vec3 v_xy(r.v_W.x(), r.v_W.y(), 0.0);
    EXPECT_NEAR(heading.dot(v_xy), v_xy.norm(), 1e-12);
  }
}

// ---------------------------------------------------------------- circle

TEST(Circle, IsTheHelixWithoutClimb) {
  const CircleParams c = testing::FastCircle();
  HelixParams h;
  h.center_m = c.center_m;
  h.radius_m = c.radius_m;
  h.angular_rate_radps = c.angular_rate_radps;
  h.z0_m = c.height_m;
  h.climb_rate_mps = 0.0;
  h.phase_rad = c.phase_rad;
  h.heading_follows_path = c.heading_follows_path;
  const CircleTrajectory circle{c};
  const HelixTrajectory helix{h};
  for (const double t : {0.0, 1.1, 30.0}) {
    const Reference a = circle.Sample(t);
    const Reference b = helix.Sample(t);
    EXPECT_EQ(a.p_W, b.p_W);
    EXPECT_EQ(a.s_W, b.s_W);
    EXPECT_EQ(a.yaw, b.yaw);
    EXPECT_EQ(a.p_W.z(), c.center_m.z() + c.height_m);
    EXPECT_EQ(a.v_W.z(), 0.0);
  }
  EXPECT_EQ(circle.name(), "circle");
  const Reference d = CircleTrajectory{CircleParams{}}.Sample(7.0);
  EXPECT_EQ(d.p_W.z(), 1.0);
  EXPECT_NEAR(d.p_W.head<2>().norm(), 2.0, kTight);
}

// ---------------------------------------------------------------- diamond

TEST(SepticSmoothStep, BoundaryValuesAndSymmetry) {
  const SmoothStep s0 = SepticSmoothStep(0.0);
  const SmoothStep s1 = SepticSmoothStep(1.0);
  EXPECT_EQ(s0.s, 0.0);
  EXPECT_NEAR(s1.s, 1.0, kTight);
  for (const SmoothStep& s : {s0, s1}) {
    EXPECT_NEAR(s.ds, 0.0, 1e-12);
    EXPECT_NEAR(s.d2s, 0.0, 1e-12);
    EXPECT_NEAR(s.d3s, 0.0, 1e-12);
  }
  EXPECT_EQ(s0.d4s, 840.0);
  EXPECT_NEAR(s1.d4s, -840.0, 1e-9);
  const SmoothStep half = SepticSmoothStep(0.5);
  EXPECT_NEAR(half.s, 0.5, kTight);
  EXPECT_NEAR(half.ds, 2.1875, kTight);  // the peak of s'
  EXPECT_NEAR(half.d2s, 0.0, 1e-12);
  // s(tau) + s(1 - tau) = 1.
  for (const double tau : {0.1, 0.33, 0.77}) {
    EXPECT_NEAR(SepticSmoothStep(tau).s + SepticSmoothStep(1.0 - tau).s, 1.0, kTight);
  }
}

TEST(SepticSmoothStep, DerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  for (const double tau : {0.05, 0.3, 0.5, 0.81, 0.97}) {
    const SmoothStep p = SepticSmoothStep(tau + h);
    const SmoothStep m = SepticSmoothStep(tau - h);
    const SmoothStep s = SepticSmoothStep(tau);
    EXPECT_NEAR(s.ds, (p.s - m.s) / (2 * h), 1e-6);
    EXPECT_NEAR(s.d2s, (p.ds - m.ds) / (2 * h), 1e-5);
    EXPECT_NEAR(s.d3s, (p.d2s - m.d2s) / (2 * h), 1e-4);
    EXPECT_NEAR(s.d4s, (p.d3s - m.d3s) / (2 * h), 1e-3);
  }
}

TEST(Diamond, VerticesAreHitAtRestWithContinuousDerivatives) {
  for (const DiamondParams& p : {DiamondParams{}, testing::FastDiamond()}) {
    const DiamondTrajectory diamond{p};
    const double R = p.half_diagonal_m;
    const Vec3 expected[4] = {
        {R, 0, p.height_m}, {0, R, p.height_m}, {-R, 0, p.height_m}, {0, -R, p.height_m}};
    for (int k = 0; k <= 9; ++k) {
      const double tv = k * p.edge_time_s;
      const Reference at = diamond.Sample(tv);
      EXPECT_NEAR((at.p_W - expected[k % 4]).norm(), 0.0, 1e-12) << "vertex " << k;
      EXPECT_EQ(diamond.vertex(k), expected[k % 4]);
      EXPECT_NEAR(at.v_W.norm(), 0.0, 1e-12);
      EXPECT_NEAR(at.a_W.norm(), 0.0, 1e-12);
      EXPECT_NEAR(at.j_W.norm(), 0.0, 1e-12);
      if (k == 0) continue;
      // Just before and just after the vertex: v, a, jerk agree (continuity), p too.
      const double eps = 1e-9 * p.edge_time_s;
      const Reference before = diamond.Sample(tv - eps);
      const Reference after = diamond.Sample(tv + eps);
      EXPECT_NEAR((before.p_W - after.p_W).norm(), 0.0, 1e-9);
      EXPECT_NEAR((before.v_W - after.v_W).norm(), 0.0, 1e-9);
      EXPECT_NEAR((before.a_W - after.a_W).norm(), 0.0, 1e-9);
      // Jerk is (dV/T_e^3) s'''(tau) with s''' ~ 840 tau near tau = 0 and ~ -840 (1 - tau) near 1.
      const double jerk_bound =
          2.0 * 840.0 * 1e-9 * std::sqrt(2.0) * R / std::pow(p.edge_time_s, 3);
      EXPECT_LT((before.j_W - after.j_W).norm(), 1.01 * jerk_bound);
      // Snap is not continuous: 840 |dV| / T_e^4 on either side, with the direction of each edge.
      const double snap = 840.0 * std::sqrt(2.0) * R / std::pow(p.edge_time_s, 4);
      EXPECT_NEAR(before.s_W.norm(), snap, 1e-6 * snap);
      EXPECT_NEAR(after.s_W.norm(), snap, 1e-6 * snap);
    }
  }
}

TEST(Diamond, EdgesAreStraightAndPeakSpeedIsAtMidEdge) {
  const DiamondParams p;  // R = 2, T_e = 5
  const DiamondTrajectory diamond{p};
  const double dv = std::sqrt(2.0) * p.half_diagonal_m;
  const double peak = 2.1875 * dv / p.edge_time_s;
  EXPECT_NEAR(peak, 1.24, 0.005);  // spec §4.3
  double max_speed = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * 0.005;  // one lap, 20 s
    const Reference r = diamond.Sample(t);
    max_speed = std::max(max_speed, r.v_W.norm());
    EXPECT_EQ(r.p_W.z(), p.height_m);
    // Every point lies on the diamond |x| + |y| = R.
    EXPECT_NEAR(std::abs(r.p_W.x()) + std::abs(r.p_W.y()), p.half_diagonal_m, 1e-12);
    EXPECT_EQ(r.yaw, 0.0);
  }
  EXPECT_NEAR(max_speed, peak, 1e-9);
  for (int k = 0; k < 4; ++k) {
    const Reference mid = diamond.Sample((k + 0.5) * p.edge_time_s);
    EXPECT_NEAR(mid.v_W.norm(), peak, 1e-12);
    EXPECT_NEAR(mid.a_W.norm(), 0.0, 1e-12);
    // Moving from V_k toward V_{k+1}.
    const Vec3 dir = diamond.vertex(k + 1) - diamond.vertex(k);
    EXPECT_NEAR(mid.v_W.dot(dir), mid.v_W.norm() * dir.norm(), 1e-12);
    EXPECT_NEAR((mid.p_W - 0.5 * (diamond.vertex(k) + diamond.vertex(k + 1))).norm(), 0.0, 1e-12);
  }
}

TEST(Diamond, RepeatsEveryLap) {
  const DiamondTrajectory diamond{testing::FastDiamond()};
  const double lap = 4.0 * testing::FastDiamond().edge_time_s;
  for (const double t : {0.37, 2.9, 4.44}) {
    const Reference a = diamond.Sample(t);
    const Reference b = diamond.Sample(t + 25.0 * lap);
    EXPECT_NEAR((a.p_W - b.p_W).norm(), 0.0, 1e-9);
    EXPECT_NEAR((a.v_W - b.v_W).norm(), 0.0, 1e-8);
  }
}

// ---------------------------------------------------------------- hover

TEST(Hover, ConstantPositionAndYawStep) {
  const HoverParams p = testing::HoverWithYawStep();
  const HoverTrajectory hover{p};
  for (const double t : {0.0, 0.5, 0.999999, 1.0, 1.000001, 50.0}) {
    const Reference r = hover.Sample(t);
    EXPECT_EQ(r.p_W, p.position_m);
    EXPECT_EQ(r.v_W, Vec3::Zero());
    EXPECT_EQ(r.a_W, Vec3::Zero());
    EXPECT_EQ(r.j_W, Vec3::Zero());
    EXPECT_EQ(r.s_W, Vec3::Zero());
    EXPECT_EQ(r.yaw, t < p.yaw_step_time_s ? p.yaw_rad : p.yaw_rad + p.yaw_step_rad) << t;
    EXPECT_EQ(r.yaw_rate, 0.0);
    EXPECT_EQ(r.yaw_acc, 0.0);
  }
  // Default: a step to (1, 0, 1) with no yaw step.
  const HoverTrajectory plain{HoverParams{}};
  EXPECT_EQ(plain.Sample(0.0).p_W, Vec3(1.0, 0.0, 1.0));
  EXPECT_EQ(plain.Sample(5.0).yaw, 0.0);
}

// ---------------------------------------------------------------- lemniscate

TEST(Lemniscate, GeronoShapeAndCrossing) {
  const LemniscateParams p = testing::FastLemniscate();
  const LemniscateTrajectory fig8{p};
  const double a = p.amplitude_m;
  const double period = 2.0 * kPi / p.angular_rate_radps;
  for (int i = 0; i < 200; ++i) {
    const double t = i * period / 200.0;
    const Reference r = fig8.Sample(t);
    const double x = r.p_W.x() - p.center_m.x();
    const double y = r.p_W.y() - p.center_m.y();
    EXPECT_NEAR(std::pow(x, 4), a * a * (x * x - y * y), 1e-12);
    EXPECT_LE(std::abs(x), a + 1e-12);
    EXPECT_LE(std::abs(y), 0.5 * a + 1e-12);
    EXPECT_NEAR(r.p_W.z(), p.center_m.z() + p.height_m, kTight);
  }
  // Starts at the crossing, crosses again at half a period, extremes at a quarter.
  EXPECT_NEAR((fig8.Sample(0.0).p_W - (p.center_m + Vec3(0, 0, p.height_m))).norm(), 0.0, kTight);
  EXPECT_NEAR((fig8.Sample(0.5 * period).p_W - fig8.Sample(0.0).p_W).norm(), 0.0, 1e-12);
  EXPECT_NEAR(fig8.Sample(0.25 * period).p_W.x() - p.center_m.x(), a, 1e-12);
  // Speed at the crossing is sqrt(2) a w (both cosines are 1).
  EXPECT_NEAR(fig8.Sample(0.0).v_W.norm(), std::sqrt(2.0) * a * p.angular_rate_radps, kTight);
}

}  // namespace
}  // namespace rotorlab
