#include "rotorlab/control/super_twisting_params.h"

#include <fmt/format.h>

#include <string_view>

#include "rotorlab/control/shared_params.h"

namespace rotorlab {
void SuperTwistingParams::Declare(ParamDeclaration<SuperTwistingParams>& d) {
  using P = SuperTwistingParams;
  d.Field("position_lambda", &P::position_lambda)
      .Unit("1/s")
      .Range({0.0, 1e3, true, false})
      .Doc("λ_x, λ_y, λ_z");
  d.Field("position_lipschitz", &P::position_lipschitz)
      .Unit("m/s³")
      .Closed(0.0, 1e4)
      .Doc("L_x, L_y, L_z");
  d.Field("attitude_lambda", &P::attitude_lambda)
      .Unit("1/s")
      .Range({0.0, 1e3, true, false})
      .Doc("λ_φ, λ_θ, λ_ψ");
  d.Field("attitude_lipschitz", &P::attitude_lipschitz)
      .Unit("rad/s³")
      .Closed(0.0, 1e6)
      .Doc("L_φ, L_θ, L_ψ");
  DeclareTiltMapping(d);
  DeclareCommandFilter(d);
}

ValidationIssues SuperTwistingParams::Validate() const {
  return CheckDeclared(*this);
}

}  // namespace rotorlab
