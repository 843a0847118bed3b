// Membership functions and the seven-set partitions (spec §7.3, §7.4; part of T-C2).

#include "rotorlab/fuzzy/membership.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace rotorlab::fuzzy {
namespace {

TEST(TriangularMembership, ApexFeetAndSlopes) {
  EXPECT_DOUBLE_EQ(TriangularMembership(0.2, 0.2, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(TriangularMembership(0.0, 0.2, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(TriangularMembership(0.4, 0.2, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(TriangularMembership(0.25, 0.2, 0.2), 0.75);
  EXPECT_DOUBLE_EQ(TriangularMembership(0.15, 0.2, 0.2), 0.75);
  EXPECT_EQ(TriangularMembership(-1.0, 0.2, 0.2), 0.0);
  EXPECT_EQ(TriangularMembership(5.0, 0.2, 0.2), 0.0);
}

TEST(Labels, IndicesNamesAndSingletons) {
  const char* names[] = {"NB", "NM", "NS", "Z", "PS", "PM", "PB"};
  for (int j = -3; j <= 3; ++j) {
    const Label label = kAllLabels[static_cast<std::size_t>(j + 3)];
    EXPECT_EQ(LabelIndex(label), j);
    EXPECT_EQ(LabelFromIndex(j), label);
    EXPECT_EQ(LabelName(label), names[j + 3]);
    EXPECT_DOUBLE_EQ(OutputSingleton(label), 0.2 * j);
  }
  EXPECT_EQ(OutputSingleton(Label::kPB), 0.6);  // exactly the double 0.6
}

TEST(Partition, Flc2GeometryIsTheSpecs) {
  EXPECT_EQ(kFlc2Partition.limit(), 0.6);
  EXPECT_EQ(kFlc2Partition.limit(), kUniverse);
  EXPECT_DOUBLE_EQ(kFlc2Partition.half_width(), 0.2);
  for (int j = -3; j <= 3; ++j) EXPECT_DOUBLE_EQ(kFlc2Partition.centre(j), 0.2 * j);
  EXPECT_EQ(kFlc2Partition.centre(3), 0.6);
}

TEST(Partition, Flc1GeometryIsTheSpecs) {
  EXPECT_NEAR(kFlc1Partition.limit(), 0.6 / std::sqrt(2.0), 1e-16);
  EXPECT_NEAR(kFlc1Partition.half_width(), 0.2 / std::sqrt(2.0), 1e-16);
  EXPECT_NEAR(kFlc1Partition.limit(), 0.42426, 1e-5);
  for (int j = -3; j <= 3; ++j) {
    EXPECT_DOUBLE_EQ(kFlc1Partition.centre(j), 0.2 * j / std::sqrt(2.0));
  }
}

// Sum of memberships is 1 and the membership-weighted centre is the (clipped) input.
void ExpectPartitionOfUnity(const UniformPartition& p) {
  const double lim = p.limit();
  for (int n = -1000; n <= 1000; ++n) {
    const double x = 1.2 * lim * n / 1000.0;  // also 20% beyond the universe on each side
    double sum = 0.0;
    double moment = 0.0;
    int active = 0;
    for (const Label label : kAllLabels) {
      const double mu = p.Membership(label, x);
      ASSERT_GE(mu, 0.0);
      ASSERT_LE(mu, 1.0);
      sum += mu;
      moment += mu * p.centre(LabelIndex(label));
      if (mu > 0.0) ++active;
    }
    EXPECT_NEAR(sum, 1.0, 1e-15) << x;
    EXPECT_NEAR(moment, std::clamp(x, -lim, lim), 1e-15) << x;
    EXPECT_GE(active, 1);
    EXPECT_LE(active, 2);
  }
}

TEST(Partition, PartitionOfUnityAndCentroidFlc2) {
  ExpectPartitionOfUnity(kFlc2Partition);
}
TEST(Partition, PartitionOfUnityAndCentroidFlc1) {
  ExpectPartitionOfUnity(kFlc1Partition);
}

TEST(Partition, EndSetsAreShoulders) {
  EXPECT_EQ(kFlc2Partition.Membership(Label::kPB, 0.6), 1.0);
  EXPECT_EQ(kFlc2Partition.Membership(Label::kPB, 0.9), 1.0);
  EXPECT_EQ(kFlc2Partition.Membership(Label::kPM, 0.9), 0.0);
  EXPECT_EQ(kFlc2Partition.Membership(Label::kNB, -7.0), 1.0);
  EXPECT_EQ(kFlc1Partition.Membership(Label::kPB, 0.5), 1.0);
  EXPECT_EQ(kFlc1Partition.Membership(Label::kNB, -0.5), 1.0);
}

// The index-arithmetic Locate() gives the same two memberships as the definition.
void ExpectLocateMatchesDefinition(const UniformPartition& p) {
  const double lim = p.limit();
  for (int n = -1300; n <= 1300; ++n) {
    const double x = lim * n / 1000.0;
    const ActivePair a = p.Locate(x);
    ASSERT_GE(a.lower, -3);
    ASSERT_LE(a.lower, 2);
    for (const Label label : kAllLabels) {
      const int j = LabelIndex(label);
      const double expected = j == a.lower ? a.mu_lower : j == a.lower + 1 ? a.mu_upper : 0.0;
      EXPECT_NEAR(p.Membership(label, x), expected, 2e-15) << x << " " << j;
    }
  }
}

TEST(Partition, LocateMatchesMembershipFlc2) {
  ExpectLocateMatchesDefinition(kFlc2Partition);
}
TEST(Partition, LocateMatchesMembershipFlc1) {
  ExpectLocateMatchesDefinition(kFlc1Partition);
}

}  // namespace
}  // namespace rotorlab::fuzzy
