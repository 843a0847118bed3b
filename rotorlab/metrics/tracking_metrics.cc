#include "rotorlab/metrics/tracking_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rotorlab/core/rotation.h"
#include "rotorlab/metrics/signal_ops.h"

namespace rotorlab {
namespace {

// Rows of the window when they span time (at least two rows, t_last > t_first).
std::optional<RowRange> SpanningRows(const SimLog& log, TimeWindow window) {
  const auto rows = ResolveWindow(log, window);
  if (!rows || rows->size() < 2) return std::nullopt;
  const auto t = log.column(LogColumn::kT);
  if (!(t[rows->last] > t[rows->first])) return std::nullopt;
  return rows;
}

// Signed distance of the actual value from the final target, y_c - y_f (yaw wrapped).
double FromTarget(double y, double target, ErrorChannel channel) {
  const double d = y - target;
  return channel == ErrorChannel::kPsi ? WrapAngle(d) : d;
}

struct StepGeometry {
  double target = 0.0;  // y_f
  double delta = 0.0;   // y_f - y_c(t_a)
};

StepGeometry StepOf(const SimLog& log, ErrorChannel channel, RowRange rows) {
  StepGeometry g;
  g.target = log.at(rows.last, ReferenceColumn(channel));
  g.delta = -FromTarget(log.at(rows.first, ActualColumn(channel)), g.target, channel);
  return g;
}

double Sign(double v) {
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

}  // namespace

std::optional<ErrorStats> ComputeErrorStats(const SimLog& log, ErrorSignal signal,
                                            TimeWindow window) {
  const auto rows = SpanningRows(log, window);
  if (!rows) return std::nullopt;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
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

std::optional<SteadyStateError> ComputeSteadyStateError(const SimLog& log,
                                                        const MetricOptions& options,
                                                        std::optional<double> reference_length_m) {
  if (log.rows() < 2) return std::nullopt;
  const double t_end = log.column(LogColumn::kT).back();
  const auto rows = SpanningRows(log, {t_end - options.steady_state_window_s, t_end});
  if (!rows) return std::nullopt;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
  const std::vector<double> norm = ErrorSeries(log, ErrorSignal::kPositionNorm, *rows);
  std::vector<double> sq(norm.size());
  for (std::size_t k = 0; k < norm.size(); ++k) sq[k] = norm[k] * norm[k];

  SteadyStateError out;
  out.window = {t.front(), t.back()};
  out.rms_m = std::sqrt(*TimeAverage(t, sq));
  if (reference_length_m && *reference_length_m > 0.0) {
    out.pct = 100.0 * out.rms_m / *reference_length_m;
  }
  const auto bias = [&](ErrorSignal signal) {
    return *TimeAverage(t, ErrorSeries(log, signal, *rows));
  };
  out.bias_x_m = bias(ErrorSignal::kX);
  out.bias_y_m = bias(ErrorSignal::kY);
  out.bias_z_m = bias(ErrorSignal::kZ);
  out.bias_psi_rad = bias(ErrorSignal::kPsi);
  return out;
}

std::optional<double> ComputeStepSettlingTime(const SimLog& log, ErrorChannel channel,
                                              const MetricOptions& options, TimeWindow window) {
  const auto rows = SpanningRows(log, window);
  if (!rows) return std::nullopt;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
  const auto y = Slice(log.column(ActualColumn(channel)), *rows);
  const StepGeometry g = StepOf(log, channel, *rows);
  const double band =
      std::max(options.settle_band_fraction * std::abs(g.delta), options.settle_floor_m);
  std::vector<double> dist(y.size());
  for (std::size_t k = 0; k < y.size(); ++k)
    dist[k] = std::abs(FromTarget(y[k], g.target, channel));
  const auto settled = SettleTime(t, dist, band);
  if (!settled) return std::nullopt;
  return *settled - t.front();
}

std::optional<double> ComputeTrackingSettlingTime(const SimLog& log, const MetricOptions& options,
                                                  TimeWindow window) {
  const auto rows = SpanningRows(log, window);
  if (!rows) return std::nullopt;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
  const std::vector<double> norm = ErrorSeries(log, ErrorSignal::kPositionNorm, *rows);
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  const std::vector<double> smooth =
      CentredMovingAverage(t, norm, HalfWindowSamples(options.settle_smoothing_s, dt));
  const double band = std::max(options.settle_band_fraction * norm.front(), options.settle_floor_m);
  const auto settled = SettleTime(t, smooth, band);
  if (!settled) return std::nullopt;
  return *settled - t.front();
}

std::optional<double> ComputeStepOvershoot(const SimLog& log, ErrorChannel channel,
                                           const MetricOptions& options, TimeWindow window) {
  const auto rows = SpanningRows(log, window);
  if (!rows) return std::nullopt;
  const StepGeometry g = StepOf(log, channel, *rows);
  if (!(std::abs(g.delta) >= options.overshoot_min_initial_error_m)) return std::nullopt;
  const auto y = Slice(log.column(ActualColumn(channel)), *rows);
  double peak = 0.0;
  for (double v : y) peak = std::max(peak, FromTarget(v, g.target, channel) * Sign(g.delta));
  return 100.0 * peak / std::abs(g.delta);
}

std::optional<double> ComputeTrackingOvershoot(const SimLog& log, ErrorChannel channel,
                                               const MetricOptions& options, TimeWindow window) {
  const auto rows = SpanningRows(log, window);
  if (!rows) return std::nullopt;
  const std::vector<double> e =
      ErrorSeries(log, static_cast<ErrorSignal>(static_cast<int>(channel)), *rows);
  const double e0 = e.front();
  if (!(std::abs(e0) >= options.overshoot_min_initial_error_m)) return std::nullopt;
  const double sign = Sign(e0);
  double peak = 0.0;
  bool crossed = false;
  for (double v : e) {
    crossed = crossed || sign * v <= 0.0;
    if (crossed) peak = std::max(peak, -sign * v);
  }
  return 100.0 * peak / std::abs(e0);
}

}  // namespace rotorlab
