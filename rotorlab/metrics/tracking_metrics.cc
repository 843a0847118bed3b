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

namespace {

// One signal's M1 sums, fed row by row: TrapezoidIntegral of e^2, |e| and (t - t_a)|e| and the
// running max, as ComputeErrorStats defines them.
class ErrorStatsSum {
 public:
  explicit ErrorStatsSum(double t_first) : t_first_(t_first) {}
  void Add(double t, double e) {
    const double abs = std::abs(e);
    ise_.Add(t, e * e);
    iae_.Add(t, abs);
    itae_.Add(t, (t - t_first_) * abs);
    max_abs_ = std::max(max_abs_, abs);
  }
  ErrorStats Finish(double duration) const {
    ErrorStats s;
    s.max_abs = max_abs_;
    s.ise = ise_.integral();
    s.iae = iae_.integral();
    s.itae = itae_.integral();
    s.rmse = std::sqrt(s.ise / duration);
    return s;
  }

 private:
  double t_first_;
  TrapezoidSum ise_, iae_, itae_;
  double max_abs_ = 0.0;
};

}  // namespace

std::optional<ErrorStats> ComputeErrorStats(const SimLog& log, ErrorSignal signal,
                                            TimeWindow window) {
  const auto rows = SpanningRows(log, window);
  if (!rows) return std::nullopt;
  const auto t = log.column(LogColumn::kT);
  const TrackingErrors errors(log);
  ErrorStatsSum sum(t[rows->first]);
  for (std::size_t k = rows->first; k <= rows->last; ++k) sum.Add(t[k], errors.Signal(k, signal));
  return sum.Finish(t[rows->last] - t[rows->first]);
}

std::array<std::optional<ErrorStats>, kErrorSignalCount> ComputeAllErrorStats(const SimLog& log,
                                                                              TimeWindow window) {
  std::array<std::optional<ErrorStats>, kErrorSignalCount> out;
  const auto rows = SpanningRows(log, window);
  if (!rows) return out;
  const auto t = log.column(LogColumn::kT);
  const TrackingErrors errors(log);
  const double t_first = t[rows->first];
  ErrorStatsSum x(t_first), y(t_first), z(t_first), psi(t_first), norm(t_first);
  for (std::size_t k = rows->first; k <= rows->last; ++k) {
    // PositionNorm's expression on the channel errors already at hand.
    const double ex = errors.Channel(k, ErrorChannel::kX);
    const double ey = errors.Channel(k, ErrorChannel::kY);
    const double ez = errors.Channel(k, ErrorChannel::kZ);
    x.Add(t[k], ex);
    y.Add(t[k], ey);
    z.Add(t[k], ez);
    psi.Add(t[k], errors.Channel(k, ErrorChannel::kPsi));
    norm.Add(t[k], std::sqrt(ex * ex + ey * ey + ez * ez));
  }
  const double duration = t[rows->last] - t_first;
  out[static_cast<int>(ErrorSignal::kX)] = x.Finish(duration);
  out[static_cast<int>(ErrorSignal::kY)] = y.Finish(duration);
  out[static_cast<int>(ErrorSignal::kZ)] = z.Finish(duration);
  out[static_cast<int>(ErrorSignal::kPsi)] = psi.Finish(duration);
  out[static_cast<int>(ErrorSignal::kPositionNorm)] = norm.Finish(duration);
  return out;
}

std::optional<SteadyStateError> ComputeSteadyStateError(const SimLog& log,
                                                        const MetricOptions& options,
                                                        std::optional<double> reference_length_m) {
  if (log.rows() < 2) return std::nullopt;
  const double t_end = log.column(LogColumn::kT).back();
  const auto rows = SpanningRows(log, {t_end - options.steady_state_window_s, t_end});
  if (!rows) return std::nullopt;
  const auto t = log.column(LogColumn::kT);
  const TrackingErrors errors(log);
  TrapezoidSum sq, bias_x, bias_y, bias_z, bias_psi;
  for (std::size_t k = rows->first; k <= rows->last; ++k) {
    const double norm = errors.PositionNorm(k);
    sq.Add(t[k], norm * norm);
    bias_x.Add(t[k], errors.Channel(k, ErrorChannel::kX));
    bias_y.Add(t[k], errors.Channel(k, ErrorChannel::kY));
    bias_z.Add(t[k], errors.Channel(k, ErrorChannel::kZ));
    bias_psi.Add(t[k], errors.Channel(k, ErrorChannel::kPsi));
  }

  SteadyStateError out;
  out.window = {t[rows->first], t[rows->last]};
  out.rms_m = std::sqrt(*sq.TimeAverage());
  if (reference_length_m && *reference_length_m > 0.0) {
    out.pct = 100.0 * out.rms_m / *reference_length_m;
  }
  out.bias_x_m = *bias_x.TimeAverage();
  out.bias_y_m = *bias_y.TimeAverage();
  out.bias_z_m = *bias_z.TimeAverage();
  out.bias_psi_rad = *bias_psi.TimeAverage();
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
  const auto settled = SettleTimeOf(
      t, [&](std::size_t k) { return std::abs(FromTarget(y[k], g.target, channel)); }, band);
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
  const std::size_t half_width = HalfWindowSamples(options.settle_smoothing_s, dt);
  const double band = std::max(options.settle_band_fraction * norm.front(), options.settle_floor_m);
  // CentredMovingAverage(t, norm, half_width), evaluated only where SettleTime reads it.
  const std::size_t n = t.size();
  if (n < 3 || half_width == 0) {
    const auto settled = SettleTime(t, norm, band);
    if (!settled) return std::nullopt;
    return *settled - t.front();
  }
  const std::vector<double> c = CumulativeTrapezoid(t, norm);
  const auto smooth = [&](std::size_t k) {
    if (k == 0 || k + 1 >= n) return norm[k];
    const std::size_t h = std::min({half_width, k, n - 1 - k});
    const double span = t[k + h] - t[k - h];
    return span > 0.0 ? (c[k + h] - c[k - h]) / span : norm[k];
  };
  const auto settled = SettleTimeOf(t, smooth, band);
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
  const TrackingErrors errors(log);
  const double e0 = errors.Channel(rows->first, channel);
  if (!(std::abs(e0) >= options.overshoot_min_initial_error_m)) return std::nullopt;
  const double sign = Sign(e0);
  double peak = 0.0;
  bool crossed = false;
  for (std::size_t k = rows->first; k <= rows->last; ++k) {
    const double v = errors.Channel(k, channel);
    crossed = crossed || sign * v <= 0.0;
    if (crossed) peak = std::max(peak, -sign * v);
  }
  return 100.0 * peak / std::abs(e0);
}

}  // namespace rotorlab
