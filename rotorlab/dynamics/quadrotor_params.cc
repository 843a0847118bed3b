#include "rotorlab/dynamics/quadrotor_params.h"

#include <cmath>

namespace rotorlab {

double QuadrotorParams::hover_rotor_speed() const {
  return std::sqrt(hover_thrust_N() / (4.0 * thrust_coeff));
}
double QuadrotorParams::max_rotor_speed() const {
  return std::sqrt(max_rotor_thrust_N / thrust_coeff);
}
double QuadrotorParams::min_rotor_speed() const {
  return std::sqrt(min_rotor_thrust_N / thrust_coeff);
}

void QuadrotorParams::Declare(ParamDeclaration<QuadrotorParams>& d) {
  using P = QuadrotorParams;
  d.Field("mass_kg", &P::mass_kg).Unit("kg").Range({0.0, 1000.0, true, false}).Doc("m");
  d.Field("gravity_mps2", &P::gravity_mps2).Unit("m/s²").Range({0.0, 100.0, true, false}).Doc("g");
  d.Field("arm_length_m", &P::arm_length_m)
      .Unit("m")
      .Range({0.0, 10.0, true, false})
      .Doc("l, centre to rotor axis (\"+\" layout)");
  d.Field("inertia_kgm2", &P::inertia_kgm2)
      .Unit("kg m²")
      .Range({0.0, 1000.0, true, false})
      .Note("and J_i + J_j ≥ J_k (triangle inequality of a rigid body)")
      .Doc("diag(J_φ, J_θ, J_ψ)");
  d.Field("thrust_coeff", &P::thrust_coeff).Unit("N s²/rad²").Positive().Doc("K_t, F_i = K_t Ω_i²");
  d.Field("drag_coeff", &P::drag_coeff).Unit("N m s²/rad²").Positive().Doc("K_d, Q_i = K_d Ω_i²");
  d.Field("rotor_inertia_kgm2", &P::rotor_inertia_kgm2)
      .Unit("kg m²")
      .Closed(0.0, 1.0)
      .Doc("J_r (0 = the paper's assumption)");
  d.Field("min_rotor_thrust_N", &P::min_rotor_thrust_N)
      .Unit("N")
      .NonNegative()
      .Note("and below m g / 4")
      .Doc("F_min per rotor");
  d.Field("max_rotor_thrust_N", &P::max_rotor_thrust_N)
      .Unit("N")
      .Positive()
      .Note("and at least 1.05 m g / 4")
      .Doc("F_max per rotor (paper: m g / 2, a thrust-to-weight ratio of 2)");
  d.Field("motor_time_constant_s", &P::motor_time_constant_s)
      .Unit("s")
      .Range({0.0, 1.0, true, false})
      .Doc("τ_m of the first-order motor lag");
}

ValidationIssues QuadrotorParams::Validate() const {
  ValidationIssues out = CheckDeclared(*this);
  if (!out.empty()) return out;
  // A rigid body's principal moments obey the triangle inequality (J_x + J_y >= J_z etc.).
  const Vec3& J = inertia_kgm2;
  const double slack = 1e-12 * J.sum();
  if (J[0] + J[1] < J[2] - slack || J[1] + J[2] < J[0] - slack || J[0] + J[2] < J[1] - slack) {
    out.push_back({"inertia_kgm2",
                   FormatNumber(J[0]) + ", " + FormatNumber(J[1]) + ", " + FormatNumber(J[2]),
                   "principal moments must satisfy the triangle inequality (J_i + J_j >= J_k)"});
  }
  // Four rotors must at least lift the vehicle, with 5% margin to control attitude.
  const double needed = 1.05 * mass_kg * gravity_mps2 / 4.0;
  if (max_rotor_thrust_N < needed) {
    out.push_back({"max_rotor_thrust_N", FormatNumber(max_rotor_thrust_N),
                   "must be at least 1.05*m*g/4 = " + FormatNumber(needed) +
                       " N so that four rotors can hover the airframe"});
  }
  if (min_rotor_thrust_N >= mass_kg * gravity_mps2 / 4.0) {
    out.push_back({"min_rotor_thrust_N", FormatNumber(min_rotor_thrust_N),
                   "must be below m*g/4 = " + FormatNumber(mass_kg * gravity_mps2 / 4.0) + " N"});
  }
  return out;
}

QuadrotorParams PaperAirframe() {
  return QuadrotorParams{};
}

QuadrotorParams RealisticAirframe() {
  QuadrotorParams p;
  p.name = "realistic";
  p.thrust_coeff = 2.70e-5;
  p.drag_coeff = 4.3e-7;
  p.rotor_inertia_kgm2 = 6.0e-5;
  return p;
}

const std::vector<AirframePreset>& AirframePresets() {
  static const std::vector<AirframePreset> kPresets = {
      {"paper", "Table 3 of the source paper (m = 2.75 kg, K_t = 0.0221, K_d = 0.00748, J_r = 0)",
       &PaperAirframe},
      {"realistic",
       "same body, realistic rotors (K_t = 2.7e-5, K_d = 4.3e-7, Omega_h = 500 rad/s, J_r = 6e-5)",
       &RealisticAirframe},
  };
  return kPresets;
}

}  // namespace rotorlab
