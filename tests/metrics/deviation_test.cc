// T-X2 (spec §17.4): the M8 deviation detector on synthetic bumps of ||e_p||.

#include "rotorlab/metrics/deviation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "metrics_test_util.h"

namespace rotorlab {
namespace {

using testing::MakeLog;

constexpr double kDt = 1e-3;

// A log whose position error is e_x = error(t) (x_ref = error, x = 0) over [0, duration].
SimLog ErrorLog(double duration, const std::function<double(double)>& error) {
  return MakeLog(duration, 1.0 / kDt,
                 [&](double t, SimLog& l) { l.Set(LogColumn::kXRef, error(t)); });
}

// 1 on [a, b) (rows compared with a margin well below one sample).
bool Inside(double t, double a, double b) {
  return t >= a - 1e-9 && t < b - 1e-9;
}

TEST(Deviation, GaussianBumpGivesTheThresholdCrossings) {
  const MetricOptions opt;  // 0.2 m / 0.1 m, 1-s dwells, guard 15 s
  const SimLog log =
      ErrorLog(45.0, [](double t) { return 0.5 * std::exp(-std::pow((t - 30.0) / 3.0, 2)); });
  const auto dev = DetectDeviations(log, opt);
  ASSERT_TRUE(dev);
  ASSERT_EQ(dev->size(), 1u);
  // First sample above 0.2: just after 30 - 3 sqrt(ln 2.5); first below 0.1 after 30 + 3 sqrt(ln
  // 5).
  EXPECT_NEAR((*dev)[0].start_s, 30.0 - 3.0 * std::sqrt(std::log(2.5)), kDt);
  ASSERT_TRUE((*dev)[0].return_s);
  EXPECT_NEAR(*(*dev)[0].return_s, 30.0 + 3.0 * std::sqrt(std::log(5.0)), kDt);
  EXPECT_FALSE(RemainsDeviated(*dev));
}

TEST(Deviation, NoEventBelowTheThresholdOrShorterThanTheDwell) {
  const MetricOptions opt;
  const SimLog low =
      ErrorLog(40.0, [](double t) { return 0.19 * std::exp(-std::pow(t - 25.0, 2)); });
  ASSERT_TRUE(DetectDeviations(low, opt));
  EXPECT_TRUE(DetectDeviations(low, opt)->empty());
  const SimLog brief = ErrorLog(40.0, [](double t) { return Inside(t, 20.0, 20.9) ? 0.3 : 0.0; });
  EXPECT_TRUE(DetectDeviations(brief, opt)->empty());
}

TEST(Deviation, RectangularBumpStartsAndReturnsOnItsEdges) {
  const MetricOptions opt;
  const SimLog log = ErrorLog(40.0, [](double t) { return Inside(t, 20.0, 21.5) ? 0.3 : 0.0; });
  const auto dev = DetectDeviations(log, opt);
  ASSERT_EQ(dev->size(), 1u);
  EXPECT_NEAR((*dev)[0].start_s, 20.0, 1e-9);
  EXPECT_NEAR(*(*dev)[0].return_s, 21.5, 1e-9);
}

TEST(Deviation, RemainsDeviatedWithoutAReturn) {
  const MetricOptions opt;
  const SimLog stays = ErrorLog(40.0, [](double t) { return t >= 25.0 ? 0.3 : 0.0; });
  const auto dev = DetectDeviations(stays, opt);
  ASSERT_EQ(dev->size(), 1u);
  EXPECT_NEAR((*dev)[0].start_s, 25.0, 1e-9);
  EXPECT_FALSE((*dev)[0].return_s);
  EXPECT_TRUE(RemainsDeviated(*dev));
  // Between the two thresholds the vehicle has not returned (hysteresis).
  const SimLog between = ErrorLog(
      40.0, [](double t) { return Inside(t, 20.0, 22.0) ? 0.3 : (t >= 22.0 ? 0.15 : 0.0); });
  EXPECT_TRUE(RemainsDeviated(*DetectDeviations(between, opt)));
  // Returned, but the log ends before the 1-s return dwell is complete.
  const SimLog late = ErrorLog(23.5, [](double t) { return Inside(t, 20.0, 22.8) ? 0.3 : 0.0; });
  EXPECT_TRUE(RemainsDeviated(*DetectDeviations(late, opt)));
}

TEST(Deviation, ShortDipIsNoReturnAndDetectionResumesAfterAReturn) {
  const MetricOptions opt;
  const SimLog log = ErrorLog(45.0, [](double t) {
    if (Inside(t, 20.0, 26.0)) return Inside(t, 23.0, 23.5) ? 0.05 : 0.3;  // 0.5-s dip
    if (Inside(t, 30.0, 33.0)) return 0.4;
    return 0.0;
  });
  const auto dev = DetectDeviations(log, opt);
  ASSERT_EQ(dev->size(), 2u);
  EXPECT_NEAR((*dev)[0].start_s, 20.0, 1e-9);
  EXPECT_NEAR(*(*dev)[0].return_s, 26.0, 1e-9);
  EXPECT_NEAR((*dev)[1].start_s, 30.0, 1e-9);
  EXPECT_NEAR(*(*dev)[1].return_s, 33.0, 1e-9);
  EXPECT_FALSE(RemainsDeviated(*dev));
}

TEST(Deviation, EvaluatedFromTheGuardOnly) {
  const MetricOptions opt;
  // Deviated from 10 s to 20 s: the run is counted from the guard at 15 s.
  const SimLog log = ErrorLog(30.0, [](double t) { return Inside(t, 10.0, 20.0) ? 0.3 : 0.0; });
  const auto dev = DetectDeviations(log, opt);
  ASSERT_EQ(dev->size(), 1u);
  EXPECT_NEAR((*dev)[0].start_s, 15.0, 1e-9);
  EXPECT_NEAR(*(*dev)[0].return_s, 20.0, 1e-9);
  // Before the guard nothing counts; a log that ends before it is undefined.
  const SimLog early = ErrorLog(30.0, [](double t) { return Inside(t, 5.0, 12.0) ? 0.3 : 0.0; });
  EXPECT_TRUE(DetectDeviations(early, opt)->empty());
  EXPECT_FALSE(DetectDeviations(ErrorLog(10.0, [](double) { return 1.0; }), opt));
  EXPECT_FALSE(DetectDeviations(SimLog(4), opt));
}

TEST(Deviation, UsesTheNormOfAllThreeAxes) {
  const MetricOptions opt;
  // 0.15 m in each of y and z: ||e_p|| = 0.212 m > 0.2 m although each axis is below it.
  const SimLog log = MakeLog(30.0, 1.0 / kDt, [](double t, SimLog& l) {
    if (Inside(t, 18.0, 22.0)) {
      l.Set(LogColumn::kY, 0.15);
      l.Set(LogColumn::kZRef, 0.15);
    }
  });
  const auto dev = DetectDeviations(log, opt);
  ASSERT_EQ(dev->size(), 1u);
  EXPECT_NEAR((*dev)[0].start_s, 18.0, 1e-9);
}

}  // namespace
}  // namespace rotorlab
