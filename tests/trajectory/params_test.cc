// Parameter validation, kind names, the factory, reference lengths and Clone().

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "rotorlab/trajectory/helix_trajectory.h"
#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab/trajectory/trajectory_params.h"
#include "trajectory_test_util.h"

namespace rotorlab {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The keys of `issues`, in order.
std::vector<std::string> Keys(const ValidationIssues& issues) {
  std::vector<std::string> keys;
  for (const auto& i : issues) keys.push_back(i.key);
  return keys;
}

using KeyList = std::vector<std::string>;

// Every registered kind with its defaults: new kinds are covered automatically.
std::vector<TrajectoryConfig> EveryDefault() {
  std::vector<TrajectoryConfig> out;
  for (const KindInfo* kind : TrajectoryKind::Registry().All()) {
    out.emplace_back(ParamsValue(*kind));
  }
  return out;
}

ValidationIssues ValidateTrajectory(const TrajectoryConfig& config) {
  return config.Validate();
}

// Generic over the registry: a new kind is checked here without editing the test.
TEST(TrajectoryConfig, EveryKindsDefaultIsValidAndBuildsUnderItsName) {
  for (const TrajectoryConfig& params : EveryDefault()) {
    const std::string& kind = params.name();
    EXPECT_TRUE(ValidateTrajectory(params).empty()) << kind;
    const auto traj = MakeTrajectory(params);
    ASSERT_NE(traj, nullptr) << kind;
    EXPECT_EQ(traj->name(), params.info().written_name);  // an alias builds its target
    EXPECT_GT(traj->reference_length_m(), 0.0) << kind;
  }
}

TEST(TrajectoryConfig, ParamsStructsStandForTheirKind) {
  EXPECT_EQ(TrajectoryConfig(HelixParams{}).name(), "helix");
  EXPECT_EQ(TrajectoryConfig(CircleParams{}).name(), "circle");
  EXPECT_EQ(TrajectoryConfig(DiamondParams{}).name(), "diamond");
  EXPECT_EQ(TrajectoryConfig(HoverParams{}).name(), "hover");  // not its alias "step"
  EXPECT_EQ(TrajectoryConfig(LemniscateParams{}).name(), "lemniscate");
  EXPECT_EQ(TrajectoryConfig("step").name(), "step");
  EXPECT_EQ(TrajectoryConfig("step").info().written_name, "hover");
  EXPECT_THROW(TrajectoryConfig("no-such-trajectory"), KindError);
}

TEST(TrajectoryConfig, HelixRejectsBadValuesWithFieldKeys) {
  HelixParams p;
  p.center_m[1] = kNan;
  p.radius_m = 0.0;
  p.angular_rate_radps = -0.1;
  p.z0_m = kInf;
  p.climb_rate_mps = kNan;
  p.phase_rad = -kInf;
  const ValidationIssues issues = p.Validate();
  EXPECT_EQ(Keys(issues), (KeyList{"center_m[1]", "radius_m", "angular_rate_radps", "z0_m",
                                   "climb_rate_mps", "phase_rad"}));
  EXPECT_EQ(FormatIssue(issues[0]), "center_m[1] = nan: must be finite");
  EXPECT_EQ(FormatIssue(issues[1]), "radius_m = 0: must be in (0, inf)");
  // The kind reports the same through the type-erased value.
  EXPECT_EQ(Keys(ValidateTrajectory(p)), Keys(issues));
  // A negative climb rate (descending helix) is fine.
  HelixParams down;
  down.climb_rate_mps = -0.2;
  EXPECT_TRUE(down.Validate().empty());
}

TEST(TrajectoryConfig, CircleDiamondHoverLemniscateKeys) {
  CircleParams c;
  c.center_m[2] = kInf;
  c.radius_m = -1.0;
  c.angular_rate_radps = 0.0;
  c.height_m = kNan;
  c.phase_rad = kNan;
  EXPECT_EQ(Keys(ValidateTrajectory(c)),
            (KeyList{"center_m[2]", "radius_m", "angular_rate_radps", "height_m", "phase_rad"}));

  DiamondParams d;
  d.half_diagonal_m = 0.0;
  d.height_m = kInf;
  d.edge_time_s = -5.0;
  EXPECT_EQ(Keys(ValidateTrajectory(d)), (KeyList{"half_diagonal_m", "height_m", "edge_time_s"}));

  HoverParams h;
  h.position_m[0] = kNan;
  h.yaw_rad = kInf;
  h.yaw_step_rad = kNan;
  h.yaw_step_time_s = -1.0;
  EXPECT_EQ(Keys(ValidateTrajectory(h)),
            (KeyList{"position_m[0]", "yaw_rad", "yaw_step_rad", "yaw_step_time_s"}));
  HoverParams at_start;
  at_start.yaw_step_time_s = 0.0;
  EXPECT_TRUE(at_start.Validate().empty());

  LemniscateParams l;
  l.center_m[0] = -kInf;
  l.amplitude_m = 0.0;
  l.angular_rate_radps = kNan;
  l.height_m = kNan;
  EXPECT_EQ(Keys(ValidateTrajectory(l)),
            (KeyList{"center_m[0]", "amplitude_m", "angular_rate_radps", "height_m"}));
}

TEST(TrajectoryConfig, FactoryAndConstructorsRefuseInvalidParams) {
  DiamondParams d;
  d.edge_time_s = 0.0;
  try {
    MakeTrajectory(d);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "diamond trajectory: edge_time_s = 0: must be in (0, inf)");
  }
  HelixParams h;
  h.radius_m = kNan;
  EXPECT_THROW(HelixTrajectory{h}, std::invalid_argument);
  CircleParams c;
  c.height_m = kNan;
  try {
    MakeTrajectory(c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    // Reported with the circle's own key, not the helix it is built on.
    EXPECT_NE(std::string(e.what()).find("circle trajectory: height_m = nan"), std::string::npos)
        << e.what();
  }
}

TEST(Trajectory, ReferenceLengthPerSpecM4) {
  HelixParams helix;
  helix.radius_m = 2.5;
  CircleParams circle;
  circle.radius_m = 0.7;
  DiamondParams diamond;
  diamond.half_diagonal_m = 3.0;
  HoverParams hover;
  hover.position_m = Vec3(3.0, 0.0, 4.0);  // the step from the origin has length 5
  LemniscateParams lemniscate;
  lemniscate.amplitude_m = 1.25;
  EXPECT_EQ(MakeTrajectory(helix)->reference_length_m(), 2.5);
  EXPECT_EQ(MakeTrajectory(circle)->reference_length_m(), 0.7);
  EXPECT_EQ(MakeTrajectory(diamond)->reference_length_m(), 3.0);
  EXPECT_EQ(MakeTrajectory(hover)->reference_length_m(), 5.0);
  EXPECT_EQ(MakeTrajectory(lemniscate)->reference_length_m(), 1.25);
  EXPECT_DOUBLE_EQ(MakeTrajectory(HoverParams{})->reference_length_m(), std::sqrt(2.0));
}

void ExpectIdentical(const Reference& a, const Reference& b) {
  EXPECT_EQ(a.p_W, b.p_W);
  EXPECT_EQ(a.v_W, b.v_W);
  EXPECT_EQ(a.a_W, b.a_W);
  EXPECT_EQ(a.j_W, b.j_W);
  EXPECT_EQ(a.s_W, b.s_W);
  EXPECT_EQ(a.yaw, b.yaw);
  EXPECT_EQ(a.yaw_rate, b.yaw_rate);
  EXPECT_EQ(a.yaw_acc, b.yaw_acc);
}

TEST(Trajectory, CloneGivesIdenticalSamples) {
  for (const auto& [label, params] : testing::AllKinds()) {
    SCOPED_TRACE(label);
    const auto original = MakeTrajectory(params);
    const auto copy = original->Clone();
    ASSERT_NE(copy, nullptr);
    EXPECT_NE(copy.get(), original.get());
    EXPECT_EQ(copy->name(), original->name());
    EXPECT_EQ(copy->reference_length_m(), original->reference_length_m());
    for (const double t : {0.0, 0.7, 1.0, 4.99, 13.0, 99.5}) {
      ExpectIdentical(copy->Sample(t), original->Sample(t));
    }
  }
}

}  // namespace
}  // namespace rotorlab
