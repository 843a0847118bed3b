#pragma once
// Options and shared vocabulary of the metrics (spec §14, defaults of §16.1). Every metric is a
// pure function of a finished SimLog; these structs say over which window and with which
// thresholds. Times are in s, lengths in m, angles in rad. docs/metrics.md gives each definition.

#include <limits>

#include "rotorlab/core/validation.h"

namespace rotorlab {

// A closed time interval [begin_s, end_s]; the metric uses the log rows whose t lies in it
// (kTimeTolerance either side). The default is the whole log.
struct TimeWindow {
  double begin_s = -std::numeric_limits<double>::infinity();
  double end_s = std::numeric_limits<double>::infinity();
};

// Slack on time comparisons, so that a window bound computed as e.g. T - T_ss still selects the row
// logged at that time despite rounding in t = k / log_hz.
inline constexpr double kTimeTolerance = 1e-9;

// Tracking-error channels (spec §14: e_c = r_c - y_c from the true state, e_psi wrapped to (-pi,
// pi]).
enum class ErrorChannel { kX, kY, kZ, kPsi };
// kPositionNorm is ||e_p|| = ||p_d - p|| over x, y, z.
enum class ErrorSignal { kX, kY, kZ, kPsi, kPositionNorm };
enum class Axis { kX, kY, kZ };
// The six lumped-disturbance channels, in the order of the d_* / dhat_* log columns.
enum class DisturbanceChannel { kX, kY, kZ, kPhi, kTheta, kPsi };

struct MetricOptions {
  // M2: centred moving-average window T_w of the rotor speeds and inputs.
  double chattering_window_s = 0.2;
  // M4: the steady-state window is the last T_ss of the log.
  double steady_state_window_s = 10.0;
  // M5: band = max(settle_band_fraction * |step|, settle_floor_m); tracking variant smooths ||e_p||
  // with a centred moving average of settle_smoothing_s.
  double settle_band_fraction = 0.02;
  double settle_floor_m = 0.05;
  double settle_smoothing_s = 0.5;
  // M6: a channel counts only when its step (or its initial error) is at least this large.
  double overshoot_min_initial_error_m = 0.1;
  // M7 PE: tau in {0, step, 2 step, ...} up to max.
  double pe_delay_max_s = 1.0;
  double pe_delay_step_s = 0.01;
  // M7 DO: settled when |dhat - d| <= tolerance * |step| for at least hold_s; the step size taken
  // from the log is the mean of d over the last step_average_s minus d just before the onset.
  double do_delay_tolerance = 0.1;
  double do_delay_hold_s = 1.0;
  double do_step_average_s = 1.0;
  // M8: evaluated for t >= guard; deviated after ||e_p|| > deviation_threshold for deviation_dwell;
  // returned after ||e_p|| < return_threshold for return_dwell.
  double deviation_guard_s = 15.0;
  double deviation_threshold_m = 0.2;
  double return_threshold_m = 0.1;
  double deviation_dwell_s = 1.0;
  double return_dwell_s = 1.0;

  // Keys are the field names. Empty means valid.
  ValidationIssues Validate() const;
};

// The airframe constants M3 needs (spec §2.1 symbols): the caller copies them from the true
// airframe (QuadrotorParams: mass_kg, gravity_mps2, thrust_coeff, drag_coeff), so that metrics
// depends on core only.
struct AirframeConstants {
  double mass_kg = 0.0;        // m
  double gravity_mps2 = 9.81;  // g
  double thrust_coeff = 0.0;   // K_t [N s^2/rad^2]
  double drag_coeff = 0.0;     // K_d [N m s^2/rad^2]

  ValidationIssues Validate() const;
};

}  // namespace rotorlab
