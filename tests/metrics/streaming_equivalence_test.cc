// Issue 8: the metrics are computed in one streaming pass per signal, without an array per metric.
// These tests hold each one to its array definition (the form the metrics had before, written here
// with the public array building blocks of signal_ops.h), bit for bit, on a noisy synthetic log
// with a yaw that wraps, an estimate that starts late and drops out, rotor and input ripple and a
// reference acceleration.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "metrics_test_util.h"
#include "rotorlab/core/rng.h"
#include "rotorlab/core/rotation.h"
#include "rotorlab/core/types.h"
#include "rotorlab/metrics/control_metrics.h"
#include "rotorlab/metrics/estimation_metrics.h"
#include "rotorlab/metrics/signal_ops.h"
#include "rotorlab/metrics/tracking_metrics.h"

namespace rotorlab {
namespace {

using testing::MakeLog;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr ErrorSignal kSignals[] = {ErrorSignal::kX, ErrorSignal::kY, ErrorSignal::kZ,
                                    ErrorSignal::kPsi, ErrorSignal::kPositionNorm};
constexpr ErrorChannel kChannels[] = {ErrorChannel::kX, ErrorChannel::kY, ErrorChannel::kZ,
                                      ErrorChannel::kPsi};
constexpr LogColumn kRotors[] = {LogColumn::kOmega1, LogColumn::kOmega2, LogColumn::kOmega3,
                                 LogColumn::kOmega4};
constexpr LogColumn kInputs[] = {LogColumn::kU1, LogColumn::kU2, LogColumn::kU3, LogColumn::kU4};

// 12 s at 1 kHz: a decaying, noisy tracking error; yaw near pi so that its error wraps; x_hat NaN
// before 0.3 s and during [5, 5.2) s; rotor speeds and inputs with a 50-Hz ripple and noise.
SimLog NoisyLog() {
  Rng rng(7);
  return MakeLog(12.0, 1000.0, [&](double t, SimLog& l) {
    const double decay = std::exp(-0.8 * t);
    l.Set(LogColumn::kXRef, 2.0 * std::cos(0.5 * t));
    l.Set(LogColumn::kYRef, 2.0 * std::sin(0.5 * t));
    l.Set(LogColumn::kZRef, 1.0 + 0.1 * t);
    l.Set(LogColumn::kPsiRef, kPi - 0.01);
    l.Set(LogColumn::kX, 2.0 * std::cos(0.5 * t) - 0.6 * decay + 0.01 * rng.Gaussian());
    l.Set(LogColumn::kY, 2.0 * std::sin(0.5 * t) + 0.3 * decay + 0.01 * rng.Gaussian());
    l.Set(LogColumn::kZ, 1.0 + 0.1 * t - 0.4 * decay + 0.01 * rng.Gaussian());
    l.Set(LogColumn::kPsi, WrapAngle(kPi - 0.01 + 0.05 * std::sin(3.0 * t)));
    l.Set(LogColumn::kAxRef, -0.5 * std::cos(0.5 * t));
    l.Set(LogColumn::kAyRef, -0.5 * std::sin(0.5 * t));
    l.Set(LogColumn::kPhi, 0.2 * std::sin(1.3 * t) + 0.01 * rng.Gaussian());
    l.Set(LogColumn::kTheta, -0.15 * std::cos(0.7 * t) + 0.01 * rng.Gaussian());
    const bool fix = t >= 0.3 && !(t >= 5.0 && t < 5.2);
    l.Set(LogColumn::kXHat, fix ? 2.0 * std::cos(0.5 * (t - 0.13)) + 0.02 * rng.Gaussian() : kNan);
    for (int i = 0; i < 4; ++i) {
      l.Set(kRotors[i], 400.0 + 20.0 * std::sin(2.0 * kPi * 50.0 * t + i) + rng.Gaussian());
      l.Set(kInputs[i],
            (i == 0 ? 9.81 : 0.1) + 0.05 * std::sin(2.0 * kPi * 50.0 * t) + 0.01 * rng.Gaussian());
    }
    l.Set(LogColumn::kDz, t < 6.0 ? 0.0 : -1.5);
    l.Set(LogColumn::kDhatZ, t < 6.0 ? 0.02 * rng.Gaussian() : -1.5 * (1.0 - std::exp(-(t - 6.0))));
  });
}

std::span<const double> Times(const SimLog& log, RowRange rows) {
  return Slice(log.column(LogColumn::kT), rows);
}

// ---- The array definitions ----

std::optional<ErrorStats> ErrorStatsByDefinition(const SimLog& log, ErrorSignal signal,
                                                 TimeWindow window) {
  const auto rows = ResolveWindow(log, window);
  if (!rows || rows->size() < 2) return std::nullopt;
  const auto t = Times(log, *rows);
  const std::vector<double> e = ErrorSeries(log, signal, *rows);
  std::vector<double> sq(e.size()), abs(e.size()), tabs(e.size());
  ErrorStats s;
  for (std::size_t k = 0; k < e.size(); ++k) {
    sq[k] = e[k] * e[k];
    abs[k] = std::abs(e[k]);
    tabs[k] = (t[k] - t.front()) * abs[k];
    s.max_abs = std::max(s.max_abs, abs[k]);
  }
  s.ise = TrapezoidIntegral(t, sq);
  s.iae = TrapezoidIntegral(t, abs);
  s.itae = TrapezoidIntegral(t, tabs);
  s.rmse = std::sqrt(s.ise / (t.back() - t.front()));
  return s;
}

void ExpectSameStats(const std::optional<ErrorStats>& a, const std::optional<ErrorStats>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_EQ(a->ise, b->ise);
  EXPECT_EQ(a->iae, b->iae);
  EXPECT_EQ(a->itae, b->itae);
  EXPECT_EQ(a->rmse, b->rmse);
  EXPECT_EQ(a->max_abs, b->max_abs);
}

// Mean of the moving average and of the squared residual over the evaluation rows.
std::array<double, 2> RippleByDefinition(std::span<const double> t, std::span<const double> f,
                                         std::size_t h) {
  const std::vector<double> c = CumulativeTrapezoid(t, f);
  const std::size_t m = t.size() - 2 * h;
  std::vector<double> mean(m), sq(m);
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t k = j + h;
    mean[j] = (c[k + h] - c[k - h]) / (t[k + h] - t[k - h]);
    const double r = f[k] - mean[j];
    sq[j] = r * r;
  }
  const auto te = t.subspan(h, m);
  return {*TimeAverage(te, mean), *TimeAverage(te, sq)};
}

// ---- Tests ----

TEST(StreamingMetrics, TrapezoidSumIsTheArrayIntegralAndAverage) {
  Rng rng(3);
  std::vector<double> t, f;
  TrapezoidSum sum;
  EXPECT_FALSE(sum.TimeAverage());
  for (int k = 0; k < 1000; ++k) {
    t.push_back(k * 1e-3 + 1e-4 * rng.Uniform());
    f.push_back(rng.Gaussian());
    sum.Add(t.back(), f.back());
    ASSERT_EQ(sum.integral(), TrapezoidIntegral(t, f));
    ASSERT_EQ(sum.TimeAverage(), TimeAverage(t, f));
  }
}

TEST(StreamingMetrics, SettleTimeOfIsSettleTime) {
  Rng rng(5);
  std::vector<double> t, s;
  for (int k = 0; k < 400; ++k) {
    t.push_back(0.01 * k);
    s.push_back(std::exp(-0.02 * k) + 0.05 * rng.Gaussian());
  }
  for (double threshold : {-1.0, 0.05, 0.1, 0.3, 2.0}) {
    EXPECT_EQ(SettleTimeOf(
                  std::span<const double>(t), [&](std::size_t k) { return s[k]; }, threshold),
              SettleTime(t, s, threshold))
        << threshold;
  }
}

TEST(StreamingMetrics, ErrorStatsOfEverySignalMatchTheDefinitionInOnePass) {
  const SimLog log = NoisyLog();
  for (const TimeWindow window : {TimeWindow{}, TimeWindow{2.5, 7.25}, TimeWindow{3.0, 3.0}}) {
    const auto all = ComputeAllErrorStats(log, window);
    for (const ErrorSignal signal : kSignals) {
      const auto expected = ErrorStatsByDefinition(log, signal, window);
      ExpectSameStats(ComputeErrorStats(log, signal, window), expected);
      ExpectSameStats(all[static_cast<std::size_t>(signal)], expected);
    }
  }
}

TEST(StreamingMetrics, SteadyStateSettlingAndOvershootMatchTheDefinition) {
  const SimLog log = NoisyLog();
  MetricOptions options;
  options.settle_floor_m = 0.05;
  const auto sse = ComputeSteadyStateError(log, options, 2.0);
  ASSERT_TRUE(sse);
  const auto rows = ResolveWindow(log, {12.0 - options.steady_state_window_s, 12.0});
  ASSERT_TRUE(rows);
  const auto t = Times(log, *rows);
  std::vector<double> sq = ErrorSeries(log, ErrorSignal::kPositionNorm, *rows);
  for (double& v : sq) v *= v;
  EXPECT_EQ(sse->rms_m, std::sqrt(*TimeAverage(t, sq)));
  EXPECT_EQ(sse->bias_x_m, *TimeAverage(t, ErrorSeries(log, ErrorSignal::kX, *rows)));
  EXPECT_EQ(sse->bias_z_m, *TimeAverage(t, ErrorSeries(log, ErrorSignal::kZ, *rows)));
  EXPECT_EQ(sse->bias_psi_rad, *TimeAverage(t, ErrorSeries(log, ErrorSignal::kPsi, *rows)));

  // Tracking settling: the settle search on the centred moving average of ||e_p||.
  const TimeWindow transient{0.0, 8.0};
  const auto tr = *ResolveWindow(log, transient);
  const auto tt = Times(log, tr);
  const std::vector<double> norm = ErrorSeries(log, ErrorSignal::kPositionNorm, tr);
  const std::vector<double> smooth = CentredMovingAverage(
      tt, norm,
      HalfWindowSamples(options.settle_smoothing_s, (tt.back() - tt.front()) / (tt.size() - 1)));
  const double band = std::max(options.settle_band_fraction * norm.front(), options.settle_floor_m);
  const auto settled = SettleTime(tt, smooth, band);
  ASSERT_TRUE(settled);
  EXPECT_EQ(ComputeTrackingSettlingTime(log, options, transient), *settled - tt.front());

  // Step settling of z towards its final reference, and the tracking overshoot of every channel.
  const auto z = Slice(log.column(LogColumn::kZ), tr);
  const double target = log.at(tr.last, LogColumn::kZRef);
  const double delta = target - z.front();
  std::vector<double> dist(z.size());
  for (std::size_t k = 0; k < z.size(); ++k) dist[k] = std::abs(z[k] - target);
  const auto step = SettleTime(
      tt, dist, std::max(options.settle_band_fraction * std::abs(delta), options.settle_floor_m));
  EXPECT_EQ(ComputeStepSettlingTime(log, ErrorChannel::kZ, options, transient),
            step ? std::optional<double>(*step - tt.front()) : std::nullopt);
  options.overshoot_min_initial_error_m = 1e-3;  // x, y, z start off the reference; psi on it
  for (const ErrorChannel c : kChannels) {
    const std::vector<double> e =
        ErrorSeries(log, static_cast<ErrorSignal>(static_cast<int>(c)), tr);
    const double sign = e.front() > 0.0 ? 1.0 : -1.0;
    double peak = 0.0;
    bool crossed = false;
    for (double v : e) {
      crossed = crossed || sign * v <= 0.0;
      if (crossed) peak = std::max(peak, -sign * v);
    }
    const bool defined = std::abs(e.front()) >= options.overshoot_min_initial_error_m;
    EXPECT_EQ(ComputeTrackingOvershoot(log, c, options, transient),
              defined ? std::optional<double>(100.0 * peak / std::abs(e.front())) : std::nullopt);
  }
}

TEST(StreamingMetrics, ChatteringRippleEnergyAndTiltMatchTheDefinition) {
  const SimLog log = NoisyLog();
  const MetricOptions options;
  const auto rows = *ResolveWindow(log, {});
  const auto t = Times(log, rows);
  const std::size_t h = HalfWindowSamples(options.chattering_window_s, *SampleInterval(log));

  double mean = 0.0, mean_sq = 0.0;
  for (const LogColumn c : kRotors) {
    const auto r = RippleByDefinition(t, log.column(c), h);
    mean += 0.25 * r[0];
    mean_sq += 0.25 * r[1];
  }
  EXPECT_EQ(ComputeChattering(log, options), 100.0 * std::sqrt(mean_sq) / mean);

  const std::array<double, 4> scales = {9.81, 9.81, 9.81, 0.2};
  const PerInput ripple = ComputeInputRipple(log, scales, options);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(ripple[j],
              100.0 * std::sqrt(RippleByDefinition(t, log.column(kInputs[j]), h)[1]) / scales[j]);
  }

  const AirframeConstants airframe{1.2, 9.81, 1.4e-5, 2.1e-7};
  std::vector<double> power(t.size()), ref_power(t.size()), input_sq(t.size(), 0.0);
  double tilt = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    double p = 0.0;
    for (const LogColumn c : kRotors) {
      const double w = std::abs(log.at(k, c));
      p += w * w * w;
    }
    power[k] = airframe.drag_coeff * p;
    const Vec3 a(log.at(k, LogColumn::kAxRef), log.at(k, LogColumn::kAyRef),
                 log.at(k, LogColumn::kAzRef) + airframe.gravity_mps2);
    ref_power[k] = 4.0 * airframe.drag_coeff *
                   std::pow(airframe.mass_kg * a.norm() / (4.0 * airframe.thrust_coeff), 1.5);
    for (const LogColumn c : kInputs) input_sq[k] += log.at(k, c) * log.at(k, c);
    tilt = std::max(tilt,
                    TiltAngle(Vec3(log.at(k, LogColumn::kPhi), log.at(k, LogColumn::kTheta), 0.0)));
  }
  const auto energy = ComputeControlEnergy(log, airframe);
  ASSERT_TRUE(energy);
  EXPECT_EQ(energy->energy_J, TrapezoidIntegral(t, power));
  EXPECT_EQ(energy->reference_energy_J, TrapezoidIntegral(t, ref_power));
  EXPECT_EQ(ComputeInputSquareIntegral(log), TrapezoidIntegral(t, input_sq));
  EXPECT_EQ(ComputeMaxTilt(log), tilt);
}

// The definition of the PE lag search: every lag scored on the same rows, in row order.
std::optional<PositionDelay> PositionDelayByDefinition(const SimLog& log,
                                                       const MetricOptions& options) {
  const double dt = *SampleInterval(log);
  const auto t = log.column(LogColumn::kT);
  const auto truth = log.column(LogColumn::kX);
  const auto estimate = log.column(LogColumn::kXHat);
  std::vector<std::size_t> scored;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (std::isfinite(estimate[k]) && t[k] - options.pe_delay_max_s >= t.front() - kTimeTolerance) {
      scored.push_back(k);
    }
  }
  const auto lags =
      static_cast<std::size_t>(std::floor(options.pe_delay_max_s / options.pe_delay_step_s + 1e-9));
  std::optional<PositionDelay> best;
  for (std::size_t j = 0; j <= lags; ++j) {
    const double tau = static_cast<double>(j) * options.pe_delay_step_s;
    const double shift = tau / dt;
    double whole = std::floor(shift);
    double frac = shift - whole;
    if (frac > 1.0 - 1e-6) {
      whole += 1.0;
      frac = 0.0;
    } else if (frac < 1e-6) {
      frac = 0.0;
    }
    const auto back = static_cast<std::size_t>(whole);
    double sum = 0.0;
    for (std::size_t k : scored) {
      const std::size_t i = std::min(k, back);
      double delayed = truth[k - i];
      if (frac > 0.0 && k - i >= 1) delayed += frac * (truth[k - i - 1] - truth[k - i]);
      const double d = estimate[k] - delayed;
      sum += d * d;
    }
    const double rms = std::sqrt(sum / static_cast<double>(scored.size()));
    if (!best || rms < best->rms_m) best = PositionDelay{tau, rms};
  }
  return best;
}

TEST(StreamingMetrics, PositionDelayAndObserverRmsMatchTheDefinition) {
  const SimLog log = NoisyLog();
  MetricOptions options;
  // Whole-sample lags (10 ms at 1 kHz), lags of 1.5 samples (interpolated, every other one
  // fractional) and a search range that reaches before the first fix.
  for (const auto& [step, max] : {std::pair{0.01, 1.0}, std::pair{0.0015, 0.2},
                                  std::pair{0.001, 0.0}, std::pair{0.003, 0.5}}) {
    options.pe_delay_step_s = step;
    options.pe_delay_max_s = max;
    const auto got = EstimatePositionDelay(log, Axis::kX, options);
    const auto want = PositionDelayByDefinition(log, options);
    ASSERT_TRUE(got && want) << step;
    EXPECT_EQ(got->delay_s, want->delay_s) << step;
    EXPECT_EQ(got->rms_m, want->rms_m) << step;
  }

  const auto rows = *ResolveWindow(log, {});
  const auto t = Times(log, rows);
  std::vector<double> sq(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double d = log.at(k, LogColumn::kDhatZ) - log.at(k, LogColumn::kDz);
    sq[k] = d * d;
  }
  EXPECT_EQ(ComputeObserverRms(log, DisturbanceChannel::kZ), std::sqrt(*TimeAverage(t, sq)));
}

}  // namespace
}  // namespace rotorlab
