#pragma once
// Estimation metrics of spec §14 M7: the position estimator's lag and RMS errors against the true
// state, and the disturbance observer's step delay and RMS error against the true lumped
// disturbance (the d_* columns). Rows where the estimate is NaN (before the first GPS fix) are
// skipped. nullopt means undefined; never NaN. Definitions and tests: docs/metrics.md.

#include <array>
#include <optional>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/metrics/metric_options.h"

namespace rotorlab {

// tau_PE = argmin over tau in {0, pe_delay_step_s, ...} <= pe_delay_max_s of
// RMS_t(p_hat(t) - p(t - tau)) on one axis, p(t - tau) interpolated linearly between rows. Every
// lag is scored on the same rows: those in the window with a finite estimate and t - pe_delay_max_s
// inside the log. Ties go to the smaller lag. rms_m is the RMS at the chosen lag (RMS over rows).
struct PositionDelay {
  double delay_s = 0.0;
  double rms_m = 0.0;
};
std::optional<PositionDelay> EstimatePositionDelay(const SimLog& log, Axis axis,
                                                   const MetricOptions& options,
                                                   TimeWindow window = {});

// RMS over the rows with a finite estimate of x_hat - x, ... [m] and vx_hat - vx, ... [m/s];
// undefined for an axis without such rows.
struct PositionEstimateRms {
  std::array<std::optional<double>, 3> position_m;
  std::array<std::optional<double>, 3> velocity_mps;
};
PositionEstimateRms ComputePositionEstimateRms(const SimLog& log, TimeWindow window = {});

// Delta_d of a step at onset_s: the time average of d_c over the last do_step_average_s of the log
// (not before the onset) minus d_c at the last row before the onset. Undefined without a row
// before the onset or after it.
std::optional<double> MeasureDisturbanceStep(const SimLog& log, DisturbanceChannel channel,
                                             double onset_s, const MetricOptions& options);

// tau_DO = t* - onset_s, t* the first time >= onset_s from which |dhat_c - d_c| <=
// do_delay_tolerance |Delta_d| holds for at least do_delay_hold_s (t* interpolated linearly between
// the last row outside the band and the first inside). Delta_d = step_size when given, else
// MeasureDisturbanceStep. Undefined when Delta_d = 0 or the estimate never settles for the hold.
std::optional<double> ComputeObserverDelay(const SimLog& log, DisturbanceChannel channel,
                                           double onset_s, const MetricOptions& options,
                                           std::optional<double> step_size = std::nullopt);

// sqrt(time mean (dhat_c - d_c)^2) over the window [m/s^2 | rad/s^2].
std::optional<double> ComputeObserverRms(const SimLog& log, DisturbanceChannel channel,
                                         TimeWindow window = {});

}  // namespace rotorlab
