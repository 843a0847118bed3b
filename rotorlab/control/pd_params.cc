#include "rotorlab/control/pd_params.h"

#include "rotorlab/control/shared_params.h"

namespace rotorlab {

void PdParams::Declare(ParamDeclaration<PdParams>& d) {
  using P = PdParams;
  d.Field("position_kp", &P::position_kp)
      .Unit("1/s²")
      .Range({0.0, 1e4, true, false})
      .Doc("K_p,pos per axis (ω_n 1.6 rad/s in x, y; 2 rad/s in z)");
  d.Field("position_kd", &P::position_kd)
      .Unit("1/s")
      .Range({0.0, 1e4, true, false})
      .Doc("K_d,pos (critically damped)");
  d.Field("attitude_kp", &P::attitude_kp)
      .Unit("1/s²")
      .Range({0.0, 1e6, true, false})
      .Doc("K_p,att per axis (ω_n 14 rad/s roll, pitch; 6 rad/s yaw)");
  d.Field("attitude_kd", &P::attitude_kd).Unit("1/s").Range({0.0, 1e4, true, false}).Doc("K_d,att");
  d.Field("max_tilt_rad", &P::max_tilt_rad)
      .Unit("rad")
      .Range(kTiltRange)
      .Doc("cap on the commanded tilt");
}

ValidationIssues PdParams::Validate() const {
  return CheckDeclared(*this);
}

}  // namespace rotorlab
