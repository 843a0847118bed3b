// T-X1 for M1, M4, M5 and M6 (spec §14, §17.4): each metric on a synthetic closed-form signal.

#include "rotorlab/metrics/tracking_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "metrics_test_util.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

using testing::MakeLog;

// Unit step response of w_n^2 / (s^2 + 2 zeta w_n s + w_n^2), 0 < zeta < 1.
double SecondOrderStep(double t, double zeta, double wn) {
  const double root = std::sqrt(1.0 - zeta * zeta);
  const double wd = wn * root;
  return 1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / root * std::sin(wd * t));
}

double OvershootPct(double zeta) {
  return 100.0 * std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
}

TEST(ErrorStats, IseOfADecayingExponentialMatchesTheClosedForm) {
  const double e0 = 2.0, a = 0.5, T = 10.0;
  const SimLog log = MakeLog(T, 1000.0, [&](double t, SimLog& l) {
    l.Set(LogColumn::kXRef, e0 * std::exp(-a * t));  // x = 0: e_x = e0 e^{-at}
  });
  const auto s = ComputeErrorStats(log, ErrorSignal::kX);
  ASSERT_TRUE(s);
  const double ise = e0 * e0 * (1.0 - std::exp(-2.0 * a * T)) / (2.0 * a);
  EXPECT_NEAR(s->ise / ise, 1.0, 1e-6);
  EXPECT_NEAR(s->iae / (e0 * (1.0 - std::exp(-a * T)) / a), 1.0, 1e-6);
  const double itae = e0 * (1.0 - std::exp(-a * T) * (1.0 + a * T)) / (a * a);
  EXPECT_NEAR(s->itae / itae, 1.0, 1e-6);
  EXPECT_NEAR(s->rmse, std::sqrt(ise / T), 1e-6);
  EXPECT_DOUBLE_EQ(s->max_abs, e0);
  // A sub-window [2, 4].
  const auto w = ComputeErrorStats(log, ErrorSignal::kX, {2.0, 4.0});
  ASSERT_TRUE(w);
  EXPECT_NEAR(w->ise / (e0 * e0 * (std::exp(-4.0 * a) - std::exp(-8.0 * a)) / (2.0 * a)), 1.0,
              1e-6);
}

TEST(ErrorStats, PositionIseIsTheSumOfTheChannels) {
  const SimLog log = MakeLog(5.0, 1000.0, [](double t, SimLog& l) {
    l.Set(LogColumn::kXRef, std::exp(-t));
    l.Set(LogColumn::kY, 0.5 * std::cos(t));  // e_y = -y
    l.Set(LogColumn::kZRef, 1.0 + 0.1 * t);
    l.Set(LogColumn::kZ, 1.0);
  });
  const double sum = ComputeErrorStats(log, ErrorSignal::kX)->ise +
                     ComputeErrorStats(log, ErrorSignal::kY)->ise +
                     ComputeErrorStats(log, ErrorSignal::kZ)->ise;
  EXPECT_NEAR(ComputeErrorStats(log, ErrorSignal::kPositionNorm)->ise, sum, 1e-12 * sum);
}

TEST(ErrorStats, YawErrorWrapsAcrossPi) {
  const SimLog log = MakeLog(4.0, 1000.0, [](double, SimLog& l) {
    l.Set(LogColumn::kPsiRef, kPi - 0.1);
    l.Set(LogColumn::kPsi, -kPi + 0.1);  // 0.2 rad apart the short way, not 2 pi - 0.2
  });
  const auto s = ComputeErrorStats(log, ErrorSignal::kPsi);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->ise, 0.04 * 4.0, 1e-12);
  EXPECT_NEAR(s->max_abs, 0.2, 1e-12);
}

TEST(TrackingMetrics, EmptyOutsideOrOneRowWindowsAreUndefined) {
  const MetricOptions opt;
  const SimLog empty(16);
  const SimLog one = MakeLog(0.0, 1000.0);
  const SimLog log = MakeLog(2.0, 1000.0);
  for (const SimLog* l : {&empty, &one}) {
    EXPECT_FALSE(ComputeErrorStats(*l, ErrorSignal::kX));
    EXPECT_FALSE(ComputeSteadyStateError(*l, opt, 1.0));
    EXPECT_FALSE(ComputeStepSettlingTime(*l, ErrorChannel::kX, opt));
    EXPECT_FALSE(ComputeTrackingSettlingTime(*l, opt));
    EXPECT_FALSE(ComputeStepOvershoot(*l, ErrorChannel::kX, opt));
    EXPECT_FALSE(ComputeTrackingOvershoot(*l, ErrorChannel::kX, opt));
  }
  const TimeWindow outside{5.0, 6.0};
  EXPECT_FALSE(ComputeErrorStats(log, ErrorSignal::kPositionNorm, outside));
  EXPECT_FALSE(ComputeStepSettlingTime(log, ErrorChannel::kZ, opt, outside));
  EXPECT_FALSE(ComputeTrackingSettlingTime(log, opt, outside));
  EXPECT_FALSE(ComputeTrackingOvershoot(log, ErrorChannel::kX, opt, outside));
  EXPECT_FALSE(ComputeErrorStats(log, ErrorSignal::kX, {1.0, 1.0}));  // one row
}

TEST(SteadyStateError, ConstantOffsetOverTheLastWindow) {
  const MetricOptions opt;  // T_ss = 10 s
  const SimLog log = MakeLog(25.0, 1000.0, [](double t, SimLog& l) {
    const bool steady = t >= 15.0 - 1e-9;
    l.Set(LogColumn::kXRef, 2.0 + (steady ? 0.1 : 1.5));
    l.Set(LogColumn::kX, 2.0);
    l.Set(LogColumn::kY, steady ? 0.2 : -3.0);  // e_y = -0.2
    l.Set(LogColumn::kZRef, steady ? 1.05 : 0.0);
    l.Set(LogColumn::kZ, 1.0);
    l.Set(LogColumn::kPsiRef, 0.3);
    l.Set(LogColumn::kPsi, 0.1);
  });
  const auto s = ComputeSteadyStateError(log, opt, 2.0);
  ASSERT_TRUE(s);
  const double rms = std::sqrt(0.1 * 0.1 + 0.2 * 0.2 + 0.05 * 0.05);
  EXPECT_NEAR(s->rms_m, rms, 1e-12);
  ASSERT_TRUE(s->pct);
  EXPECT_NEAR(*s->pct, 100.0 * rms / 2.0, 1e-10);
  EXPECT_NEAR(s->bias_x_m, 0.1, 1e-12);
  EXPECT_NEAR(s->bias_y_m, -0.2, 1e-12);
  EXPECT_NEAR(s->bias_z_m, 0.05, 1e-12);
  EXPECT_NEAR(s->bias_psi_rad, 0.2, 1e-12);
  EXPECT_NEAR(s->window.begin_s, 15.0, 1e-9);
  EXPECT_DOUBLE_EQ(s->window.end_s, 25.0);
  EXPECT_FALSE(ComputeSteadyStateError(log, opt, 0.0)->pct);  // L_ref <= 0: SSE% undefined
  EXPECT_FALSE(ComputeSteadyStateError(log, opt)->pct);
}

TEST(SteadyStateError, ShortLogUsesTheWholeLog) {
  const SimLog log = MakeLog(3.0, 1000.0, [](double, SimLog& l) { l.Set(LogColumn::kX, 0.4); });
  const auto s = ComputeSteadyStateError(log, MetricOptions{});
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->rms_m, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(s->window.begin_s, 0.0);
}

// x = y_f + (x0 - y_f) e^{-(t - t0)/tau} from t0 on.
SimLog FirstOrderStep(double x0, double target, double tau, double t0, double duration) {
  return MakeLog(duration, 1000.0, [=](double t, SimLog& l) {
    l.Set(LogColumn::kXRef, target);
    l.Set(LogColumn::kX, t < t0 ? x0 : target + (x0 - target) * std::exp(-(t - t0) / tau));
  });
}

TEST(StepSettlingTime, FirstOrderStepSettlesAtTauLn50) {
  const MetricOptions opt;
  const double tau = 0.8;
  // A 5-m step: band 0.02 * 5 = 0.1 m, above the 0.05-m floor.
  const auto ts =
      ComputeStepSettlingTime(FirstOrderStep(0.0, 5.0, tau, 0.0, 10.0), ErrorChannel::kX, opt);
  ASSERT_TRUE(ts);
  EXPECT_NEAR(*ts, tau * std::log(50.0), 1e-5);
  // Downwards, starting at t = 2 s, measured from the window start.
  const auto down = ComputeStepSettlingTime(FirstOrderStep(6.0, 1.0, tau, 2.0, 12.0),
                                            ErrorChannel::kX, opt, {2.0, 12.0});
  ASSERT_TRUE(down);
  EXPECT_NEAR(*down, tau * std::log(50.0), 1e-5);
  // A 1-m step hits the floor: band 0.05 m = 5% of the step.
  const auto small =
      ComputeStepSettlingTime(FirstOrderStep(0.0, 1.0, tau, 0.0, 10.0), ErrorChannel::kX, opt);
  ASSERT_TRUE(small);
  EXPECT_NEAR(*small, tau * std::log(20.0), 1e-5);
}

TEST(StepSettlingTime, NeverSettlesOrSettledFromTheStart) {
  const MetricOptions opt;
  const SimLog ringing = MakeLog(10.0, 1000.0, [](double t, SimLog& l) {
    l.Set(LogColumn::kXRef, 5.0);
    l.Set(LogColumn::kX, 5.0 + 0.5 * std::cos(3.0 * t));
  });
  EXPECT_FALSE(ComputeStepSettlingTime(ringing, ErrorChannel::kX, opt));
  const SimLog still = MakeLog(10.0, 1000.0, [](double, SimLog& l) {
    l.Set(LogColumn::kXRef, 5.0);
    l.Set(LogColumn::kX, 5.01);
  });
  EXPECT_DOUBLE_EQ(*ComputeStepSettlingTime(still, ErrorChannel::kX, opt), 0.0);
}

TEST(StepSettlingTime, YawStepAcrossPiTakesTheShortWay) {
  const MetricOptions opt;
  const double tau = 0.5, start = 3.0, target = -3.0;
  const double delta = WrapAngle(target - start);  // +0.283 rad across +pi
  const SimLog log = MakeLog(10.0, 1000.0, [&](double t, SimLog& l) {
    l.Set(LogColumn::kPsiRef, target);
    l.Set(LogColumn::kPsi, WrapAngle(start + delta * (1.0 - std::exp(-t / tau))));
  });
  const auto ts = ComputeStepSettlingTime(log, ErrorChannel::kPsi, opt);
  ASSERT_TRUE(ts);
  EXPECT_NEAR(*ts, tau * std::log(std::abs(delta) / opt.settle_floor_m), 1e-5);
}

TEST(TrackingSettlingTime, SmoothedExponentialErrorClosedForm) {
  const MetricOptions opt;  // 0.5-s smoothing, 2% band
  const double e0 = 5.0, tau = 1.0, w = 0.5 * opt.settle_smoothing_s;
  const SimLog log = MakeLog(12.0, 1000.0, [&](double t, SimLog& l) {
    l.Set(LogColumn::kXRef, e0 * std::exp(-t / tau));
    if (t > 8.0) l.Set(LogColumn::kY, 1.0);  // a disturbance after t_d = 8 s
  });
  // The centred average of e^{-t/tau} over +-w is e^{-t/tau} sinh(w/tau)/(w/tau).
  const double expected = tau * (std::log(50.0) + std::log(std::sinh(w / tau) / (w / tau)));
  const auto ts = ComputeTrackingSettlingTime(log, opt, {0.0, 8.0});
  ASSERT_TRUE(ts);
  EXPECT_NEAR(*ts, expected, 1e-5);
  EXPECT_FALSE(ComputeTrackingSettlingTime(log, opt));  // the disturbance never settles
}

SimLog SecondOrderLog(double x0, double target, double zeta, double wn) {
  return MakeLog(10.0, 1000.0, [=](double t, SimLog& l) {
    l.Set(LogColumn::kXRef, target);
    l.Set(LogColumn::kX, x0 + (target - x0) * SecondOrderStep(t, zeta, wn));
  });
}

TEST(StepOvershoot, SecondOrderStepClosedForm) {
  const MetricOptions opt;
  for (const double zeta : {0.2, 0.5, 0.7}) {
    const auto up =
        ComputeStepOvershoot(SecondOrderLog(0.0, 1.0, zeta, 3.0), ErrorChannel::kX, opt);
    ASSERT_TRUE(up);
    EXPECT_NEAR(*up, OvershootPct(zeta), 1e-3) << zeta;
    const auto down =
        ComputeStepOvershoot(SecondOrderLog(3.0, 1.0, zeta, 3.0), ErrorChannel::kX, opt);
    ASSERT_TRUE(down);
    EXPECT_NEAR(*down, OvershootPct(zeta), 1e-3) << zeta;
  }
  EXPECT_DOUBLE_EQ(
      *ComputeStepOvershoot(FirstOrderStep(0.0, 1.0, 0.5, 0.0, 10.0), ErrorChannel::kX, opt), 0.0);
  // A step below overshoot_min_initial_error_m is undefined (y has no step at all).
  EXPECT_FALSE(ComputeStepOvershoot(SecondOrderLog(0.0, 0.05, 0.5, 3.0), ErrorChannel::kX, opt));
  EXPECT_FALSE(ComputeStepOvershoot(SecondOrderLog(0.0, 1.0, 0.5, 3.0), ErrorChannel::kY, opt));
}

TEST(TrackingOvershoot, AfterTheFirstZeroCrossing) {
  const MetricOptions opt;
  const double zeta = 0.4;
  const auto os =
      ComputeTrackingOvershoot(SecondOrderLog(0.0, 1.0, zeta, 3.0), ErrorChannel::kX, opt);
  ASSERT_TRUE(os);
  EXPECT_NEAR(*os, OvershootPct(zeta), 1e-3);
  const auto from_above =
      ComputeTrackingOvershoot(SecondOrderLog(2.5, 1.0, zeta, 3.0), ErrorChannel::kX, opt);
  ASSERT_TRUE(from_above);
  EXPECT_NEAR(*from_above, OvershootPct(zeta), 1e-3);
  // Never crosses zero: no overshoot.
  EXPECT_DOUBLE_EQ(
      *ComputeTrackingOvershoot(FirstOrderStep(0.0, 1.0, 0.5, 0.0, 10.0), ErrorChannel::kX, opt),
      0.0);
  // |e(0)| = 0.05 m < 0.1 m: the channel does not count.
  EXPECT_FALSE(
      ComputeTrackingOvershoot(SecondOrderLog(0.0, 0.05, zeta, 3.0), ErrorChannel::kX, opt));
}

}  // namespace
}  // namespace rotorlab
