#pragma once
// Tracking-error metrics of spec §14: M1 (ISE and its relatives), M4 (steady-state error), M5
// (settling time, 2% band) and M6 (overshoot). Errors are e_c = r_c - y_c on the TRUE state
// (x_ref - x, ..., wrapped psi_ref - psi); integrals are trapezoids on the log samples. Every
// function returns nullopt ("undefined") when its window holds fewer than two rows or spans no
// time, and never NaN for a finite log. Definitions, units and tests: docs/metrics.md.

#include <array>
#include <optional>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/metrics/metric_options.h"

namespace rotorlab {

// M1 over [t_a, t_b] for one error signal e (a channel, or ||e_p||):
//   ise = int e^2 dt                [m^2 s | rad^2 s]   (ise of kPositionNorm = ISE_pos)
//   iae = int |e| dt                [m s | rad s]
//   itae = int (t - t_a) |e| dt     [m s^2 | rad s^2]   (t_a = time of the window's first row)
//   rmse = sqrt(ise / (t_b - t_a))  [m | rad]
//   max_abs = max over samples |e|  [m | rad]
struct ErrorStats {
  double ise = 0.0;
  double iae = 0.0;
  double itae = 0.0;
  double rmse = 0.0;
  double max_abs = 0.0;
};
std::optional<ErrorStats> ComputeErrorStats(const SimLog& log, ErrorSignal signal,
                                            TimeWindow window = {});
// ComputeErrorStats of every ErrorSignal (indexed by it) in one pass over the rows, the channel
// errors computed once for all five; the same bits as five separate calls.
inline constexpr int kErrorSignalCount = 5;
std::array<std::optional<ErrorStats>, kErrorSignalCount> ComputeAllErrorStats(
    const SimLog& log, TimeWindow window = {});

// M4 over the last steady_state_window_s of the log ([T - T_ss, T], clipped to the log when the log
// is shorter, so that the window then includes the transient):
//   rms_m = sqrt(mean ||p - p_d||^2); pct = 100 rms_m / L_ref (undefined unless L_ref > 0);
//   bias_c = mean e_c (reference - actual).  Means are trapezoid time averages.
struct SteadyStateError {
  TimeWindow window;  // the rows' first and last t
  double rms_m = 0.0;
  std::optional<double> pct;
  double bias_x_m = 0.0;
  double bias_y_m = 0.0;
  double bias_z_m = 0.0;
  double bias_psi_rad = 0.0;
};
std::optional<SteadyStateError> ComputeSteadyStateError(
    const SimLog& log, const MetricOptions& options,
    std::optional<double> reference_length_m = std::nullopt);

// M5 step variant on channel c over the window (t_a its first row, t_end its last): y_f = the
// reference at t_end, Delta = y_f - y_c(t_a), band = max(settle_band_fraction |Delta|,
// settle_floor_m) (in the channel's unit); t_s = min{t : |y_c(tau) - y_f| <= band for all tau in
// [t, t_end]} - t_a, interpolated linearly between samples. nullopt: never settles (or undefined).
std::optional<double> ComputeStepSettlingTime(const SimLog& log, ErrorChannel channel,
                                              const MetricOptions& options, TimeWindow window = {});

// M5 tracking variant: the same test on s = the centred moving average over settle_smoothing_s of
// ||e_p|| (shrinking symmetrically near the window's ends), band = max(settle_band_fraction
// ||e_p(t_a)||, settle_floor_m). Pass the disturbance onset as window.end_s (spec: over [0, t_d)).
std::optional<double> ComputeTrackingSettlingTime(const SimLog& log, const MetricOptions& options,
                                                  TimeWindow window = {});

// M6 step variant: OS = 100 max(0, max_t (y_c - y_f) sgn Delta) / |Delta| [%], y_f and Delta as in
// ComputeStepSettlingTime; undefined when |Delta| < overshoot_min_initial_error_m.
std::optional<double> ComputeStepOvershoot(const SimLog& log, ErrorChannel channel,
                                           const MetricOptions& options, TimeWindow window = {});

// M6 tracking variant: with e0 = e_c(t_a), |e0| >= overshoot_min_initial_error_m (else undefined),
// t0 = the first sample where e_c has reached zero or changed sign,
// OS = 100 max(0, max_{t >= t0} (-sgn e0) e_c(t)) / |e0| [%]; 0 when e_c never crosses zero.
std::optional<double> ComputeTrackingOvershoot(const SimLog& log, ErrorChannel channel,
                                               const MetricOptions& options,
                                               TimeWindow window = {});

}  // namespace rotorlab
