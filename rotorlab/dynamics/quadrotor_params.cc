#include "rotorlab/dynamics/quadrotor_params.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>

namespace rotorlab {

std::string_view RotorLayoutName(RotorLayout layout) {
  for (const auto& [name, value] : kRotorLayoutNames) {
    if (value == layout) return name;
  }
  return "unknown";
}

Mat43 PlusRotorPositions(double l) {
  Mat43 r;
  // clang-format off
  r <<  l, 0.0, 0.0,
      0.0,  -l, 0.0,
       -l, 0.0, 0.0,
      0.0,   l, 0.0;
  // clang-format on
  return r;
}

Mat43 XRotorPositions(double l) {
  const double a = l * std::sqrt(0.5);
  Mat43 r;
  // clang-format off
  r <<  a,  a, 0.0,
        a, -a, 0.0,
       -a, -a, 0.0,
       -a,  a, 0.0;
  // clang-format on
  return r;
}

double QuadrotorParams::hover_rotor_speed() const {
  return std::sqrt(hover_thrust_N() / (4.0 * thrust_coeff));
}
double QuadrotorParams::max_rotor_speed() const {
  return std::sqrt(max_rotor_thrust_N / thrust_coeff);
}
double QuadrotorParams::min_rotor_speed() const {
  return std::sqrt(min_rotor_thrust_N / thrust_coeff);
}

Mat43 QuadrotorParams::RotorPositionsB() const {
  switch (rotor_layout) {
    case RotorLayout::kPlus:
      return PlusRotorPositions(arm_length_m);
    case RotorLayout::kX:
      return XRotorPositions(arm_length_m);
    case RotorLayout::kExplicit:
      return rotor_positions_m;
  }
  return rotor_positions_m;
}

Eigen::Matrix4d QuadrotorParams::AllocationMatrix() const {
  const Mat43 r = RotorPositionsB();
  Eigen::Matrix4d A;
  for (int i = 0; i < 4; ++i) {
    A(0, i) = 1.0;
    A(1, i) = r(i, 1);   // (r_i x F_i e3)_x = y_i F_i
    A(2, i) = -r(i, 0);  // (r_i x F_i e3)_y = -x_i F_i
    A(3, i) = rotor_directions[i] * drag_coeff / thrust_coeff;
  }
  return A;
}

Vec4 QuadrotorParams::HoverRotorThrusts() const {
  if (rotor_layout != RotorLayout::kExplicit) return Vec4::Constant(hover_thrust_N() / 4.0);
  return AllocationMatrix().inverse() * Vec4(hover_thrust_N(), 0.0, 0.0, 0.0);
}

Vec4 QuadrotorParams::HoverRotorSpeeds() const {
  if (rotor_layout != RotorLayout::kExplicit) return Vec4::Constant(hover_rotor_speed());
  return (HoverRotorThrusts() / thrust_coeff).cwiseMax(0.0).cwiseSqrt();
}

namespace {

std::string MatrixText(const Mat43& r) {
  std::string out;
  for (int i = 0; i < 4; ++i) {
    out += fmt::format("{}[{}, {}, {}]", i > 0 ? ", " : "", FormatNumber(r(i, 0)),
                       FormatNumber(r(i, 1)), FormatNumber(r(i, 2)));
  }
  return out;
}

// "1, -1, 1, -1", bracketed or not (an issue's value is bracketed by the config layer).
std::string DirectionsText(const Vec4& s, bool brackets) {
  const std::string list = fmt::format("{}, {}, {}, {}", FormatNumber(s[0]), FormatNumber(s[1]),
                                       FormatNumber(s[2]), FormatNumber(s[3]));
  return brackets ? "[" + list + "]" : list;
}

// The geometry checks that need every number valid: the allocation matrix must be invertible (else
// some combination of U1 and the torques cannot be commanded) and every rotor's hover thrust
// positive and within the limit (else the airframe cannot even hover level).
void CheckGeometry(const QuadrotorParams& p, ValidationIssues& out) {
  const bool explicit_layout = p.rotor_layout == RotorLayout::kExplicit;
  const std::string key = explicit_layout ? "rotor_positions_m" : "rotor_directions";
  const Mat43 r = p.RotorPositionsB();
  // Scale-free rank test: rows of A normalised to O(1) (positions by the largest arm, the yaw row
  // by K_d/K_t), then |det| against a tolerance.
  const double arm = r.leftCols<2>().rowwise().norm().maxCoeff();
  Eigen::Matrix4d A = p.AllocationMatrix();
  if (arm > 0.0) A.middleRows<2>(1) /= arm;
  A.row(3) /= p.drag_coeff / p.thrust_coeff;
  const double det = A.determinant();
  if (!(std::abs(det) > 1e-9)) {
    const std::string value = explicit_layout ? MatrixText(p.rotor_positions_m)
                                              : DirectionsText(p.rotor_directions, false);
    out.push_back(
        {key, value,
         fmt::format("with rotor_layout {} and rotor_directions {} the allocation matrix "
                     "is singular: some combination of thrust and body torques cannot "
                     "be produced (the rotors must not all lie on one line, and two must "
                     "turn each way)",
                     RotorLayoutName(p.rotor_layout), DirectionsText(p.rotor_directions, true))});
    return;
  }
  const Vec4 hover = p.HoverRotorThrusts();
  for (int i = 0; i < 4; ++i) {
    if (!(hover[i] > 0.0)) {
      out.push_back({key, explicit_layout ? MatrixText(p.rotor_positions_m) : "",
                     fmt::format("rotor {} would need a thrust of {} N to hover level: the centre "
                                 "of mass (the origin) must lie inside the rotors' footprint",
                                 i + 1, FormatNumber(hover[i]))});
      return;
    }
  }
  if (explicit_layout && std::isfinite(p.max_rotor_thrust_N) &&
      hover.maxCoeff() * 1.05 > p.max_rotor_thrust_N) {
    out.push_back({"max_rotor_thrust_N", FormatNumber(p.max_rotor_thrust_N),
                   fmt::format("must be at least 1.05 times the largest hover thrust of the "
                               "rotor_positions_m layout, {} N",
                               FormatNumber(1.05 * hover.maxCoeff()))});
  }
}

}  // namespace

void QuadrotorParams::Declare(ParamDeclaration<QuadrotorParams>& d) {
  using P = QuadrotorParams;
  d.Field("mass_kg", &P::mass_kg).Unit("kg").Range({0.0, 1000.0, true, false}).Doc("m");
  d.Field("gravity_mps2", &P::gravity_mps2).Unit("m/s²").Range({0.0, 100.0, true, false}).Doc("g");
  d.Field("arm_length_m", &P::arm_length_m)
      .Unit("m")
      .Range({0.0, 10.0, true, false})
      .Doc("l, centre to rotor axis (`plus` and `x` layouts)");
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
      .Note("and at least 1.05 m g / 4 (with `explicit`, 1.05 times the largest hover thrust)")
      .Doc("F_max per rotor (paper: m g / 2, a thrust-to-weight ratio of 2)");
  d.Field("motor_time_constant_s", &P::motor_time_constant_s)
      .Unit("s")
      .Range({0.0, 1.0, true, false})
      .Doc("τ_m of the first-order motor lag");
  d.Field("rotor_layout", &P::rotor_layout, kRotorLayoutNames)
      .Note("the allocation from the geometry must be invertible")
      .Doc(
          "where the rotors are ([rotor layouts](conventions.md#rotor-layouts)): `plus` "
          "r₁ = (l, 0, 0), r₂ = (0, −l, 0), r₃ = (−l, 0, 0), r₄ = (0, l, 0) (the paper's); `x` "
          "the same turned by +45° about z_B (rotor 1 front left at l(√½, √½, 0), then clockwise "
          "seen from above; RotorPy's numbering); `explicit` `rotor_positions_m`");
  d.Field("rotor_positions_m", &P::rotor_positions_m)
      .Unit("m")
      .Closed(-10.0, 10.0)
      .CheckedWhen([](const P& p) { return p.rotor_layout == RotorLayout::kExplicit; },
                   "with `rotor_layout: explicit`")
      .Doc(
          "r_i of rotors 1–4 from the centre of mass, body frame: a list of four `[x, y, z]` rows "
          "(read only with `rotor_layout: explicit`)");
  d.Field("rotor_directions", &P::rotor_directions)
      .Note("each 1 or −1")
      .Doc(
          "s_i, the sign of rotor i's reaction torque about z_B (Q_i = s_i K_d Ω_i²; the rotor "
          "spins about −s_i z_B, so −1 is CCW seen from above); every layout");
  d.Field("rotor_radius_m", &P::rotor_radius_m)
      .Unit("m")
      .Range({0.0, 10.0, true, false})
      .Doc("R, the propeller radius (`ground_effect`)");
  d.Field("frame_drag_coeff", &P::frame_drag_coeff)
      .Unit("N/(m/s)²")
      .NonNegative()
      .Doc("c_D per body axis: frame (parasitic) drag D = −‖v_a‖ diag(c_D) v_a (`aero`)");
  d.Field("rotor_drag_coeff", &P::rotor_drag_coeff)
      .Unit("kg/rad")
      .NonNegative()
      .Doc("k_d: in-plane rotor drag (H-force) H_i = −Ω_i diag(k_d, k_d, k_z) v_i (`aero`)");
  d.Field("induced_inflow_coeff", &P::induced_inflow_coeff)
      .Unit("kg/rad")
      .NonNegative()
      .Doc("k_z: the same along the rotor axis (`aero`)");
  d.Field("translational_lift_coeff", &P::translational_lift_coeff)
      .Unit("kg/m")
      .NonNegative()
      .Doc("k_h: translational lift k_h (v_i,x² + v_i,y²) added to each rotor's thrust (`aero`)");
  d.Field("flapping_coeff", &P::flapping_coeff)
      .Unit("kg m/rad")
      .NonNegative()
      .Doc("k_flap: blade-flapping moment k_flap Ω_i (v_i × e3) at each hub (`aero`)");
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
  bool directions_ok = true;
  for (int i = 0; i < 4; ++i) {
    if (rotor_directions[i] != 1.0 && rotor_directions[i] != -1.0) {
      out.push_back({fmt::format("rotor_directions[{}]", i), FormatNumber(rotor_directions[i]),
                     "must be 1 or -1 (the sign of the rotor's reaction torque about z_B)"});
      directions_ok = false;
    }
  }
  if (directions_ok) CheckGeometry(*this, out);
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
  // The rotor-speed-linear coefficients scale with 1/Omega_h (the paper's Omega_h = 17.47 ->
  // 500 rad/s here), so that the forces at hover are those of the paper airframe.
  const double scale = PaperAirframe().hover_rotor_speed() / p.hover_rotor_speed();
  p.rotor_drag_coeff *= scale;
  p.induced_inflow_coeff *= scale;
  return p;
}

// AscTec Hummingbird. Unless said otherwise every value is RotorPy's
// (rotorpy/vehicles/hummingbird_params.py, spencerfolk/rotorpy, which cites B. Moncayo's UNM
// thesis, digitalrepository.unm.edu/ece_etds/..., and IEEE 7991501 for them).
QuadrotorParams HummingbirdAirframe() {
  QuadrotorParams p;
  p.name = "hummingbird";
  p.mass_kg = 0.500;                                 // RotorPy 'mass'
  p.gravity_mps2 = 9.81;                             // RotorPy's g
  p.arm_length_m = 0.17;                             // RotorPy d (centre to rotor axis)
  p.inertia_kgm2 = Vec3(3.65e-3, 3.68e-3, 7.03e-3);  // RotorPy Ixx, Iyy, Izz (products 0)
  p.thrust_coeff = 5.57e-6;                          // RotorPy k_eta [N/(rad/s)^2]
  p.drag_coeff = 1.36e-7;                            // RotorPy k_m [N m/(rad/s)^2]
  p.rotor_inertia_kgm2 = 0.0;                        // RotorPy models none
  p.min_rotor_thrust_N = 0.0;                        // RotorPy rotor_speed_min = 0 rad/s
  p.max_rotor_thrust_N = 5.57e-6 * 1500.0 * 1500.0;  // RotorPy rotor_speed_max = 1500 rad/s
  p.motor_time_constant_s = 0.005;                   // RotorPy tau_m
  p.rotor_layout = RotorLayout::kX;  // RotorPy rotor_pos r1..r4 = d (+-0.7071, +-0.7071, 0)
  p.rotor_positions_m = XRotorPositions(p.arm_length_m);
  p.rotor_directions = Vec4(1.0, -1.0, 1.0, -1.0);  // RotorPy rotor_directions
  p.rotor_radius_m = 0.10;                          // RotorPy rotor_radius
  p.frame_drag_coeff = Vec3(0.5e-2, 0.5e-2, 1e-2);  // RotorPy c_Dx, c_Dy, c_Dz [N/(m/s)^2]
  p.rotor_drag_coeff = 1.19e-4;                     // RotorPy k_d [kg/rad]
  p.induced_inflow_coeff = 2.32e-4;                 // RotorPy k_z [kg/rad]
  p.translational_lift_coeff = 3.39e-3;             // RotorPy k_h [kg/m]
  p.flapping_coeff = 0.0;                           // RotorPy k_flap
  return p;
}

// Bitcraze Crazyflie 2.x. Unless said otherwise every value is RotorPy's
// (rotorpy/vehicles/crazyflie_params.py), which takes the rotor coefficients from J. Förster,
// "System Identification of the Crazyflie 2.0 Nano Quadrocopter" (ETH Zürich, 2015), the motor
// time constant from Eschmann et al., "Data-Driven System Identification of Quadrotors Subject to
// Motor Delays" (arXiv:2404.07837, 2024), and the thrust limit from Bitcraze's propeller
// measurements (bitcraze.io/2015/02/measuring-propeller-rpm-part-3).
QuadrotorParams CrazyflieAirframe() {
  QuadrotorParams p;
  p.name = "crazyflie";
  p.mass_kg = 0.030;  // RotorPy 'mass'
  p.gravity_mps2 = 9.81;
  p.arm_length_m = 0.043;  // RotorPy d
  // Förster 2015's identified diagonal. RotorPy's (1.43e-5, 1.43e-5, 2.89e-5), after Landry
  // (MIT, 2015), breaks J_x + J_y >= J_z, which no rigid body does, and is refused by Validate().
  p.inertia_kgm2 = Vec3(1.395e-5, 1.436e-5, 2.173e-5);
  p.thrust_coeff = 2.3e-8;                          // RotorPy k_eta (Förster 2015)
  p.drag_coeff = 7.8e-10;                           // RotorPy k_m (Förster 2015)
  p.rotor_inertia_kgm2 = 0.0;                       // RotorPy models none
  p.min_rotor_thrust_N = 0.0;                       // RotorPy rotor_speed_min = 0
  p.max_rotor_thrust_N = 2.3e-8 * 2500.0 * 2500.0;  // RotorPy rotor_speed_max = 2500 rad/s
  p.motor_time_constant_s = 0.072;                  // RotorPy tau_m (Eschmann et al. 2024)
  p.rotor_layout = RotorLayout::kX;                 // RotorPy rotor_pos, d (+-0.7071, +-0.7071, 0)
  p.rotor_positions_m = XRotorPositions(p.arm_length_m);
  p.rotor_directions = Vec4(1.0, -1.0, 1.0, -1.0);  // RotorPy rotor_directions
  p.rotor_radius_m = 0.0225;  // half the 45-mm propeller Bitcraze ships (RotorPy gives none)
  p.frame_drag_coeff = Vec3(0.0, 0.0, 0.0);  // RotorPy c_D (none for the Crazyflie)
  p.rotor_drag_coeff = 10.2506e-7;           // RotorPy k_d (Förster 2015)
  p.induced_inflow_coeff = 7.553e-7;         // RotorPy k_z (Förster 2015)
  p.translational_lift_coeff = 0.0;          // RotorPy k_h
  p.flapping_coeff = 0.0;                    // RotorPy k_flap
  return p;
}

const std::vector<AirframePreset>& AirframePresets() {
  static const std::vector<AirframePreset> kPresets = {
      {"paper", "Table 3 of the source paper (m = 2.75 kg, K_t = 0.0221, K_d = 0.00748, J_r = 0)",
       &PaperAirframe},
      {"realistic",
       "same body, realistic rotors (K_t = 2.7e-5, K_d = 4.3e-7, Omega_h = 500 rad/s, J_r = 6e-5)",
       &RealisticAirframe},
      {"hummingbird",
       "AscTec Hummingbird (RotorPy): 0.5 kg, x layout, arm 0.17 m, Omega_h = 469 rad/s, "
       "rotor drag, inflow and translational-lift coefficients",
       &HummingbirdAirframe},
      {"crazyflie",
       "Bitcraze Crazyflie 2.x (RotorPy, Förster 2015): 30 g, x layout, arm 43 mm, "
       "Omega_h = 1789 rad/s, motor time constant 72 ms",
       &CrazyflieAirframe},
  };
  return kPresets;
}

}  // namespace rotorlab
