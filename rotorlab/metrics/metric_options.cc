#include "rotorlab/metrics/metric_options.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace rotorlab {

ValidationIssues MetricOptions::Validate() const {
  ValidationIssues out;
  CheckPositive(out, "chattering_window_s", chattering_window_s);
  CheckPositive(out, "steady_state_window_s", steady_state_window_s);
  CheckInterval(out, "settle_band_fraction", settle_band_fraction, {0.0, 1.0, true, true});
  CheckNonNegative(out, "settle_floor_m", settle_floor_m);
  CheckNonNegative(out, "settle_smoothing_s", settle_smoothing_s);
  CheckPositive(out, "overshoot_min_initial_error_m", overshoot_min_initial_error_m);
  CheckNonNegative(out, "pe_delay_max_s", pe_delay_max_s);
  if (CheckPositive(out, "pe_delay_step_s", pe_delay_step_s) && std::isfinite(pe_delay_max_s) &&
      pe_delay_max_s / pe_delay_step_s > 1e6) {
    // Bounds the search; 1e6 lags is far beyond any sensible resolution.
    out.push_back({"pe_delay_step_s", FormatNumber(pe_delay_step_s),
                   fmt::format("gives more than 1e6 lags up to pe_delay_max_s = {}",
                               FormatNumber(pe_delay_max_s))});
  }
  CheckInterval(out, "do_delay_tolerance", do_delay_tolerance, {0.0, 1.0, true, true});
  CheckNonNegative(out, "do_delay_hold_s", do_delay_hold_s);
  CheckPositive(out, "do_step_average_s", do_step_average_s);
  CheckNonNegative(out, "deviation_guard_s", deviation_guard_s);
  CheckPositive(out, "deviation_threshold_m", deviation_threshold_m);
  if (CheckPositive(out, "return_threshold_m", return_threshold_m) &&
      std::isfinite(deviation_threshold_m) && return_threshold_m > deviation_threshold_m) {
    // Without this hysteresis a run could count as returned while still deviated.
    out.push_back({"return_threshold_m", FormatNumber(return_threshold_m),
                   fmt::format("must not exceed deviation_threshold_m = {}",
                               FormatNumber(deviation_threshold_m))});
  }
  CheckNonNegative(out, "deviation_dwell_s", deviation_dwell_s);
  CheckNonNegative(out, "return_dwell_s", return_dwell_s);
  return out;
}

ValidationIssues AirframeConstants::Validate() const {
  ValidationIssues out;
  CheckPositive(out, "mass_kg", mass_kg);
  CheckPositive(out, "gravity_mps2", gravity_mps2);
  CheckPositive(out, "thrust_coeff", thrust_coeff);
  CheckPositive(out, "drag_coeff", drag_coeff);
  return out;
}

}  // namespace rotorlab
