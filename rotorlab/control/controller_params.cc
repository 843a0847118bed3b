#include "rotorlab/control/controller_params.h"

#include <fmt/format.h>

namespace rotorlab {
namespace {

void CheckGainVector(ValidationIssues& out, std::string_view key, const Vec3& v, double hi) {
  for (int i = 0; i < 3; ++i) {
    CheckInterval(out, fmt::format("{}[{}]", key, i), v[i], {0.0, hi, true, false});
  }
}

}  // namespace

ValidationIssues PdParams::Validate() const {
  ValidationIssues out;
  CheckGainVector(out, "position_kp", position_kp, 1e4);
  CheckGainVector(out, "position_kd", position_kd, 1e4);
  CheckGainVector(out, "attitude_kp", attitude_kp, 1e6);
  CheckGainVector(out, "attitude_kd", attitude_kd, 1e4);
  CheckInterval(out, "max_tilt_rad", max_tilt_rad, {0.0, 1.3, true, false});
  return out;
}

ValidationIssues ValidateController(const ControllerParams& params) {
  return std::visit([](const auto& p) { return p.Validate(); }, params);
}

}  // namespace rotorlab
