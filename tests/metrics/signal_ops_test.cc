// Building blocks of the metrics: windows, trapezoids, the centred moving average, the settle
// search.

#include "rotorlab/metrics/signal_ops.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "metrics_test_util.h"
#include "rotorlab/core/types.h"

namespace rotorlab {
namespace {

using testing::MakeLog;

TEST(ResolveWindow, SelectsTheRowsInsideAndToleratesRoundedBounds) {
  const SimLog log = MakeLog(1.0, 1000.0);
  const auto all = ResolveWindow(log, {});
  ASSERT_TRUE(all);
  EXPECT_EQ(all->first, 0u);
  EXPECT_EQ(all->last, 1000u);
  // 0.1 + 0.2 rounds above 0.3; the row at t = 0.3 is still in.
  const auto part = ResolveWindow(log, {0.1, 0.1 + 0.2});
  ASSERT_TRUE(part);
  EXPECT_EQ(part->first, 100u);
  EXPECT_EQ(part->last, 300u);
  EXPECT_EQ(part->size(), 201u);
}

TEST(ResolveWindow, UndefinedOutsideTheLogReversedOrEmpty) {
  const SimLog log = MakeLog(1.0, 1000.0);
  EXPECT_FALSE(ResolveWindow(log, {2.0, 3.0}));
  EXPECT_FALSE(ResolveWindow(log, {-3.0, -2.0}));
  EXPECT_FALSE(ResolveWindow(log, {0.6, 0.4}));
  EXPECT_FALSE(ResolveWindow(log, {0.1005, 0.1009}));  // between two rows
  EXPECT_FALSE(ResolveWindow(SimLog(10), {}));
  EXPECT_FALSE(SampleInterval(SimLog(10)));
  EXPECT_FALSE(SampleInterval(MakeLog(0.0, 1000.0)));  // one row
  EXPECT_NEAR(*SampleInterval(log), 1e-3, 1e-15);
}

TEST(Trapezoid, IntegratesLinearExactlyAndAveragesOverTheSpan) {
  const std::vector<double> t = {0.0, 0.5, 1.5, 2.0};
  const std::vector<double> f = {1.0, 2.0, 4.0, 5.0};  // f = 1 + 2t
  EXPECT_DOUBLE_EQ(TrapezoidIntegral(t, f), 2.0 + 4.0);
  EXPECT_DOUBLE_EQ(*TimeAverage(t, f), 3.0);
  EXPECT_FALSE(TimeAverage(std::vector<double>{1.0}, std::vector<double>{1.0}));
  const auto c = CumulativeTrapezoid(t, f);
  EXPECT_DOUBLE_EQ(c[0], 0.0);
  EXPECT_DOUBLE_EQ(c[2], 0.75 + 3.0);
}

TEST(CentredMovingAverage, KeepsLinearAndRemovesWholePeriods) {
  std::vector<double> t, lin, sine;
  for (int k = 0; k <= 1000; ++k) {
    t.push_back(k * 1e-3);
    lin.push_back(3.0 - 2.0 * t.back());
    sine.push_back(std::sin(2.0 * kPi * 50.0 * t.back()));
  }
  const auto ml = CentredMovingAverage(t, lin, 100);
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(ml[k], lin[k], 1e-12) << k;
  const auto ms = CentredMovingAverage(t, sine, 100);  // 0.2 s = 10 periods
  for (std::size_t k = 100; k + 100 < t.size(); ++k) EXPECT_NEAR(ms[k], 0.0, 1e-12) << k;
  EXPECT_DOUBLE_EQ(ms.front(), sine.front());  // the window shrinks to one sample at the ends
  EXPECT_DOUBLE_EQ(ms.back(), sine.back());
}

TEST(SettleTime, LastExitInterpolatedNeverOrFromTheStart) {
  const std::vector<double> t = {0.0, 1.0, 2.0, 3.0, 4.0};
  EXPECT_DOUBLE_EQ(*SettleTime(t, std::vector<double>{0.1, 0.2, 0.1, 0.0, 0.0}, 0.5), 0.0);
  EXPECT_FALSE(SettleTime(t, std::vector<double>{0.0, 0.0, 0.0, 0.0, 1.0}, 0.5));
  // Above at t = 2 (value 1), below at t = 3 (value 0): crosses 0.25 at 2.75. The earlier dip at
  // t = 1 does not count.
  EXPECT_DOUBLE_EQ(*SettleTime(t, std::vector<double>{2.0, 0.0, 1.0, 0.0, 0.1}, 0.25), 2.75);
}

TEST(ChannelError, IsReferenceMinusActualWithYawWrapped) {
  const SimLog log = MakeLog(0.0, 1000.0, [](double, SimLog& l) {
    l.Set(LogColumn::kXRef, 1.0);
    l.Set(LogColumn::kX, 0.25);
    l.Set(LogColumn::kYRef, 3.0);
    l.Set(LogColumn::kZ, 4.0);
    l.Set(LogColumn::kPsiRef, kPi - 0.1);
    l.Set(LogColumn::kPsi, -kPi + 0.1);
  });
  EXPECT_DOUBLE_EQ(ChannelError(log, 0, ErrorChannel::kX), 0.75);
  EXPECT_NEAR(ChannelError(log, 0, ErrorChannel::kPsi), -0.2, 1e-12);
  EXPECT_NEAR(PositionErrorNorm(log, 0), std::sqrt(0.75 * 0.75 + 9.0 + 16.0), 1e-12);
}

}  // namespace
}  // namespace rotorlab
