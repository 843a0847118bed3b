#include "rotorlab/sensors/sample_clock.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace rotorlab {
namespace {

// Ticks of a 1 kHz physics grid t_n = n h on which a clock at `rate_hz` samples, over n < steps.
std::vector<std::int64_t> SampledTicks(double rate_hz, std::int64_t steps) {
  SampleClock clock(rate_hz);
  const double h = 1.0 / 1000.0;
  std::vector<std::int64_t> ticks;
  for (std::int64_t n = 0; n < steps; ++n) {
    if (clock.Tick(static_cast<double>(n) * h)) ticks.push_back(n);
  }
  return ticks;
}

TEST(SampleClock, DividingRatesHitEveryKthTickWithoutDriftOverLongRuns) {
  // 2000 s at 1 kHz: an accumulated period would have drifted by many ulps by then.
  for (const double rate : {500.0, 100.0, 10.0}) {
    SCOPED_TRACE(rate);
    const std::int64_t every = std::llround(1000.0 / rate);
    const std::vector<std::int64_t> ticks = SampledTicks(rate, 2'000'000);
    ASSERT_EQ(static_cast<std::int64_t>(ticks.size()), 2'000'000 / every);
    for (std::size_t k = 0; k < ticks.size(); ++k) {
      ASSERT_EQ(ticks[k], static_cast<std::int64_t>(k) * every) << "sample " << k;
    }
  }
}

TEST(SampleClock, NonDividingRateSamplesOnTheFirstTickAtOrAfterEachDueTime) {
  // 30 Hz on a 1 kHz grid: sample k lands on tick ceil(1000 k / 30).
  const std::vector<std::int64_t> ticks = SampledTicks(30.0, 1000);
  ASSERT_EQ(ticks.size(), 30u);
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    const auto expected =
        static_cast<std::int64_t>(std::ceil(1000.0 * static_cast<double>(k) / 30.0 - 1e-9));
    EXPECT_EQ(ticks[k], expected) << "sample " << k;
  }
}

TEST(SampleClock, ToleratesRoundingJustBelowTheDueTime) {
  SampleClock clock(10.0);
  EXPECT_TRUE(clock.Tick(0.0));
  EXPECT_FALSE(clock.Tick(0.0999));
  EXPECT_TRUE(clock.Tick(0.1 - 1e-12));  // 0.1 computed with rounding error
  EXPECT_FALSE(clock.Tick(0.1));         // one sample per due time
  EXPECT_DOUBLE_EQ(clock.next_due_s(), 0.2);
}

TEST(SampleClock, SkippedDueTimesAreDroppedNotBurst) {
  SampleClock clock(10.0);
  EXPECT_TRUE(clock.Tick(0.0));
  EXPECT_TRUE(clock.Tick(0.35));   // 0.1, 0.2, 0.3 were missed: one sample now
  EXPECT_FALSE(clock.Tick(0.36));  // no catch-up burst
  EXPECT_DOUBLE_EQ(clock.next_due_s(), 0.4);
  EXPECT_TRUE(clock.Tick(0.4));
}

TEST(SampleClock, ResetStartsAgainAtZero) {
  SampleClock clock(100.0);
  EXPECT_TRUE(clock.Tick(0.0));
  EXPECT_FALSE(clock.Tick(0.005));
  clock.Reset();
  EXPECT_TRUE(clock.Tick(0.0));
}

}  // namespace
}  // namespace rotorlab
