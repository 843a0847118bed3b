#pragma once
// Airframe parameters (spec §2.1, Table 3), the rotor limits of §2.2, the rotor layout and the
// aerodynamic coefficients of the plant's optional aerodynamics (docs/conventions.md).

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

// Where the four rotors sit (docs/conventions.md, "Rotor layouts"):
//   kPlus      rotor i on the body axes at l: r1 = (l, 0, 0), r2 = (0, -l, 0), r3 = (-l, 0, 0),
//              r4 = (0, l, 0) (spec §0);
//   kX         the "+" layout turned by +45° about z_B: r_i = l (cos a_i, sin a_i, 0) with
//              a = 45°, -45°, -135°, 135° (rotor 1 front left, then clockwise seen from above:
//              RotorPy's numbering);
//   kExplicit  rotor_positions_m, any four positions.
enum class RotorLayout { kPlus, kX, kExplicit };
inline constexpr std::array<std::pair<std::string_view, RotorLayout>, 3> kRotorLayoutNames{{
    {"plus", RotorLayout::kPlus},
    {"x", RotorLayout::kX},
    {"explicit", RotorLayout::kExplicit},
}};
std::string_view RotorLayoutName(RotorLayout layout);

// r_i of the "+" layout with arm l (rows = rotors).
Mat43 PlusRotorPositions(double arm_length_m);
// r_i of the "x" layout with arm l.
Mat43 XRotorPositions(double arm_length_m);

struct QuadrotorParams {
  std::string name = "paper";
  double mass_kg = 2.75;                     // m
  double gravity_mps2 = 9.81;                // g
  double arm_length_m = 0.25;                // l, centre to rotor axis (plus and x layouts)
  Vec3 inertia_kgm2{0.0652, 0.0652, 0.120};  // diag(J_phi, J_theta, J_psi)
  double thrust_coeff = 0.0221;              // K_t [N s^2/rad^2]:  F_i = K_t Omega_i^2
  double drag_coeff = 0.00748;               // K_d [N m s^2/rad^2]: Q_i = K_d Omega_i^2
  double rotor_inertia_kgm2 = 0.0;           // J_r (0 = the paper's assumption (ii))
  double min_rotor_thrust_N = 0.0;           // F_min per rotor
  double max_rotor_thrust_N = 13.48875;      // F_max per rotor (= m g / 2: thrust-to-weight 2)
  double motor_time_constant_s = 0.02;       // tau_m of the first-order motor lag

  // Rotor geometry. rotor_positions_m is read only with the explicit layout; plus and x place the
  // rotors at arm_length_m. rotor_directions[i] = s_i, the sign of rotor i's reaction torque about
  // z_B (Q_i = s_i K_d Omega_i^2; the rotor spins about -s_i z_B): the paper's rotors 1 and 3 spin
  // CCW seen from above, so s = (-1, +1, -1, +1).
  RotorLayout rotor_layout = RotorLayout::kPlus;
  Mat43 rotor_positions_m = PlusRotorPositions(0.25);
  Vec4 rotor_directions{-1.0, 1.0, -1.0, 1.0};
  double rotor_radius_m = 0.147;  // R, for ground effect (scaled from the Hummingbird)

  // Aerodynamic coefficients, used only when the scenario turns the aerodynamics on (aero.enabled;
  // rotorlab/dynamics/plant.h has the equations). The paper gives none: these are the Hummingbird's
  // (RotorPy) scaled to this airframe, so that each term bears the same ratio to the weight at
  // hover (docs/conventions.md, "Aerodynamics").
  Vec3 frame_drag_coeff{0.0108, 0.0108, 0.0216};  // c_D per body axis [N/(m/s)^2]
  double rotor_drag_coeff = 0.01758;              // k_d, in-plane rotor drag (H-force) [kg/rad]
  double induced_inflow_coeff = 0.03428;          // k_z, along the rotor axis [kg/rad]
  double translational_lift_coeff = 0.01865;      // k_h [kg/m]
  double flapping_coeff = 0.0;                    // k_flap [kg m/rad]

  // Every field but `name` (which the preset sets): key, unit, range, meaning.
  static void Declare(ParamDeclaration<QuadrotorParams>& d);
  // Every non-physical value, with key, value and valid range. Empty means valid.
  ValidationIssues Validate() const;

  double hover_thrust_N() const { return mass_kg * gravity_mps2; }
  // Omega_h = sqrt(m g / (4 K_t)).
  double hover_rotor_speed() const;
  double max_rotor_speed() const;
  double min_rotor_speed() const;

  // The rotor positions the layout gives (rows = rotors, body frame).
  Mat43 RotorPositionsB() const;
  // True for the paper's geometry: the plus layout with s = (-1, +1, -1, +1). The mixer and the
  // plant use its closed forms (spec §2.2), bit for bit the original model.
  bool IsPaperGeometry() const {
    return rotor_layout == RotorLayout::kPlus && rotor_directions[0] == -1.0 &&
           rotor_directions[1] == 1.0 && rotor_directions[2] == -1.0 && rotor_directions[3] == 1.0;
  }
  // A: rotor thrusts F (N) -> (U1, tau_x, tau_y, tau_z) for healthy rotors, from the geometry:
  // row 0 ones, rows 1-2 the x and y components of r_i x e3 (y_i, -x_i), row 3 s_i K_d/K_t.
  Eigen::Matrix4d AllocationMatrix() const;
  // Per-rotor thrusts that hover the airframe level, A^-1 (m g, 0, 0, 0).
  Vec4 HoverRotorThrusts() const;
  // sqrt(HoverRotorThrusts / K_t): equal to hover_rotor_speed() for plus and x.
  Vec4 HoverRotorSpeeds() const;
};

// Table 3 of the paper, K_f read as K_t, g = 9.81 (spec §2.1, E11).
QuadrotorParams PaperAirframe();
// Same body with physically realistic rotors: K_t = 2.70e-5, K_d = 4.3e-7 (Omega_h = 500 rad/s,
// c_tau = 0.016 m) and a rotor inertia J_r = 6e-5 kg m^2, so gyroscopic terms are exercised.
QuadrotorParams RealisticAirframe();
// AscTec Hummingbird (RotorPy's hummingbird_params.py and its sources), x layout.
QuadrotorParams HummingbirdAirframe();
// Bitcraze Crazyflie 2.x (RotorPy's crazyflie_params.py, Förster 2015, Bitcraze), x layout.
QuadrotorParams CrazyflieAirframe();

struct AirframePreset {
  std::string_view name;
  std::string_view description;
  QuadrotorParams (*make)();
};
const std::vector<AirframePreset>& AirframePresets();

}  // namespace rotorlab
