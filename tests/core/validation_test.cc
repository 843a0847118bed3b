#include "rotorlab/core/validation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rotorlab {
namespace {

TEST(Validation, IntervalMessagesNameKeyValueAndRange) {
  ValidationIssues out;
  EXPECT_FALSE(CheckInterval(out, "mass_kg", -1.0, {0.0, 1000.0, true, false}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(FormatIssue(out[0]), "mass_kg = -1: must be in (0, 1000]");
}

TEST(Validation, NanAndInfAreNotFinite) {
  ValidationIssues out;
  EXPECT_FALSE(CheckPositive(out, "a", std::nan("")));
  EXPECT_FALSE(CheckNonNegative(out, "b", INFINITY));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(FormatIssue(out[0]), "a = nan: must be finite");
  EXPECT_EQ(FormatIssue(out[1]), "b = inf: must be finite");
}

TEST(Validation, OpenAndClosedBounds) {
  ValidationIssues out;
  EXPECT_TRUE(CheckNonNegative(out, "x", 0.0));
  EXPECT_FALSE(CheckPositive(out, "x", 0.0));
  EXPECT_TRUE(CheckInterval(out, "x", 1.0, {0.0, 1.0, true, false}));
  EXPECT_FALSE(CheckInterval(out, "x", 1.0, {0.0, 1.0, true, true}));
  EXPECT_EQ(out.size(), 2u);
}

TEST(Validation, PrefixNestsKeys) {
  ValidationIssues inner, outer;
  CheckPositive(inner, "radius_m", -2.0);
  AppendWithPrefix(outer, "trajectory", inner);
  ASSERT_EQ(outer.size(), 1u);
  EXPECT_EQ(outer[0].key, "trajectory.radius_m");
}

TEST(Validation, VectorEntriesAreKeyedByIndex) {
  ValidationIssues out;
  EXPECT_TRUE(CheckEachFinite(out, "v", Vec3(1, 2, 3)));
  EXPECT_FALSE(CheckEachNonNegative(out, "gps_sigma_m", Vec3(0.1, -0.2, 0.3)));
  EXPECT_FALSE(
      CheckEachInterval(out, "gain", Vec3(0.0, 5.0, std::nan("")), {0.0, 1.0, true, false}));
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(FormatIssue(out[0]), "gps_sigma_m[1] = -0.2: must be in [0, inf)");
  EXPECT_EQ(out[1].key, "gain[0]");
  EXPECT_EQ(out[2].key, "gain[1]");
  EXPECT_EQ(FormatIssue(out[3]), "gain[2] = nan: must be finite");
}

}  // namespace
}  // namespace rotorlab
