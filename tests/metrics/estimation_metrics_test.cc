// T-X1 for M7 (spec §14, §17.4): the PE lag of a delayed copy and the DO step delays of the ESO and
// variant-B closed forms (§10.4).

#include "rotorlab/metrics/estimation_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "metrics_test_util.h"

namespace rotorlab {
namespace {

using testing::MakeLog;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

double TrueX(double t) {
  return 2.0 * std::sin(2.0 * t) + 0.5 * std::sin(3.1 * t);
}

// x_hat(t) = x(t - lag), NaN before the first fix at 0.5 s.
SimLog DelayedEstimate(double lag, double rate_hz) {
  return MakeLog(20.0, rate_hz, [=](double t, SimLog& l) {
    l.Set(LogColumn::kX, TrueX(t));
    l.Set(LogColumn::kXHat, t < 0.5 ? kNan : TrueX(t - lag));
  });
}

TEST(PositionDelay, DelayedCopyOfASinusoid) {
  const MetricOptions opt;
  const auto d = EstimatePositionDelay(DelayedEstimate(0.13, 1000.0), Axis::kX, opt);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->delay_s, 0.13, 1e-12);
  EXPECT_LT(d->rms_m, 1e-9);
  // At 150 Hz a 10-ms lag is 1.5 samples: the truth is interpolated between rows.
  const auto coarse = EstimatePositionDelay(DelayedEstimate(0.13, 150.0), Axis::kX, opt);
  ASSERT_TRUE(coarse);
  EXPECT_NEAR(coarse->delay_s, 0.13, 1e-12);
  EXPECT_LT(coarse->rms_m, 1e-3);
  // A lag between two grid points goes to the nearer one.
  EXPECT_NEAR(EstimatePositionDelay(DelayedEstimate(0.137, 1000.0), Axis::kX, opt)->delay_s, 0.14,
              1e-12);
  // No lag at all.
  EXPECT_NEAR(EstimatePositionDelay(DelayedEstimate(0.0, 1000.0), Axis::kX, opt)->delay_s, 0.0,
              1e-12);
}

TEST(PositionDelay, UndefinedWithoutAnEstimate) {
  const MetricOptions opt;
  const SimLog none = MakeLog(5.0, 1000.0, [](double t, SimLog& l) {
    l.Set(LogColumn::kX, TrueX(t));
    l.Set(LogColumn::kXHat, kNan);
  });
  EXPECT_FALSE(EstimatePositionDelay(none, Axis::kX, opt));
  EXPECT_FALSE(EstimatePositionDelay(SimLog(2), Axis::kX, opt));
  EXPECT_FALSE(EstimatePositionDelay(MakeLog(0.5, 1000.0), Axis::kX, opt));  // shorter than 1 s
  MetricOptions bad;
  bad.pe_delay_step_s = 0.0;
  EXPECT_FALSE(EstimatePositionDelay(DelayedEstimate(0.13, 1000.0), Axis::kX, bad));
}

TEST(PositionEstimateRms, SkipsRowsBeforeTheFirstFix) {
  const SimLog log = MakeLog(5.0, 1000.0, [](double t, SimLog& l) {
    const bool fixed = t >= 0.5;
    l.Set(LogColumn::kX, std::sin(t));
    l.Set(LogColumn::kXHat, fixed ? std::sin(t) + 0.1 : kNan);
    l.Set(LogColumn::kVx, 1.0);
    l.Set(LogColumn::kVxHat, fixed ? 0.8 : kNan);
    l.Set(LogColumn::kYHat, kNan);
    l.Set(LogColumn::kVyHat, kNan);
  });
  const PositionEstimateRms rms = ComputePositionEstimateRms(log);
  ASSERT_TRUE(rms.position_m[0] && rms.velocity_mps[0]);
  EXPECT_NEAR(*rms.position_m[0], 0.1, 1e-12);
  EXPECT_NEAR(*rms.velocity_mps[0], 0.2, 1e-12);
  EXPECT_FALSE(rms.position_m[1]);
  EXPECT_FALSE(rms.velocity_mps[1]);
  EXPECT_NEAR(*rms.position_m[2], 0.0, 1e-15);  // z_hat = z = 0 throughout
  EXPECT_FALSE(ComputePositionEstimateRms(SimLog(1)).position_m[0]);
}

// Root of e^{-x}(1 + x + x^2/2) = 0.1 (the ESO's 90% point, spec §10.4: 5.322).
double EsoNinetyPercent() {
  double x = 5.0;
  for (int i = 0; i < 50; ++i) {
    const double f = std::exp(-x) * (1.0 + x + 0.5 * x * x) - 0.1;
    const double df = -std::exp(-x) * 0.5 * x * x;
    x -= f / df;
  }
  return x;
}

constexpr double kOnset = 5.0;

// d_x steps from `before` to `after` at the onset; dhat follows with the normalised response.
template <class Response>
SimLog ObserverStep(double before, double after, double duration, Response response) {
  return MakeLog(duration, 1000.0, [=](double t, SimLog& l) {
    const bool on = t >= kOnset;
    l.Set(LogColumn::kDx, on ? after : before);
    l.Set(LogColumn::kDhatX, before + (on ? (after - before) * response(t - kOnset) : 0.0));
  });
}

TEST(ObserverDelay, EsoStepClosedForm) {
  const MetricOptions opt;  // 10% band, 1-s hold
  const double w = 4.0;
  const auto eso = [w](double s) {
    const double x = w * s;
    return 1.0 - std::exp(-x) * (1.0 + x + 0.5 * x * x);
  };
  const SimLog log = ObserverStep(0.5, 2.0, 10.0, eso);
  EXPECT_NEAR(*MeasureDisturbanceStep(log, DisturbanceChannel::kX, kOnset, opt), 1.5, 1e-12);
  const auto tau = ComputeObserverDelay(log, DisturbanceChannel::kX, kOnset, opt);
  ASSERT_TRUE(tau);
  EXPECT_NEAR(*tau, EsoNinetyPercent() / w, 1e-3);  // within one log sample
  EXPECT_NEAR(*tau, 5.322 / w, 1e-3);
  // The step size as an argument gives the same.
  EXPECT_NEAR(*ComputeObserverDelay(log, DisturbanceChannel::kX, kOnset, opt, 1.5), *tau, 1e-12);
}

TEST(ObserverDelay, VariantBFirstOrderClosedForm) {
  const MetricOptions opt;
  const double wf = 5.0;
  const SimLog log =
      ObserverStep(0.0, -0.7, 10.0, [wf](double s) { return 1.0 - std::exp(-wf * s); });
  const auto tau = ComputeObserverDelay(log, DisturbanceChannel::kX, kOnset, opt);
  ASSERT_TRUE(tau);
  EXPECT_NEAR(*tau, std::log(10.0) / wf, 1e-3);
}

TEST(ObserverDelay, UndefinedWithoutAHoldAStepOrARowBeforeOnset) {
  const MetricOptions opt;
  const double wf = 5.0;
  const auto response = [wf](double s) { return 1.0 - std::exp(-wf * s); };
  // The log ends 0.5 s after the estimate enters the band: the 1-s hold is not met.
  const SimLog short_log = ObserverStep(0.0, 1.0, kOnset + std::log(10.0) / wf + 0.5, response);
  EXPECT_FALSE(ComputeObserverDelay(short_log, DisturbanceChannel::kX, kOnset, opt));
  // No step in the channel.
  const SimLog flat = ObserverStep(0.3, 0.3, 10.0, response);
  EXPECT_FALSE(ComputeObserverDelay(flat, DisturbanceChannel::kX, kOnset, opt));
  EXPECT_FALSE(ComputeObserverDelay(flat, DisturbanceChannel::kX, kOnset, opt, 0.0));
  // Onset at or before the first row: nothing before it to measure the step from.
  EXPECT_FALSE(MeasureDisturbanceStep(flat, DisturbanceChannel::kX, 0.0, opt));
  EXPECT_FALSE(MeasureDisturbanceStep(flat, DisturbanceChannel::kX, 20.0, opt));
  EXPECT_FALSE(ComputeObserverDelay(SimLog(1), DisturbanceChannel::kX, kOnset, opt));
}

TEST(ObserverRms, ConstantEstimationError) {
  const SimLog log = MakeLog(2.0, 1000.0, [](double t, SimLog& l) {
    l.Set(LogColumn::kDPhi, std::sin(t));
    l.Set(LogColumn::kDhatPhi, std::sin(t) - 0.3);
  });
  EXPECT_NEAR(*ComputeObserverRms(log, DisturbanceChannel::kPhi), 0.3, 1e-12);
  EXPECT_NEAR(*ComputeObserverRms(log, DisturbanceChannel::kPsi), 0.0, 1e-15);
  EXPECT_FALSE(ComputeObserverRms(log, DisturbanceChannel::kPhi, {3.0, 4.0}));
}

}  // namespace
}  // namespace rotorlab
