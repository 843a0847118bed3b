#include "rotorlab/dynamics/quadrotor_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace rotorlab {
namespace {

bool HasKey(const ValidationIssues& issues, const std::string& key) {
  for (const auto& issue : issues) {
    if (issue.key == key) return true;
  }
  return false;
}

TEST(QuadrotorParams, PresetsAreValid) {
  ASSERT_EQ(AirframePresets().size(), 4u);
  for (const auto& preset : AirframePresets()) {
    const QuadrotorParams p = preset.make();
    EXPECT_EQ(p.name, preset.name);
    const ValidationIssues issues = p.Validate();
    EXPECT_TRUE(issues.empty()) << preset.name << ": " << FormatIssue(issues.front());
  }
}

TEST(QuadrotorParams, DerivedSpeedsOfSpec) {
  // Spec §2.1: Omega_h = 17.47 (paper), 500 rad/s (realistic); Omega_max = 24.71 (paper).
  EXPECT_NEAR(PaperAirframe().hover_rotor_speed(), 17.47, 5e-3);
  EXPECT_NEAR(PaperAirframe().max_rotor_speed(), 24.71, 5e-3);
  EXPECT_NEAR(RealisticAirframe().hover_rotor_speed(), 500.0, 0.5);
  EXPECT_EQ(PaperAirframe().min_rotor_speed(), 0.0);
}

TEST(QuadrotorParams, NegativeMassIsRejected) {
  QuadrotorParams p;
  p.mass_kg = -1.0;
  EXPECT_TRUE(HasKey(p.Validate(), "mass_kg"));
}

TEST(QuadrotorParams, NanIsRejectedWithItsKey) {
  QuadrotorParams p;
  p.inertia_kgm2[1] = std::nan("");
  const ValidationIssues issues = p.Validate();
  ASSERT_TRUE(HasKey(issues, "inertia_kgm2[1]"));
  EXPECT_EQ(issues.front().value, "nan");

  QuadrotorParams q;
  q.thrust_coeff = std::nan("");
  EXPECT_TRUE(HasKey(q.Validate(), "thrust_coeff"));
}

TEST(QuadrotorParams, InertiaTriangleViolationIsRejected) {
  QuadrotorParams p;
  p.inertia_kgm2 = Vec3(0.0652, 0.0652, 0.14);  // J_x + J_y = 0.1304 < J_z
  const ValidationIssues issues = p.Validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "inertia_kgm2");
  // The T-M6 body is a legal rigid body.
  p.inertia_kgm2 = Vec3(0.0652, 0.09, 0.12);
  EXPECT_TRUE(p.Validate().empty());
}

TEST(QuadrotorParams, MaxThrustTooSmallToHoverIsRejected) {
  QuadrotorParams p;
  p.max_rotor_thrust_N = p.hover_thrust_N() / 4.0;  // no margin at all
  EXPECT_TRUE(HasKey(p.Validate(), "max_rotor_thrust_N"));
  p.max_rotor_thrust_N = 1.06 * p.hover_thrust_N() / 4.0;
  EXPECT_TRUE(p.Validate().empty());
}

TEST(QuadrotorParams, OtherBadValuesAreRejected) {
  QuadrotorParams p;
  p.min_rotor_thrust_N = p.hover_thrust_N() / 4.0;
  EXPECT_TRUE(HasKey(p.Validate(), "min_rotor_thrust_N"));
  p = QuadrotorParams{};
  p.motor_time_constant_s = 0.0;
  EXPECT_TRUE(HasKey(p.Validate(), "motor_time_constant_s"));
  p = QuadrotorParams{};
  p.rotor_inertia_kgm2 = -1e-5;
  EXPECT_TRUE(HasKey(p.Validate(), "rotor_inertia_kgm2"));
  p = QuadrotorParams{};
  p.drag_coeff = 0.0;
  EXPECT_TRUE(HasKey(p.Validate(), "drag_coeff"));
}

}  // namespace
}  // namespace rotorlab
