#include "rotorlab/control/se3_params.h"

#include <fmt/format.h>

#include <string_view>

namespace rotorlab {
ValidationIssues Se3Params::Validate() const {
  ValidationIssues out;
  CheckEachInterval(out, "position_gain", position_gain, {0.0, 1e4});
  CheckEachInterval(out, "velocity_gain", velocity_gain, {0.0, 1e4});
  CheckEachInterval(out, "attitude_gain", attitude_gain, {0.0, 1e6});
  CheckEachInterval(out, "rate_gain", rate_gain, {0.0, 1e4});
  CheckInterval(out, "min_vertical_accel_g", min_vertical_accel_g, {0.0, 1.0, true, false});
  return out;
}

}  // namespace rotorlab
