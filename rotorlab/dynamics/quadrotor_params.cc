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

ValidationIssues QuadrotorParams::Validate() const {
  ValidationIssues out;
  CheckInterval(out, "mass_kg", mass_kg, {0.0, 1000.0, true, false});
  CheckInterval(out, "gravity_mps2", gravity_mps2, {0.0, 100.0, true, false});
  CheckInterval(out, "arm_length_m", arm_length_m, {0.0, 10.0, true, false});
  const char* inertia_keys[3] = {"inertia_kgm2[0]", "inertia_kgm2[1]", "inertia_kgm2[2]"};
  bool inertia_ok = true;
  for (int i = 0; i < 3; ++i) {
    inertia_ok &= CheckInterval(out, inertia_keys[i], inertia_kgm2[i], {0.0, 1000.0, true, false});
  }
  // A rigid body's principal moments obey the triangle inequality (J_x + J_y >= J_z etc.).
  if (inertia_ok) {
    const Vec3& J = inertia_kgm2;
    const double slack = 1e-12 * J.sum();
    if (J[0] + J[1] < J[2] - slack || J[1] + J[2] < J[0] - slack || J[0] + J[2] < J[1] - slack) {
      out.push_back({"inertia_kgm2",
                     FormatNumber(J[0]) + ", " + FormatNumber(J[1]) + ", " + FormatNumber(J[2]),
                     "principal moments must satisfy the triangle inequality (J_i + J_j >= J_k)"});
    }
  }
  CheckPositive(out, "thrust_coeff", thrust_coeff);
  CheckPositive(out, "drag_coeff", drag_coeff);
  CheckInterval(out, "rotor_inertia_kgm2", rotor_inertia_kgm2, {0.0, 1.0, false, false});
  CheckNonNegative(out, "min_rotor_thrust_N", min_rotor_thrust_N);
  if (CheckPositive(out, "max_rotor_thrust_N", max_rotor_thrust_N) && std::isfinite(mass_kg) &&
      std::isfinite(gravity_mps2) && mass_kg > 0 && gravity_mps2 > 0) {
    // Four rotors must at least lift the vehicle, with 5% margin to control attitude.
    const double needed = 1.05 * mass_kg * gravity_mps2 / 4.0;
    if (max_rotor_thrust_N < needed) {
      out.push_back({"max_rotor_thrust_N", FormatNumber(max_rotor_thrust_N),
                     "must be at least 1.05*m*g/4 = " + FormatNumber(needed) +
                         " N so that four rotors can hover the airframe"});
    }
    if (std::isfinite(min_rotor_thrust_N) && min_rotor_thrust_N >= mass_kg * gravity_mps2 / 4.0) {
      out.push_back({"min_rotor_thrust_N", FormatNumber(min_rotor_thrust_N),
                     "must be below m*g/4 = " + FormatNumber(mass_kg * gravity_mps2 / 4.0) + " N"});
    }
  }
  CheckInterval(out, "motor_time_constant_s", motor_time_constant_s, {0.0, 1.0, true, false});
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
