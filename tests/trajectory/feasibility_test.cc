// CheckFeasibility: thrust m|a + g e3| against 90% of 4 F_max, tilt against max_tilt_rad, and
// non-positive a_z + g.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "rotorlab/trajectory/trajectory.h"

namespace rotorlab {
namespace {

bool AnyContains(const FeasibilityReport& r, const std::string& needle) {
  for (const auto& w : r.warnings) {
    if (w.find(needle) != std::string::npos) return true;
  }
  return false;
}

std::string All(const FeasibilityReport& r) {
  std::string s;
  for (const auto& w : r.warnings) s += w + "\n";
  return s;
}

TEST(Feasibility, DefaultHelixOnPaperAirframeIsFeasible) {
  const QuadrotorParams air = PaperAirframe();
  const auto helix = MakeTrajectory(HelixParams{});
  const FeasibilityReport r = CheckFeasibility(*helix, air, 100.0);
  EXPECT_TRUE(r.feasible()) << All(r);
  const double w = 2.0 * kPi / 25.0;
  const double ac = 2.0 * w * w;  // centripetal
  EXPECT_NEAR(r.max_required_thrust_N, air.mass_kg * std::hypot(ac, air.gravity_mps2), 1e-9);
  EXPECT_NEAR(r.max_required_tilt_rad, std::atan2(ac, air.gravity_mps2), 1e-12);
  EXPECT_DOUBLE_EQ(r.max_available_thrust_N, 4.0 * air.max_rotor_thrust_N);
  EXPECT_DOUBLE_EQ(r.max_allowed_tilt_rad, kPi / 6.0);
  EXPECT_NEAR(r.max_speed_mps, std::hypot(2.0 * w, 0.1), 1e-12);
}

TEST(Feasibility, EveryDefaultKindIsFeasibleOnPaperAirframe) {
  for (const TrajectoryConfig& p :
       {TrajectoryConfig{CircleParams{}}, TrajectoryConfig{DiamondParams{}},
        TrajectoryConfig{HoverParams{}}, TrajectoryConfig{LemniscateParams{}}}) {
    const FeasibilityReport r = CheckFeasibility(*MakeTrajectory(p), PaperAirframe(), 100.0);
    EXPECT_TRUE(r.feasible()) << p.name() << ": " << All(r);
  }
}

TEST(Feasibility, FastHelixWarnsAboutTilt) {
  HelixParams p;
  p.radius_m = 2.0;
  p.angular_rate_radps = 5.0;  // r w^2 = 50 m/s^2
  const FeasibilityReport r = CheckFeasibility(*MakeTrajectory(p), PaperAirframe(), 10.0);
  EXPECT_FALSE(r.feasible());
  EXPECT_NEAR(r.max_required_tilt_rad, std::atan2(50.0, 9.81), 1e-12);
  EXPECT_TRUE(AnyContains(r, "tilt")) << All(r);
  EXPECT_TRUE(AnyContains(r, "78.9 deg")) << All(r);
  // 2.75 * |(50, 9.81)| = 140 N is also far beyond 0.9 * 53.96 N.
  EXPECT_TRUE(AnyContains(r, "thrust")) << All(r);
}

TEST(Feasibility, TiltAloneIsReportedWhenThrustSuffices) {
  HelixParams p;
  p.angular_rate_radps = 1.8;  // r w^2 = 6.48 m/s^2: 33.4 deg, 32.3 N
  const FeasibilityReport r = CheckFeasibility(*MakeTrajectory(p), PaperAirframe(), 10.0);
  ASSERT_EQ(r.warnings.size(), 1u) << All(r);
  EXPECT_TRUE(AnyContains(r, "tilt")) << All(r);
  EXPECT_GT(r.max_required_tilt_rad, kPi / 6.0);
  EXPECT_LT(r.max_required_thrust_N, 0.9 * r.max_available_thrust_N);
  // The same trajectory passes with a 40 deg limit.
  EXPECT_TRUE(
      CheckFeasibility(*MakeTrajectory(p), PaperAirframe(), 10.0, 40.0 * kPi / 180.0).feasible());
}

TEST(Feasibility, WeakAirframeWarnsAboutThrustEvenInHover) {
  QuadrotorParams weak = PaperAirframe();
  // Four rotors give 1.05 m g: enough to hover, but not with the 10% control margin.
  weak.max_rotor_thrust_N = 1.05 * weak.mass_kg * weak.gravity_mps2 / 4.0;
  const FeasibilityReport r = CheckFeasibility(*MakeTrajectory(HoverParams{}), weak, 5.0);
  ASSERT_EQ(r.warnings.size(), 1u) << All(r);
  EXPECT_TRUE(AnyContains(r, "thrust")) << All(r);
  EXPECT_NEAR(r.max_required_thrust_N, weak.mass_kg * weak.gravity_mps2, 1e-12);
  EXPECT_EQ(r.max_required_tilt_rad, 0.0);
}

// A test-only trajectory: vertical acceleration A exp(-((t - t0)/w)^2), peaking at t0.
class VerticalPulse final : public Trajectory {
 public:
  VerticalPulse(double amplitude, double t0) : amplitude_(amplitude), t0_(t0) {}

 private:
  Reference DoSample(double t) const override {
    Reference r;
    r.a_W.z() = amplitude_ * std::exp(-std::pow((t - t0_) / 0.3, 2));
    return r;
  }
  std::string_view DoName() const override { return "pulse"; }
  double DoReferenceLength() const override { return 1.0; }
  std::unique_ptr<Trajectory> DoClone() const override {
    return std::make_unique<VerticalPulse>(*this);
  }
  double amplitude_, t0_;
};

TEST(Feasibility, ThrustWarningNamesTheTimeOfTheMaximum) {
  const VerticalPulse up(15.0, 3.0);  // needs m (g + 15) = 68 N at t = 3 s
  const FeasibilityReport r = CheckFeasibility(up, PaperAirframe(), 6.0);
  ASSERT_EQ(r.warnings.size(), 1u) << All(r);
  EXPECT_TRUE(AnyContains(r, "t = 3.00 s")) << All(r);
  EXPECT_TRUE(AnyContains(r, "68.23 N")) << All(r);
  EXPECT_NEAR(r.max_required_thrust_N, 2.75 * (9.81 + 15.0), 1e-9);
}

TEST(Feasibility, DownwardAccelerationBeyondGravityNeedsNegativeThrust) {
  const VerticalPulse down(-15.0, 2.0);  // a_z + g = -5.19 m/s^2 at t = 2 s
  const FeasibilityReport r = CheckFeasibility(down, PaperAirframe(), 4.0);
  EXPECT_TRUE(AnyContains(r, "negative thrust")) << All(r);
  EXPECT_TRUE(AnyContains(r, "-5.19")) << All(r);
  EXPECT_TRUE(AnyContains(r, "t = 2.00 s")) << All(r);
  EXPECT_NEAR(r.max_required_tilt_rad, kPi, 1e-12);  // the thrust would point straight down
}

TEST(Feasibility, FreeFallAlreadyNeedsZeroThrust) {
  const VerticalPulse fall(-9.81, 1.0);  // a_z + g = 0 exactly at t = 1 s
  const FeasibilityReport r = CheckFeasibility(fall, PaperAirframe(), 2.0);
  ASSERT_EQ(r.warnings.size(), 1u) << All(r);
  EXPECT_TRUE(AnyContains(r, "zero or negative thrust")) << All(r);
  EXPECT_TRUE(AnyContains(r, "t = 1.00 s")) << All(r);
  // Slightly less downward acceleration is fine.
  EXPECT_TRUE(CheckFeasibility(VerticalPulse(-9.7, 1.0), PaperAirframe(), 2.0).feasible());
}

TEST(Feasibility, ThrustBelowFourMinimumRotorThrustsIsReported) {
  QuadrotorParams air = PaperAirframe();
  air.min_rotor_thrust_N = 2.0;        // 4 F_min = 8 N
  const VerticalPulse dip(-8.0, 1.5);  // m (g - 8) = 4.98 N at t = 1.5 s
  const FeasibilityReport r = CheckFeasibility(dip, air, 3.0);
  ASSERT_EQ(r.warnings.size(), 1u) << All(r);
  EXPECT_TRUE(AnyContains(r, "4*F_min")) << All(r);
  EXPECT_TRUE(AnyContains(r, "4.978 N at t = 1.50 s")) << All(r);
  EXPECT_TRUE(CheckFeasibility(dip, PaperAirframe(), 3.0).feasible());
}

TEST(Feasibility, SamplesIncludeTheHorizon) {
  // The pulse peaks exactly at the horizon, which is not a multiple of dt.
  const VerticalPulse up(15.0, 2.005);
  const FeasibilityReport r = CheckFeasibility(up, PaperAirframe(), 2.005, kPi / 6.0, 0.01);
  EXPECT_NEAR(r.max_required_thrust_N, 2.75 * (9.81 + 15.0), 1e-9);
}

TEST(Feasibility, RejectsBadArguments) {
  const auto helix = MakeTrajectory(HelixParams{});
  EXPECT_THROW(CheckFeasibility(*helix, PaperAirframe(), -1.0), std::invalid_argument);
  EXPECT_THROW(CheckFeasibility(*helix, PaperAirframe(), 10.0, 0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(CheckFeasibility(*helix, PaperAirframe(), 10.0, 0.0), std::invalid_argument);
  EXPECT_THROW(CheckFeasibility(*helix, PaperAirframe(), std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace rotorlab
