#pragma once
// Building blocks of the metrics (spec §14): window -> row range, trapezoid integrals and averages,
// the trapezoid-weighted centred moving average (O(n) through a cumulative integral), the
// "settled until the end" search, and the tracking errors e_c = r_c - y_c read from a SimLog.
//
// Conventions: a time average is (1/(t_b - t_a)) * integral by the trapezoid rule on the samples,
// so a signal sampled uniformly over whole periods averages exactly. The log is assumed uniformly
// sampled at any rate; the sample interval is (t_last - t_first)/(rows - 1).

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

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
