#pragma once
// Airframe parameters (spec §2.1, Table 3) and the rotor limits of §2.2.

#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

struct QuadrotorParams {
  std::string name = "paper";
  double mass_kg = 2.75;                     // m
  double gravity_mps2 = 9.81;                // g
  double arm_length_m = 0.25;                // l, centre to rotor axis ("+" layout)
  Vec3 inertia_kgm2{0.0652, 0.0652, 0.120};  // diag(J_phi, J_theta, J_psi)
  double thrust_coeff = 0.0221;              // K_t [N s^2/rad^2]:  F_i = K_t Omega_i^2
  double drag_coeff = 0.00748;               // K_d [N m s^2/rad^2]: Q_i = K_d Omega_i^2
  double rotor_inertia_kgm2 = 0.0;           // J_r (0 = the paper's assumption (ii))
  double min_rotor_thrust_N = 0.0;           // F_min per rotor
  double max_rotor_thrust_N = 13.48875;      // F_max per rotor (= m g / 2: thrust-to-weight 2)
  double motor_time_constant_s = 0.02;       // tau_m of the first-order motor lag

  // Every field but `name` (which the preset sets): key, unit, range, meaning.
  static void Declare(ParamDeclaration<QuadrotorParams>& d);
  // Every non-physical value, with key, value and valid range. Empty means valid.
  ValidationIssues Validate() const;

  double hover_thrust_N() const { return mass_kg * gravity_mps2; }
  // Omega_h = sqrt(m g / (4 K_t)).
  double hover_rotor_speed() const;
  double max_rotor_speed() const;
  double min_rotor_speed() const;
};

// Table 3 of the paper, K_f read as K_t, g = 9.81 (spec §2.1, E11).
QuadrotorParams PaperAirframe();
// Same body with physically realistic rotors: K_t = 2.70e-5, K_d = 4.3e-7 (Omega_h = 500 rad/s,
// c_tau = 0.016 m) and a rotor inertia J_r = 6e-5 kg m^2, so gyroscopic terms are exercised.
QuadrotorParams RealisticAirframe();

struct AirframePreset {
  std::string_view name;
  std::string_view description;
  QuadrotorParams (*make)();
};
const std::vector<AirframePreset>& AirframePresets();

}  // namespace rotorlab
