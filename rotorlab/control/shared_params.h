#pragma once
// Declarations that several controllers' params share: the tanh mapping's limits (spec §6) and the
// command filter on the attitude setpoints, with one range and one description each.

#include "rotorlab/core/params.h"

namespace rotorlab {

inline constexpr Interval kTiltRange{0.0, 1.3, true, false};

// max_tilt_rad, min_vertical_accel_g, min_cos_tilt.
template <class P>
void DeclareTiltMapping(ParamDeclaration<P>& d) {
  d.Field("max_tilt_rad", &P::max_tilt_rad)
      .Unit("rad")
      .Range(kTiltRange)
      .Doc("φ_max = θ_max of the tanh mapping");
  d.Field("min_vertical_accel_g", &P::min_vertical_accel_g)
      .Unit("g")
      .Range({0.0, 1.0, true, false})
      .Doc("w_min / g, floor of w = max(u_z + g, w_min)");
  d.Field("min_cos_tilt", &P::min_cos_tilt)
      .Range({0.0, 1.0, true, false})
      .Doc("c_min in U1 = m w / max(cos φ cos θ, c_min)");
}

// command_filter_omega_radps, command_filter_zeta.
template <class P>
void DeclareCommandFilter(ParamDeclaration<P>& d) {
  d.Field("command_filter_omega_radps", &P::command_filter_omega_radps)
      .Unit("rad/s")
      .Range({0.0, 1e4, true, false})
      .Doc("ω_f of the second-order filter on φ_d, θ_d");
  d.Field("command_filter_zeta", &P::command_filter_zeta)
      .Range({0.0, 10.0, true, false})
      .Doc("ζ_f of that filter");
}

}  // namespace rotorlab
