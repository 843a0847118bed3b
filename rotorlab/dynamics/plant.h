#pragma once
// The quadrotor plant (spec §2.3 truth model, §2.4 design model) and its fixed-step integrator.
//
// Truth model ("full"), state X = (p_W, v_W, eta, w_B, Omega) (core/state.h):
//   p' = v
//   v' = (1/m_true) [ R(eta) F_B + F_ext ] - g e3,           m_true = m + added_mass
//   eta' = W(eta) w
//   J w' = tau - w x (J w) - w x (J_r Omega_r e3) - J_r Omega_r' e3 + tau_ext
//   Omega_i' = (Omega_cmd,i - Omega_i)/tau_m  with motor lag, else 0 (the sim sets Omega
//   = Omega_cmd).
// The rotors give F_B = U1 e3 and tau = sum r_i x (F_i e3) + (0, 0, sum s_i Q_i) with
// F_i = eta_i K_t Omega_i^2, Q_i = eta_i K_d Omega_i^2, Omega_r = -sum s_i Omega_i (the rotors'
// net spin about z_B); for the paper's "+" geometry tau = (l U2, l U3, U4) and
// Omega_r = Omega1 - Omega2 + Omega3 - Omega4 (spec §2.2). With aero.enabled the rotor and frame
// aerodynamics add to F_B and tau, and with ground_effect.enabled each F_i is scaled by the
// Cheeseman-Bennett factor (both below, docs/conventions.md).
// Design model ("paper plant", spec §2.4): small angles (eta' = w), J_r = 0,
//   phi'' = a1 q r + b_phi U2 + tau_ext,x/J_phi   etc., with w read as the Euler rates.
//
// CalcDerivatives is pure and branch-light; there is no virtual call inside the RK4 stages. The
// rotor model is chosen once, when the plant is built: the paper's geometry without aerodynamics
// or ground effect runs the closed forms of spec §2.2 (bit for bit the original model), anything
// else the general one; StepRk4 branches once per step, never inside a stage.

#include <array>
#include <string_view>
#include <utility>

#include "rotorlab/core/external_effects.h"
#include "rotorlab/core/rotation.h"
#include "rotorlab/core/state.h"
#include "rotorlab/core/types.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {

enum class PlantModel { kFull, kDesign };
inline constexpr std::array<std::pair<std::string_view, PlantModel>, 2> kPlantModelNames{{
    {"full", PlantModel::kFull},
    {"design", PlantModel::kDesign},
}};

// The rotor and frame aerodynamics (scenario section `aero`), off unless enabled. The coefficients
// are the airframe's (QuadrotorParams); each term can be left out. With the airspeed
// v_a = R^T (v - wind_W) in body axes and the local airspeed at hub i, v_i = v_a + w x r_i:
//   frame (parasitic) drag   D     = -|v_a| diag(c_D) v_a, at the centre of mass;
//   rotor drag (H-force)     H_i   = -Omega_i diag(k_d, k_d, k_z) v_i, at hub i;
//   translational lift       T_h,i = k_h (v_i,x^2 + v_i,y^2) along z_B, added to rotor i's thrust;
//   blade flapping           M_f,i = k_flap Omega_i (v_i x e3), tilting the thrust away from v_i;
// and the moments of the hub forces about the centre of mass, r_i x (H_i + T_h,i e3).
struct AeroParams {
  bool enabled = false;
  bool frame_drag = true;
  bool rotor_drag = true;
  bool translational_lift = true;
  bool blade_flapping = true;
  static void Declare(ParamDeclaration<AeroParams>& d);
};

// Ground effect (scenario section `ground_effect`), off unless enabled: each rotor's thrust is
// multiplied by the Cheeseman-Bennett factor k = 1 / (1 - (R / (4 z_i))^2), z_i the height of hub
// i above the ground plane z_W = ground_height_m, R = airframe.rotor_radius_m; z_i is floored at
// R/2 (k <= 4/3), below which the formula is not valid. There is no ground contact.
struct GroundEffectParams {
  bool enabled = false;
  double ground_height_m = 0.0;
  static void Declare(ParamDeclaration<GroundEffectParams>& d);
};

struct PlantOptions {
  PlantModel model = PlantModel::kFull;
  bool motor_lag = true;  // first-order lag on each rotor speed (tau_m from QuadrotorParams)
  static void Declare(ParamDeclaration<PlantOptions>& d);
};

// What the aerodynamics and the ground add, for the log.
struct PlantAeroOutputs {
  Vec3 force_B = Vec3::Zero();   // aerodynamic force: D + sum (H_i + T_h,i e3) [N], body axes
  Vec3 moment_B = Vec3::Zero();  // its moment about the centre of mass, flapping included [N m]
  double ground_effect_factor = 1.0;  // mean of the four rotors' Cheeseman-Bennett factors
};

// Inputs held over one physics step.
struct PlantInput {
  Vec4 rotor_speed_cmd = Vec4::Zero();  // Omega_cmd,i [rad/s]
  ExternalEffects effects;
};

// Which derivative the plant evaluates, fixed at construction.
enum class RotorModel : unsigned char {
  kPaper,       // paper geometry, no aerodynamics, no ground effect: the closed forms of spec §2.2
  kGeometry,    // any layout
  kAero,        // any layout with the aerodynamics
  kGround,      // any layout with ground effect
  kAeroGround,  // both
};

// The rotor geometry and coefficients the general rotor model reads, precomputed.
struct RotorGeometry {
  Mat43 r_B = Mat43::Zero();       // rotor positions, rows = rotors
  Vec4 directions = Vec4::Zero();  // s_i
  Vec3 frame_drag = Vec3::Zero();  // c_D, 0 when the term is off
  double rotor_drag = 0.0;         // k_d
  double inflow_drag = 0.0;        // k_z
  double lift = 0.0;               // k_h
  double flapping = 0.0;           // k_flap
  double rotor_radius_m = 0.0;
  double ground_height_m = 0.0;
};

class QuadrotorPlant {
 public:
  QuadrotorPlant(const QuadrotorParams& params, const PlantOptions& options,
                 const AeroParams& aero = {}, const GroundEffectParams& ground_effect = {});

  StateVector CalcDerivatives(const StateVector& x, const PlantInput& u) const;
  // The same with the trigonometry of Euler(x) already computed (CalcEulerTrig): the simulator
  // shares it with the specific force and the logged disturbance of the same state.
  StateVector CalcDerivatives(const StateVector& x, const PlantInput& u,
                              const EulerTrig& trig) const;
  // ... and what the aerodynamics and the ground add at x (CalcAeroOutputs), from the same
  // evaluation: the simulator's logged rows take both.
  StateVector CalcDerivatives(const StateVector& x, const PlantInput& u, const EulerTrig& trig,
                              PlantAeroOutputs& aero_out) const;

  // Accelerometer specific force f_B = R^T (v' + g e3), from the state and its derivative.
  Vec3 CalcSpecificForceB(const StateVector& x, const StateVector& xdot) const;
  Vec3 CalcSpecificForceB(const StateVector& x, const StateVector& xdot,
                          const EulerTrig& trig) const;

  // The aerodynamic force and moment and the ground-effect factor at x (zero and 1 when off).
  PlantAeroOutputs CalcAeroOutputs(const StateVector& x, const PlantInput& u,
                                   const EulerTrig& trig) const {
    if (rotor_model_ == RotorModel::kPaper || rotor_model_ == RotorModel::kGeometry) return {};
    return GeneralAeroOutputs(x, u, trig);
  }

  // The state at rest at the origin with every rotor at its hover speed.
  StateVector HoverState() const;

  const QuadrotorParams& params() const { return params_; }
  const PlantOptions& options() const { return options_; }
  const AeroParams& aero() const { return aero_; }
  const GroundEffectParams& ground_effect() const { return ground_effect_; }
  RotorModel rotor_model() const { return rotor_model_; }
  const RotorGeometry& geometry() const { return geometry_; }

 private:
  PlantAeroOutputs GeneralAeroOutputs(const StateVector& x, const PlantInput& u,
                                      const EulerTrig& trig) const;

  QuadrotorParams params_;
  PlantOptions options_;
  AeroParams aero_;
  GroundEffectParams ground_effect_;
  RotorModel rotor_model_ = RotorModel::kPaper;
  RotorGeometry geometry_;
};

// One classical fourth-order Runge-Kutta step of size h with the input held (ZOH).
void StepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h);
// The same step when the caller already has the first stage, xdot_start = CalcDerivatives(x, u)
// (the simulator evaluates it once per step for the log and the integrating accelerometer).
void StepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h,
             const StateVector& xdot_start);
// ... and its attitude's trigonometry, trig = CalcEulerTrig(Euler(x)).
void StepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h,
             const StateVector& xdot_start, const EulerTrig& trig);

// Without motor lag the rotors follow the command instantly: copy it into the state.
void ApplyInstantRotors(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u);

// Divergence test of spec §2.3: non-finite state, |phi| or |theta| > 1.5 rad, |p| > 1 km.
enum class DivergenceReason { kNone, kNonFinite, kTilt, kPosition };
DivergenceReason CheckDivergence(const StateVector& x);
const char* DivergenceReasonName(DivergenceReason reason);

// The true lumped disturbance per channel as the controller's nominal model sees it (logged as
// d_*):
//   translational = v' - [ (U1_nom/m_nom) R e3 - g e3 ]
//   rotational    = w' - J_nom^-1 ( tau_nom - w x (J_nom w) )
// where U_nom, tau_nom come from the actual rotor speeds through the nominal (eta = 1) rotor map of
// the nominal geometry. It thus
// contains external forces, payload, rotor loss, parameter mismatch and gyroscopic terms, and
// equals what an ideal observer on the nominal design model converges to (spec §13 closed forms).
ChannelDisturbance CalcChannelDisturbance(const StateVector& x, const StateVector& xdot,
                                          const QuadrotorParams& nominal);
// The same with the trigonometry of Euler(x) already computed.
ChannelDisturbance CalcChannelDisturbance(const StateVector& x, const StateVector& xdot,
                                          const QuadrotorParams& nominal, const EulerTrig& trig);

}  // namespace rotorlab
