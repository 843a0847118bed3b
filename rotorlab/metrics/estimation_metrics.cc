#include "rotorlab/metrics/estimation_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rotorlab/metrics/signal_ops.h"

namespace rotorlab {
namespace {

constexpr std::array<LogColumn, 3> kTruePosition = {LogColumn::kX, LogColumn::kY, LogColumn::kZ};
constexpr std::array<LogColumn, 3> kEstimatedPosition = {LogColumn::kXHat, LogColumn::kYHat,
                                                         LogColumn::kZHat};
constexpr std::array<LogColumn, 3> kTrueVelocity = {LogColumn::kVx, LogColumn::kVy, LogColumn::kVz};
constexpr std::array<LogColumn, 3> kEstimatedVelocity = {LogColumn::kVxHat, LogColumn::kVyHat,
                                                         LogColumn::kVzHat};

// RMS of estimate - truth over the rows where the estimate is finite.
std::optional<double> RmsWhereFinite(const SimLog& log, LogColumn estimate, LogColumn truth,
                                     RowRange rows) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t row = rows.first; row <= rows.last; ++row) {
    const double e = log.at(row, estimate);
    if (!std::isfinite(e)) continue;
    const double d = e - log.at(row, truth);
    sum += d * d;
    ++count;
  }
  if (count == 0) return std::nullopt;
  return std::sqrt(sum / static_cast<double>(count));
}

}  // namespace

std::optional<PositionDelay> EstimatePositionDelay(const SimLog& log, Axis axis,
                                                   const MetricOptions& options,
                                                   TimeWindow window) {
  if (!(options.pe_delay_step_s > 0.0) || !(options.pe_delay_max_s >= 0.0) ||
      !(options.pe_delay_max_s / options.pe_delay_step_s <= 1e6)) {
    return std::nullopt;
  }
  const auto dt = SampleInterval(log);
  const auto rows = ResolveWindow(log, window);
  if (!dt || !rows) return std::nullopt;
  const auto t = log.column(LogColumn::kT);
  const auto truth = log.column(kTruePosition[static_cast<int>(axis)]);
  const auto estimate = log.column(kEstimatedPosition[static_cast<int>(axis)]);

  std::vector<std::size_t> scored;
  for (std::size_t k = rows->first; k <= rows->last; ++k) {
    if (std::isfinite(estimate[k]) && t[k] - options.pe_delay_max_s >= t.front() - kTimeTolerance) {
      scored.push_back(k);
    }
  }
  if (scored.empty()) return std::nullopt;

  const auto lags =
      static_cast<std::size_t>(std::floor(options.pe_delay_max_s / options.pe_delay_step_s + 1e-9));
  std::optional<PositionDelay> best;
  for (std::size_t j = 0; j <= lags; ++j) {
    const double tau = static_cast<double>(j) * options.pe_delay_step_s;
    // p(t_k - tau) = p at fractional row k - shift; an almost-integral shift is snapped so that a
    // lag of whole samples compares samples exactly.
    const double shift = tau / *dt;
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
      const std::size_t i = std::min(k, back);  // k >= shift holds for scored rows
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

PositionEstimateRms ComputePositionEstimateRms(const SimLog& log, TimeWindow window) {
  PositionEstimateRms out;
  const auto rows = ResolveWindow(log, window);
  if (!rows) return out;
  for (std::size_t a = 0; a < 3; ++a) {
    out.position_m[a] = RmsWhereFinite(log, kEstimatedPosition[a], kTruePosition[a], *rows);
    out.velocity_mps[a] = RmsWhereFinite(log, kEstimatedVelocity[a], kTrueVelocity[a], *rows);
  }
  return out;
}

std::optional<double> MeasureDisturbanceStep(const SimLog& log, DisturbanceChannel channel,
                                             double onset_s, const MetricOptions& options) {
  if (log.rows() == 0) return std::nullopt;
  const auto t = log.column(LogColumn::kT);
  const auto d = log.column(DisturbanceColumn(channel));
  const auto onset = std::lower_bound(t.begin(), t.end(), onset_s - kTimeTolerance);
  if (onset == t.begin() || onset == t.end()) return std::nullopt;
  const double before = d[static_cast<std::size_t>(onset - t.begin()) - 1];
  const auto after_rows =
      ResolveWindow(log, {std::max(onset_s, t.back() - options.do_step_average_s), t.back()});
  if (!after_rows) return std::nullopt;
  const auto after_mean =
      TimeAverage(Slice(t, *after_rows), Slice(d, *after_rows)).value_or(d[after_rows->last]);
  // A difference at the rounding level of the two levels is no step.
  const double step = after_mean - before;
  return std::abs(step) <= 1e-9 * (std::abs(after_mean) + std::abs(before)) ? 0.0 : step;
}

std::optional<double> ComputeObserverDelay(const SimLog& log, DisturbanceChannel channel,
                                           double onset_s, const MetricOptions& options,
                                           std::optional<double> step_size) {
  if (!std::isfinite(onset_s)) return std::nullopt;
  const auto delta = step_size ? step_size : MeasureDisturbanceStep(log, channel, onset_s, options);
  if (!delta || !std::isfinite(*delta) || *delta == 0.0) return std::nullopt;
  const double band = options.do_delay_tolerance * std::abs(*delta);
  const auto t = log.column(LogColumn::kT);
  const auto d = log.column(DisturbanceColumn(channel));
  const auto dhat = log.column(DisturbanceEstimateColumn(channel));
  const auto first = static_cast<std::size_t>(
      std::lower_bound(t.begin(), t.end(), onset_s - kTimeTolerance) - t.begin());
  std::optional<double> run_start;
  for (std::size_t k = first; k < t.size(); ++k) {
    const double err = std::abs(dhat[k] - d[k]);
    if (!(err <= band)) {
      run_start.reset();
      continue;
    }
    if (!run_start) {
      run_start = t[k];
      // Row k-1 (at or after the onset) was outside the band: interpolate the entry.
      if (k > first) {
        const double prev = std::abs(dhat[k - 1] - d[k - 1]);
        const double frac = prev > err ? (prev - band) / (prev - err) : 1.0;
        run_start = t[k - 1] + frac * (t[k] - t[k - 1]);
      }
    }
    if (t[k] - *run_start >= options.do_delay_hold_s - kTimeTolerance) {
      return std::max(0.0, *run_start - onset_s);
    }
  }
  return std::nullopt;
}

std::optional<double> ComputeObserverRms(const SimLog& log, DisturbanceChannel channel,
                                         TimeWindow window) {
  const auto rows = ResolveWindow(log, window);
  if (!rows) return std::nullopt;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
  const auto d = Slice(log.column(DisturbanceColumn(channel)), *rows);
  const auto dhat = Slice(log.column(DisturbanceEstimateColumn(channel)), *rows);
  std::vector<double> sq(t.size());
  for (std::size_t k = 0; k < sq.size(); ++k) sq[k] = (dhat[k] - d[k]) * (dhat[k] - d[k]);
  const auto mean = TimeAverage(t, sq);
  if (!mean) return std::nullopt;
  return std::sqrt(*mean);
}

}  // namespace rotorlab
