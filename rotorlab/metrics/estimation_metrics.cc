#include "rotorlab/metrics/estimation_metrics.h"

#include <algorithm>
#include <cmath>
#include <span>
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
  const auto e_col = log.column(estimate), y_col = log.column(truth);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t row = rows.first; row <= rows.last; ++row) {
    const double e = e_col[row];
    if (!std::isfinite(e)) continue;
    const double d = e - y_col[row];
    sum += d * d;
    ++count;
  }
  if (count == 0) return std::nullopt;
  return std::sqrt(sum / static_cast<double>(count));
}

}  // namespace

namespace {

// Consecutive rows first..last, both inclusive.
struct RowSegment {
  std::size_t first;
  std::size_t last;
};

// One candidate lag: p(t_k - tau) = truth[k - back] + frac (truth[k - back - 1] - truth[k - back]).
struct Lag {
  double tau;
  std::size_t back;
  double frac;
};

// sum over the scored rows, in row order, of (estimate[k] - truth[k - min(k, back)])^2 for N
// whole-sample lags at once. Each lag keeps its own sum in the definition's order (so its bits),
// but the N independent sums share the loads and do not wait on each other.
template <int N>
void SumWholeLags(const double* estimate, const double* truth, std::span<const RowSegment> scored,
                  const Lag* lags, double* sums) {
  double s[N];
  std::size_t back[N];
  std::size_t max_back = 0;
  for (int n = 0; n < N; ++n) {
    s[n] = 0.0;
    back[n] = lags[n].back;
    max_back = std::max(max_back, back[n]);
  }
  for (const RowSegment& segment : scored) {
    std::size_t k = segment.first;
    for (; k <= segment.last && k < max_back; ++k) {
      const double e = estimate[k];
      for (int n = 0; n < N; ++n) {
        const double d = e - truth[k - std::min(k, back[n])];
        s[n] += d * d;
      }
    }
    for (; k <= segment.last; ++k) {
      const double e = estimate[k];
      for (int n = 0; n < N; ++n) {
        const double d = e - truth[k - back[n]];
        s[n] += d * d;
      }
    }
  }
  for (int n = 0; n < N; ++n) sums[n] = s[n];
}

// The same sum for any lag, interpolating between rows when the lag is not a whole number of
// samples.
double SumLag(const double* estimate, const double* truth, std::span<const RowSegment> scored,
              const Lag& lag) {
  double sum = 0.0;
  for (const RowSegment& segment : scored) {
    for (std::size_t k = segment.first; k <= segment.last; ++k) {
      const std::size_t i = std::min(k, lag.back);  // k >= shift holds for scored rows
      double delayed = truth[k - i];
      if (lag.frac > 0.0 && k - i >= 1) delayed += lag.frac * (truth[k - i - 1] - truth[k - i]);
      const double d = estimate[k] - delayed;
      sum += d * d;
    }
  }
  return sum;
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

  // The scored rows, as runs of consecutive rows (one run from the first fix on, usually).
  std::vector<RowSegment> scored;
  std::size_t scored_rows = 0;
  for (std::size_t k = rows->first; k <= rows->last; ++k) {
    if (std::isfinite(estimate[k]) && t[k] - options.pe_delay_max_s >= t.front() - kTimeTolerance) {
      if (!scored.empty() && scored.back().last + 1 == k) {
        scored.back().last = k;
      } else {
        scored.push_back({k, k});
      }
      ++scored_rows;
    }
  }
  if (scored.empty()) return std::nullopt;

  const auto lag_count = static_cast<std::size_t>(
                             std::floor(options.pe_delay_max_s / options.pe_delay_step_s + 1e-9)) +
                         1;
  std::vector<Lag> lags(lag_count);
  for (std::size_t j = 0; j < lag_count; ++j) {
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
    lags[j] = {tau, static_cast<std::size_t>(whole), frac};
  }

  // The squared-error sum of every lag: blocks of whole-sample lags together, the rest one by one.
  constexpr int kBlock = 8;
  std::vector<double> sums(lag_count);
  const auto whole_lags = [&](std::size_t j, std::size_t n) {
    for (std::size_t i = j; i < j + n; ++i) {
      if (lags[i].frac != 0.0) return false;
    }
    return true;
  };
  for (std::size_t j = 0; j < lag_count;) {
    if (j + kBlock <= lag_count && whole_lags(j, kBlock)) {
      SumWholeLags<kBlock>(estimate.data(), truth.data(), scored, &lags[j], &sums[j]);
      j += kBlock;
    } else if (lags[j].frac == 0.0) {
      SumWholeLags<1>(estimate.data(), truth.data(), scored, &lags[j], &sums[j]);
      ++j;
    } else {
      sums[j] = SumLag(estimate.data(), truth.data(), scored, lags[j]);
      ++j;
    }
  }

  std::optional<PositionDelay> best;
  for (std::size_t j = 0; j < lag_count; ++j) {
    const double rms = std::sqrt(sums[j] / static_cast<double>(scored_rows));
    if (!best || rms < best->rms_m) best = PositionDelay{lags[j].tau, rms};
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
  TrapezoidSum sq;
  for (std::size_t k = 0; k < t.size(); ++k) sq.Add(t[k], (dhat[k] - d[k]) * (dhat[k] - d[k]));
  const auto mean = sq.TimeAverage();
  if (!mean) return std::nullopt;
  return std::sqrt(*mean);
}

}  // namespace rotorlab
