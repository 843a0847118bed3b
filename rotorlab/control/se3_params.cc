#include "rotorlab/control/se3_params.h"

#include <fmt/format.h>

#include <string_view>

namespace rotorlab {
void Se3Params::Declare(ParamDeclaration<Se3Params>& d) {
  using P = Se3Params;
  d.Field("position_gain", &P::position_gain).Unit("1/s²").Closed(0.0, 1e4).Doc("K_x = k_x/m");
  d.Field("velocity_gain", &P::velocity_gain).Unit("1/s").Closed(0.0, 1e4).Doc("K_v = k_v/m");
  d.Field("attitude_gain", &P::attitude_gain)
      .Unit("1/s²")
      .Closed(0.0, 1e6)
      .Doc("K_R = k_R/J per axis");
  d.Field("rate_gain", &P::rate_gain).Unit("1/s").Closed(0.0, 1e4).Doc("K_Ω = k_Ω/J per axis");
  d.Field("min_vertical_accel_g", &P::min_vertical_accel_g)
      .Unit("g")
      .Range({0.0, 1.0, true, false})
      .Doc(
          "floor of the desired force's vertical component, F_z ≥ this · m g (there is no tilt "
          "cap)");
  d.Field("desired_rate_feedforward", &P::desired_rate_feedforward)
      .Doc("Ω_d, Ω̇_d from the analytic derivatives of R_d; `false`: Ω_d = Ω̇_d = 0");
}

ValidationIssues Se3Params::Validate() const {
  return CheckDeclared(*this);
}

}  // namespace rotorlab
