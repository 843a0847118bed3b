#include "rotorlab/control/controller_params.h"

#include <fmt/format.h>

namespace rotorlab {
ValidationIssues PdParams::Validate() const {
  ValidationIssues out;
  CheckEachInterval(out, "position_kp", position_kp, {0.0, 1e4, true, false});
  CheckEachInterval(out, "position_kd", position_kd, {0.0, 1e4, true, false});
  CheckEachInterval(out, "attitude_kp", attitude_kp, {0.0, 1e6, true, false});
  CheckEachInterval(out, "attitude_kd", attitude_kd, {0.0, 1e4, true, false});
  CheckInterval(out, "max_tilt_rad", max_tilt_rad, {0.0, 1.3, true, false});
  return out;
}

ValidationIssues ValidateController(const ControllerParams& params) {
  return std::visit([](const auto& p) { return p.Validate(); }, params);
}

}  // namespace rotorlab
