#pragma once
// Building blocks of the metrics (spec §14): window -> row range, trapezoid integrals and averages,
// the trapezoid-weighted centred moving average (O(n) through a cumulative integral), the
// "settled until the end" search, and the tracking errors e_c = r_c - y_c read from a SimLog.
// The array forms are the definitions; the streaming forms (TrapezoidSum, TrackingErrors,
// SettleTimeOf) give the same bits without an array per signal, which is what lets a 100-s log be
// scored in a few milliseconds (issue 8).
//
// Conventions: a time average is (1/(t_b - t_a)) * integral by the trapezoid rule on the samples,
// so a signal sampled uniformly over whole periods averages exactly. The log is assumed uniformly
// sampled at any rate; the sample interval is (t_last - t_first)/(rows - 1).

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "rotorlab/core/rotation.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/metrics/metric_options.h"

namespace rotorlab {

// Rows first..last of a log, both inclusive (never empty).
struct RowRange {
  std::size_t first = 0;
  std::size_t last = 0;
  std::size_t size() const { return last - first + 1; }
};

// The rows whose t lies in [begin_s, end_s] (widened by kTimeTolerance); nullopt when there are
// none. Assumes t is non-decreasing.
std::optional<RowRange> ResolveWindow(const SimLog& log, TimeWindow window);

// (t_last - t_first)/(rows - 1) of the whole log; nullopt with fewer than two rows or no duration.
std::optional<double> SampleInterval(const SimLog& log);

// round((window_s / 2) / dt): the half-width in samples of a centred window of length window_s.
std::size_t HalfWindowSamples(double window_s, double dt);

std::span<const double> Slice(std::span<const double> column, RowRange rows);

// Trapezoid integral of f over t (same length; 0 with fewer than two samples).
double TrapezoidIntegral(std::span<const double> t, std::span<const double> f);

// Time average (1/(t_b - t_a)) * TrapezoidIntegral; nullopt when t spans no time.
std::optional<double> TimeAverage(std::span<const double> t, std::span<const double> f);

// TrapezoidIntegral and TimeAverage of samples Add()ed one at a time, in time order: the same
// operations in the same order, so the same bits, without the array.
class TrapezoidSum {
 public:
  void Add(double t, double f) {
    if (count_ == 0) {
      t_first_ = t;
    } else {
      sum_ += 0.5 * (f_ + f) * (t - t_);
    }
    t_ = t;
    f_ = f;
    ++count_;
  }
  double integral() const { return sum_; }
  std::optional<double> TimeAverage() const {
    if (count_ < 2) return std::nullopt;
    const double duration = t_ - t_first_;
    if (!(duration > 0.0)) return std::nullopt;
    return sum_ / duration;
  }

 private:
  double sum_ = 0.0;
  double t_first_ = 0.0;
  double t_ = 0.0;
  double f_ = 0.0;
  std::size_t count_ = 0;
};

// C[0] = 0, C[k] = trapezoid integral of f from t[0] to t[k].
std::vector<double> CumulativeTrapezoid(std::span<const double> t, std::span<const double> f);

// out[k] = (C[k + h_k] - C[k - h_k]) / (t[k + h_k] - t[k - h_k]), h_k = min(half_width, k, n-1-k):
// the trapezoid-weighted centred average over +-half_width samples; near either end the window
// shrinks symmetrically (out = f at the two end samples). Exact for a linear f, and for a sinusoid
// whose window holds a whole number of sampled periods.
std::vector<double> CentredMovingAverage(std::span<const double> t, std::span<const double> f,
                                         std::size_t half_width);

// The earliest time t* such that s(t) <= threshold for every t in [t*, t_end]: t[0] when s never
// exceeds the threshold, nullopt when the last sample does (never settles). Between the last
// sample above the threshold and the next one, t* is interpolated linearly.
std::optional<double> SettleTime(std::span<const double> t, std::span<const double> s,
                                 double threshold);
// The same with s(k) computed on demand (s is read from the end backwards, and only as far as
// the last sample above the threshold).
template <class Signal>
std::optional<double> SettleTimeOf(std::span<const double> t, Signal s, double threshold) {
  if (t.empty()) return std::nullopt;
  std::size_t k = t.size();
  double s_k = 0.0;  // s(k) once k < t.size()
  while (k > 0) {
    const double v = s(k - 1);
    if (!(v <= threshold)) break;
    s_k = v;
    --k;
  }
  if (k == 0) return t.front();            // never above the threshold
  if (k == t.size()) return std::nullopt;  // above it at the end
  const std::size_t above = k - 1;         // last sample above; s(k) <= threshold
  const double s_above = s(above);
  const double drop = s_above - s_k;
  const double frac = drop > 0.0 ? (s_above - threshold) / drop : 1.0;
  return t[above] + frac * (t[k] - t[above]);
}

// The tracking errors row by row, read straight from the log's columns: ChannelError,
// PositionErrorNorm and ErrorSeries are defined through it.
class TrackingErrors {
 public:
  explicit TrackingErrors(const SimLog& log);

  // e_c at one row: reference - actual, the yaw difference wrapped to (-pi, pi].
  double Channel(std::size_t row, ErrorChannel channel) const {
    const auto c = static_cast<std::size_t>(channel);
    const double e = reference_[c][row] - actual_[c][row];
    return channel == ErrorChannel::kPsi ? WrapAngle(e) : e;
  }
  // ||p_d - p|| at one row.
  double PositionNorm(std::size_t row) const {
    const double ex = Channel(row, ErrorChannel::kX);
    const double ey = Channel(row, ErrorChannel::kY);
    const double ez = Channel(row, ErrorChannel::kZ);
    return std::sqrt(ex * ex + ey * ey + ez * ez);
  }
  double Signal(std::size_t row, ErrorSignal signal) const {
    return signal == ErrorSignal::kPositionNorm
               ? PositionNorm(row)
               : Channel(row, static_cast<ErrorChannel>(static_cast<int>(signal)));
  }

 private:
  const double* actual_[4];     // x, y, z, psi
  const double* reference_[4];  // x_ref, y_ref, z_ref, psi_ref
};

// e_c at one row: reference - actual, the yaw difference wrapped to (-pi, pi].
double ChannelError(const SimLog& log, std::size_t row, ErrorChannel channel);
// ||p_d - p|| at one row.
double PositionErrorNorm(const SimLog& log, std::size_t row);
// The error signal over rows (ChannelError or PositionErrorNorm per row).
std::vector<double> ErrorSeries(const SimLog& log, ErrorSignal signal, RowRange rows);

// The log columns of a channel.
LogColumn ActualColumn(ErrorChannel channel);                     // x, y, z, psi
LogColumn ReferenceColumn(ErrorChannel channel);                  // x_ref, y_ref, z_ref, psi_ref
LogColumn DisturbanceColumn(DisturbanceChannel channel);          // d_*
LogColumn DisturbanceEstimateColumn(DisturbanceChannel channel);  // dhat_*

}  // namespace rotorlab
