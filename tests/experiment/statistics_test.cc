// Statistics across seeds: sample statistics, paired differences and the Student t quantile,
// against hand-computed values and table quantiles.

#include "rotorlab/experiment/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace rotorlab {
namespace {

// Two-sided 95 % table quantiles t_{0.975, dof} (10 significant digits).
constexpr double kT1 = 12.7062047362;
constexpr double kT3 = 3.182446305;
constexpr double kT4 = 2.776445105;
constexpr double kT9 = 2.262157163;
constexpr double kT10 = 2.228138852;
constexpr double kT19 = 2.093024054;
constexpr double kT30 = 2.042272456;
// The table's precision, scaled by the largest half-width factor used below.
constexpr double kTol = 1e-8;

TEST(Summarize, EmptyIsUndefined) {
  EXPECT_FALSE(Summarize(std::vector<double>{}));
  EXPECT_FALSE(Summarize(std::vector<double>{}, Better::kHigher));
}

TEST(Summarize, SingleValueHasZeroSdAndNoInterval) {
  const std::vector<double> v = {3.5};
  const auto s = Summarize(v);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->n, 1u);
  EXPECT_EQ(s->mean, 3.5);
  EXPECT_EQ(s->sd, 0.0);
  EXPECT_FALSE(s->ci95_low);
  EXPECT_FALSE(s->ci95_high);
  EXPECT_EQ(s->median, 3.5);
  EXPECT_EQ(s->min, 3.5);
  EXPECT_EQ(s->max, 3.5);
  EXPECT_EQ(s->worst, 3.5);
  EXPECT_EQ(s->cvar90, 3.5);
}

TEST(Summarize, TwoValuesUseOneDegreeOfFreedom) {
  // mean 2.5, sd = sqrt(2 * 1.5^2 / 1) = 1.5 sqrt(2), half-width = t_1 * sd / sqrt(2) = 1.5 t_1.
  const std::vector<double> v = {4.0, 1.0};
  const auto lower = Summarize(v, Better::kLower);
  ASSERT_TRUE(lower);
  EXPECT_EQ(lower->n, 2u);
  EXPECT_DOUBLE_EQ(lower->mean, 2.5);
  EXPECT_DOUBLE_EQ(lower->sd, 1.5 * std::sqrt(2.0));
  ASSERT_TRUE(lower->ci95_low && lower->ci95_high);
  EXPECT_NEAR(*lower->ci95_low, 2.5 - 1.5 * kT1, kTol);
  EXPECT_NEAR(*lower->ci95_high, 2.5 + 1.5 * kT1, kTol);
  EXPECT_DOUBLE_EQ(lower->median, 2.5);
  EXPECT_EQ(lower->min, 1.0);
  EXPECT_EQ(lower->max, 4.0);
  EXPECT_EQ(lower->worst, 4.0);
  EXPECT_EQ(lower->cvar90, 4.0);

  const auto higher = Summarize(v, Better::kHigher);
  ASSERT_TRUE(higher);
  EXPECT_EQ(higher->worst, 1.0);
  EXPECT_EQ(higher->cvar90, 1.0);
  EXPECT_DOUBLE_EQ(higher->median, 2.5);
  EXPECT_EQ(higher->min, 1.0);
  EXPECT_EQ(higher->max, 4.0);
}

TEST(Summarize, FiveValuesOddMedianAndFourDegreesOfFreedom) {
  // Deviations from the mean 5: -3, -1, -1, 0, 5; sum of squares 36, variance 36/4 = 9, sd 3.
  const std::vector<double> v = {4.0, 10.0, 2.0, 5.0, 4.0};
  const auto s = Summarize(v);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->n, 5u);
  EXPECT_DOUBLE_EQ(s->mean, 5.0);
  EXPECT_DOUBLE_EQ(s->sd, 3.0);
  const double half = kT4 * 3.0 / std::sqrt(5.0);
  EXPECT_NEAR(*s->ci95_low, 5.0 - half, kTol);
  EXPECT_NEAR(*s->ci95_high, 5.0 + half, kTol);
  EXPECT_EQ(s->median, 4.0);
  EXPECT_EQ(s->min, 2.0);
  EXPECT_EQ(s->max, 10.0);
  EXPECT_EQ(s->worst, 10.0);
  EXPECT_EQ(s->cvar90, 10.0);  // ceil(0.5) = 1 value

  const auto h = Summarize(v, Better::kHigher);
  EXPECT_EQ(h->worst, 2.0);
  EXPECT_EQ(h->cvar90, 2.0);
  EXPECT_EQ(h->median, 4.0);
}

TEST(Summarize, TenValuesEvenMedianAndASingleValueTail) {
  // 1..10 shuffled: mean 5.5, sum of squared deviations 82.5, sd = sqrt(82.5 / 9).
  const std::vector<double> v = {7, 2, 10, 5, 1, 9, 3, 6, 8, 4};
  const auto s = Summarize(v);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->n, 10u);
  EXPECT_DOUBLE_EQ(s->mean, 5.5);
  const double sd = std::sqrt(82.5 / 9.0);
  EXPECT_DOUBLE_EQ(s->sd, sd);
  const double half = kT9 * sd / std::sqrt(10.0);
  EXPECT_NEAR(*s->ci95_low, 5.5 - half, kTol);
  EXPECT_NEAR(*s->ci95_high, 5.5 + half, kTol);
  EXPECT_DOUBLE_EQ(s->median, 5.5);  // (5 + 6) / 2
  EXPECT_EQ(s->worst, 10.0);
  EXPECT_EQ(s->cvar90, 10.0);  // ceil(1.0) = 1 value, not 2

  const auto h = Summarize(v, Better::kHigher);
  EXPECT_EQ(h->worst, 1.0);
  EXPECT_EQ(h->cvar90, 1.0);
}

TEST(Summarize, ElevenValuesHaveATwoValueTail) {
  // 1..11: mean 6, sum of squared deviations 110, sd = sqrt(11); ceil(1.1) = 2 worst values.
  const std::vector<double> v = {6, 11, 1, 3, 10, 2, 8, 5, 9, 4, 7};
  const auto s = Summarize(v);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->mean, 6.0);
  EXPECT_DOUBLE_EQ(s->sd, std::sqrt(11.0));
  const double half = kT10;  // t_10 sd / sqrt(n) with sd = sqrt(n)
  EXPECT_NEAR(*s->ci95_low, 6.0 - half, kTol);
  EXPECT_NEAR(*s->ci95_high, 6.0 + half, kTol);
  EXPECT_EQ(s->median, 6.0);
  EXPECT_EQ(s->worst, 11.0);
  EXPECT_DOUBLE_EQ(s->cvar90, 10.5);  // (11 + 10) / 2

  const auto h = Summarize(v, Better::kHigher);
  EXPECT_EQ(h->worst, 1.0);
  EXPECT_DOUBLE_EQ(h->cvar90, 1.5);  // (1 + 2) / 2
}

TEST(Summarize, TwentyValuesTailIsTheMeanOfTheWorstTwo) {
  // 1..20 in reverse: mean 10.5, sum of squared deviations 665, variance 665/19 = 35.
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);
  const auto s = Summarize(v);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->n, 20u);
  EXPECT_DOUBLE_EQ(s->mean, 10.5);
  EXPECT_DOUBLE_EQ(s->sd, std::sqrt(35.0));
  const double half = kT19 * std::sqrt(35.0 / 20.0);
  EXPECT_NEAR(*s->ci95_low, 10.5 - half, kTol);
  EXPECT_NEAR(*s->ci95_high, 10.5 + half, kTol);
  EXPECT_DOUBLE_EQ(s->median, 10.5);  // (10 + 11) / 2
  EXPECT_EQ(s->min, 1.0);
  EXPECT_EQ(s->max, 20.0);
  EXPECT_EQ(s->worst, 20.0);
  EXPECT_DOUBLE_EQ(s->cvar90, 19.5);  // (20 + 19) / 2

  const auto h = Summarize(v, Better::kHigher);
  EXPECT_EQ(h->worst, 1.0);
  EXPECT_DOUBLE_EQ(h->cvar90, 1.5);
}

TEST(Summarize, SdKeepsPrecisionUnderALargeOffset) {
  // A one-pass sum-of-squares formula loses every digit here (x^2 ~ 1e18 > 2^53).
  const std::vector<double> v = {1e9 + 1.0, 1e9 + 2.0, 1e9 + 3.0};
  const auto s = Summarize(v);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->mean, 1e9 + 2.0);
  EXPECT_NEAR(s->sd, 1.0, 1e-12);
}

TEST(Summarize, RejectsNonFiniteValues) {
  const std::vector<double> nan = {1.0, std::numeric_limits<double>::quiet_NaN()};
  const std::vector<double> inf = {std::numeric_limits<double>::infinity()};
  EXPECT_THROW(Summarize(nan), std::invalid_argument);
  EXPECT_THROW(Summarize(inf), std::invalid_argument);
}

TEST(ComparePaired, SkipsIncompletePairsAndCountsTiesHalf) {
  // Complete pairs (candidate, baseline): (1, 2) (2, 2) (0, 4) (3, 1); diffs -1, 0, -4, 2:
  // mean -0.75, deviations -0.25, 0.75, -3.25, 2.75, sum of squares 18.75, variance 6.25, sd 2.5.
  const std::vector<std::optional<double>> candidate = {1.0, 2.0, std::nullopt, 0.0, 3.0, 7.0};
  const std::vector<std::optional<double>> baseline = {2.0, 2.0, 4.0, 4.0, 1.0, std::nullopt};
  const auto p = ComparePaired(candidate, baseline, Better::kLower);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->n, 4u);
  EXPECT_DOUBLE_EQ(p->mean_diff, -0.75);
  EXPECT_DOUBLE_EQ(p->sd_diff, 2.5);
  ASSERT_TRUE(p->ci95_low && p->ci95_high);
  const double half = kT3 * 2.5 / 2.0;
  EXPECT_NEAR(*p->ci95_low, -0.75 - half, kTol);
  EXPECT_NEAR(*p->ci95_high, -0.75 + half, kTol);
  EXPECT_DOUBLE_EQ(p->win_rate, (1.0 + 0.5 + 1.0 + 0.0) / 4.0);
}

TEST(ComparePaired, DirectionDecidesTheWinsNotTheDifferences) {
  const std::vector<std::optional<double>> candidate = {1.0, 2.0, 0.0, 3.0};
  const std::vector<std::optional<double>> baseline = {2.0, 2.0, 4.0, 1.0};
  const auto lower = ComparePaired(candidate, baseline, Better::kLower);
  const auto higher = ComparePaired(candidate, baseline, Better::kHigher);
  ASSERT_TRUE(lower && higher);
  EXPECT_DOUBLE_EQ(lower->win_rate, 0.625);
  EXPECT_DOUBLE_EQ(higher->win_rate, 0.375);  // (0 + 0.5 + 0 + 1) / 4
  // The difference is candidate - baseline whichever way is better.
  EXPECT_DOUBLE_EQ(higher->mean_diff, -0.75);
  EXPECT_DOUBLE_EQ(higher->sd_diff, 2.5);
}

TEST(ComparePaired, OnePairHasNoIntervalAndNoPairIsUndefined) {
  const std::vector<std::optional<double>> c1 = {std::nullopt, 5.0};
  const std::vector<std::optional<double>> b1 = {1.0, 2.0};
  const auto p = ComparePaired(c1, b1);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->n, 1u);
  EXPECT_EQ(p->mean_diff, 3.0);
  EXPECT_EQ(p->sd_diff, 0.0);
  EXPECT_FALSE(p->ci95_low);
  EXPECT_FALSE(p->ci95_high);
  EXPECT_EQ(p->win_rate, 0.0);

  const std::vector<std::optional<double>> c2 = {std::nullopt, 5.0};
  const std::vector<std::optional<double>> b2 = {1.0, std::nullopt};
  EXPECT_FALSE(ComparePaired(c2, b2));
  EXPECT_FALSE(
      ComparePaired(std::vector<std::optional<double>>{}, std::vector<std::optional<double>>{}));
}

TEST(ComparePaired, RejectsDifferentSizes) {
  const std::vector<std::optional<double>> c = {1.0, 2.0};
  const std::vector<std::optional<double>> b = {1.0};
  EXPECT_THROW(ComparePaired(c, b), std::invalid_argument);
}

TEST(StudentTQuantile, MatchesTheTable) {
  EXPECT_NEAR(StudentTQuantile(0.975, 1), kT1, 1e-9);
  EXPECT_NEAR(StudentTQuantile(0.975, 4), kT4, 1e-9);
  EXPECT_NEAR(StudentTQuantile(0.975, 9), kT9, 1e-9);
  EXPECT_NEAR(StudentTQuantile(0.975, 30), kT30, 1e-9);
  // dof 1 is the Cauchy distribution: t_{0.75} = tan(pi/4) = 1.
  EXPECT_NEAR(StudentTQuantile(0.75, 1), 1.0, 1e-12);
}

TEST(StudentTQuantile, IsSymmetricAboutTheMedian) {
  EXPECT_NEAR(StudentTQuantile(0.5, 5), 0.0, 1e-12);
  for (const double dof : {1.0, 2.5, 7.0, 30.0}) {
    for (const double p : {0.6, 0.9, 0.975, 0.999}) {
      EXPECT_NEAR(StudentTQuantile(1.0 - p, dof), -StudentTQuantile(p, dof), 1e-9)
          << "dof " << dof << " p " << p;
    }
  }
}

TEST(StudentTQuantile, RejectsOutOfRangeArguments) {
  EXPECT_THROW(StudentTQuantile(0.0, 3), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(0.975, 0.5), std::invalid_argument);
  EXPECT_THROW(StudentTQuantile(std::numeric_limits<double>::quiet_NaN(), 3),
               std::invalid_argument);
}

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

// Ten identical values (a noise-free scenario over ten seeds): mean exactly the value, spread and
// interval half-width exactly zero, not the rounding residue of sum / n.
TEST(Summarize, IdenticalValuesHaveExactlyZeroSpread) {
  const std::vector<double> v(10, 0.1 + 0.2);
  const auto s = Summarize(v);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->mean, 0.1 + 0.2);
  EXPECT_EQ(s->sd, 0.0);
  ASSERT_TRUE(s->ci95_low && s->ci95_high);
  EXPECT_EQ(*s->ci95_low, s->mean);
  EXPECT_EQ(*s->ci95_high, s->mean);
}

}  // namespace
}  // namespace rotorlab
