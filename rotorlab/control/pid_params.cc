#include "rotorlab/control/pid_params.h"

#include <fmt/format.h>

#include <string_view>

#include "rotorlab/control/shared_params.h"

namespace rotorlab {
void PidParams::Declare(ParamDeclaration<PidParams>& d) {
  using P = PidParams;
  constexpr Interval kGain{0.0, 1e3};
  constexpr Interval kPositive{0.0, 1e3, true, false};
  constexpr Interval kCutoff{0.0, 1e4, true, false};
  d.Field("position_p", &P::position_p)
      .Unit("1/s")
      .Range(kGain)
      .Doc("K_p, position error → velocity setpoint");
  d.Field("max_velocity_xy_mps", &P::max_velocity_xy_mps)
      .Unit("m/s")
      .Range(kPositive)
      .Doc("cap on the horizontal norm of v_sp");
  d.Field("max_velocity_up_mps", &P::max_velocity_up_mps)
      .Unit("m/s")
      .Range(kPositive)
      .Doc("cap on v_sp,z upwards");
  d.Field("max_velocity_down_mps", &P::max_velocity_down_mps)
      .Unit("m/s")
      .Range(kPositive)
      .Doc("cap on v_sp,z downwards");
  d.Field("velocity_p", &P::velocity_p).Unit("1/s").Range(kGain).Doc("K_v");
  d.Field("velocity_i", &P::velocity_i).Unit("1/s²").Range(kGain).Doc("K_iv");
  d.Field("velocity_d", &P::velocity_d)
      .Closed(0.0, 10.0)
      .Doc("K_dv, on a_ref − â (â the low-passed dv/dt)");
  d.Field("velocity_integrator_limit_mps2", &P::velocity_integrator_limit_mps2)
      .Unit("m/s²")
      .Range(kGain)
      .Doc("bound on the velocity integrator per axis");
  d.Field("velocity_d_cutoff_hz", &P::velocity_d_cutoff_hz)
      .Unit("Hz")
      .Range(kCutoff)
      .Doc("cut-off of the low-pass on â");
  d.Field("max_tilt_rad", &P::max_tilt_rad)
      .Unit("rad")
      .Range(kTiltRange)
      .Doc("tilt cap of the thrust vector");
  d.Field("min_thrust_frac", &P::min_thrust_frac)
      .Range({0.0, 1.0, false, true})
      .Note("and times 4 `max_rotor_thrust_N` below the hover thrust m g")
      .Doc(
          "minimum collective thrust, as a fraction of 4 `max_rotor_thrust_N` (the `hummingbird`, "
          "thrust-to-weight 10, needs less than 0.098)");
  d.Field("max_thrust_frac", &P::max_thrust_frac)
      .Range({0.0, 1.0, true, false})
      .Note("and > `min_thrust_frac`, and times 4 `max_rotor_thrust_N` above m g")
      .Doc("maximum collective thrust, likewise");
  d.Field("attitude_p", &P::attitude_p)
      .Unit("1/s")
      .Range(kGain)
      .Doc("attitude P, quaternion error → rate setpoint");
  d.Field("yaw_weight", &P::yaw_weight)
      .Closed(0.0, 1.0)
      .Doc("weight of the yaw error against the tilt error");
  d.Field("max_rate_radps", &P::max_rate_radps)
      .Unit("rad/s")
      .Range({0.0, 100.0, true, false})
      .Doc("cap on the rate setpoint (220, 220, 200 °/s)");
  d.Field("rate_p", &P::rate_p).Unit("1/s").Closed(0.0, 1e4).Doc("K_pω");
  d.Field("rate_i", &P::rate_i).Unit("1/s²").Closed(0.0, 1e4).Doc("K_iω");
  d.Field("rate_d", &P::rate_d).Closed(0.0, 10.0).Doc("K_dω, on the low-passed measured ω̇");
  d.Field("rate_integrator_limit_radps2", &P::rate_integrator_limit_radps2)
      .Unit("rad/s²")
      .Closed(0.0, 1e4)
      .Doc("bound on the rate integrator per axis");
  d.Field("rate_d_cutoff_hz", &P::rate_d_cutoff_hz)
      .Unit("Hz")
      .Range(kCutoff)
      .Doc("cut-off of the low-pass on ω̇");
}

ValidationIssues PidParams::Validate() const {
  ValidationIssues out = CheckDeclared(*this);
  if (out.empty() && max_thrust_frac <= min_thrust_frac) {
    out.push_back(
        {"max_thrust_frac", FormatNumber(max_thrust_frac),
         fmt::format("must be greater than min_thrust_frac ({})", FormatNumber(min_thrust_frac))});
  }
  return out;
}

}  // namespace rotorlab
