#include "rotorlab/control/pid_params.h"

#include <fmt/format.h>

#include <string_view>

namespace rotorlab {
ValidationIssues PidParams::Validate() const {
  ValidationIssues out;
  const Interval gain{0.0, 1e3};
  const Interval positive{0.0, 1e3, true, false};
  const Interval cutoff{0.0, 1e4, true, false};
  CheckEachInterval(out, "position_p", position_p, gain);
  CheckInterval(out, "max_velocity_xy_mps", max_velocity_xy_mps, positive);
  CheckInterval(out, "max_velocity_up_mps", max_velocity_up_mps, positive);
  CheckInterval(out, "max_velocity_down_mps", max_velocity_down_mps, positive);
  CheckEachInterval(out, "velocity_p", velocity_p, gain);
  CheckEachInterval(out, "velocity_i", velocity_i, gain);
  CheckEachInterval(out, "velocity_d", velocity_d, {0.0, 10.0});
  CheckEachInterval(out, "velocity_integrator_limit_mps2", velocity_integrator_limit_mps2, gain);
  CheckInterval(out, "velocity_d_cutoff_hz", velocity_d_cutoff_hz, cutoff);
  CheckInterval(out, "max_tilt_rad", max_tilt_rad, {0.0, 1.3, true, false});
  CheckInterval(out, "min_thrust_frac", min_thrust_frac, {0.0, 1.0, false, true});
  if (CheckInterval(out, "max_thrust_frac", max_thrust_frac, {0.0, 1.0, true, false}) &&
      max_thrust_frac <= min_thrust_frac) {
    out.push_back(
        {"max_thrust_frac", FormatNumber(max_thrust_frac),
         fmt::format("must be greater than min_thrust_frac ({})", FormatNumber(min_thrust_frac))});
  }
  CheckEachInterval(out, "attitude_p", attitude_p, gain);
  CheckInterval(out, "yaw_weight", yaw_weight, {0.0, 1.0});
  CheckEachInterval(out, "max_rate_radps", max_rate_radps, {0.0, 100.0, true, false});
  CheckEachInterval(out, "rate_p", rate_p, {0.0, 1e4});
  CheckEachInterval(out, "rate_i", rate_i, {0.0, 1e4});
  CheckEachInterval(out, "rate_d", rate_d, {0.0, 10.0});
  CheckEachInterval(out, "rate_integrator_limit_radps2", rate_integrator_limit_radps2, {0.0, 1e4});
  CheckInterval(out, "rate_d_cutoff_hz", rate_d_cutoff_hz, cutoff);
  return out;
}

}  // namespace rotorlab
