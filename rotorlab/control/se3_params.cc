#include "rotorlab/control/se3_params.h"

#include <fmt/format.h>

#include <string_view>

namespace rotorlab {
namespace {

void CheckEach(ValidationIssues& out, std::string_view key, const Vec3& v, Interval range) {
  for (int i = 0; i < 3; ++i) CheckInterval(out, fmt::format("{}[{}]", key, i), v[i], range);
}

}  // namespace

ValidationIssues Se3Params::Validate() const {
  ValidationIssues out;
  CheckEach(out, "position_gain", position_gain, {0.0, 1e4});
  CheckEach(out, "velocity_gain", velocity_gain, {0.0, 1e4});
  CheckEach(out, "attitude_gain", attitude_gain, {0.0, 1e6});
  CheckEach(out, "rate_gain", rate_gain, {0.0, 1e4});
  CheckInterval(out, "min_vertical_accel_g", min_vertical_accel_g, {0.0, 1.0, true, false});
  return out;
}

}  // namespace rotorlab
