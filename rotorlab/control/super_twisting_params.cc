#include "rotorlab/control/super_twisting_params.h"

#include <fmt/format.h>

#include <string_view>

namespace rotorlab {
ValidationIssues SuperTwistingParams::Validate() const {
  ValidationIssues out;
  CheckEachInterval(out, "position_lambda", position_lambda, {0.0, 1e3, true, false});
  CheckEachInterval(out, "position_lipschitz", position_lipschitz, {0.0, 1e4});
  CheckEachInterval(out, "attitude_lambda", attitude_lambda, {0.0, 1e3, true, false});
  CheckEachInterval(out, "attitude_lipschitz", attitude_lipschitz, {0.0, 1e6});
  CheckInterval(out, "max_tilt_rad", max_tilt_rad, {0.0, 1.3, true, false});
  CheckInterval(out, "min_vertical_accel_g", min_vertical_accel_g, {0.0, 1.0, true, false});
  CheckInterval(out, "min_cos_tilt", min_cos_tilt, {0.0, 1.0, true, false});
  CheckInterval(out, "command_filter_omega_radps", command_filter_omega_radps,
                {0.0, 1e4, true, false});
  CheckInterval(out, "command_filter_zeta", command_filter_zeta, {0.0, 10.0, true, false});
  return out;
}

}  // namespace rotorlab
