#pragma once
// The quadrotor plant (spec §2.3 truth model, §2.4 design model) and its fixed-step integrator.
//
// Truth model ("full"), state X = (p_W, v_W, eta, w_B, Omega) (core/state.h):
//   p' = v
//   v' = (1/m_true) [ R(eta) e3 U1 + F_ext ] - g e3,         m_true = m + added_mass
//   eta' = W(eta) w
//   J w' = tau - w x (J w) - w x (J_r Omega_r e3) - J_r Omega_r' e3 + tau_ext
//   tau = (l U2, l U3, U4),  Omega_r = Omega1 - Omega2 + Omega3 - Omega4,  U from eta_i K_t
//   Omega_i^2 Omega_i' = (Omega_cmd,i - Omega_i)/tau_m  with motor lag, else 0 (the sim sets Omega
//   = Omega_cmd).
// Design model ("paper plant", spec §2.4): small angles (eta' = w), J_r = 0,
//   phi'' = a1 q r + b_phi U2 + tau_ext,x/J_phi   etc., with w read as the Euler rates.
//
// CalcDerivatives is pure and branch-light; there is no virtual call inside the RK4 stages.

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

struct PlantOptions {
  PlantModel model = PlantModel::kFull;
  bool motor_lag = true;  // first-order lag on each rotor speed (tau_m from QuadrotorParams)
  static void Declare(ParamDeclaration<PlantOptions>& d);
};

// Inputs held over one physics step.
struct PlantInput {
  Vec4 rotor_speed_cmd = Vec4::Zero();  // Omega_cmd,i [rad/s]
  ExternalEffects effects;
};

class QuadrotorPlant {
 public:
  QuadrotorPlant(const QuadrotorParams& params, const PlantOptions& options);

  StateVector CalcDerivatives(const StateVector& x, const PlantInput& u) const;
  // The same with the trigonometry of Euler(x) already computed (CalcEulerTrig): the simulator
  // shares it with the specific force and the logged disturbance of the same state.
  StateVector CalcDerivatives(const StateVector& x, const PlantInput& u,
                              const EulerTrig& trig) const;

  // Accelerometer specific force f_B = R^T (v' + g e3), from the state and its derivative.
  Vec3 CalcSpecificForceB(const StateVector& x, const StateVector& xdot) const;
  Vec3 CalcSpecificForceB(const StateVector& x, const StateVector& xdot,
                          const EulerTrig& trig) const;

  // The state at rest at the origin with every rotor at hover speed.
  StateVector HoverState() const;

  const QuadrotorParams& params() const { return params_; }
  const PlantOptions& options() const { return options_; }

 private:
  QuadrotorParams params_;
  PlantOptions options_;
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
// where U_nom, tau_nom come from the actual rotor speeds through the nominal (eta = 1) map. It thus
// contains external forces, payload, rotor loss, parameter mismatch and gyroscopic terms, and
// equals what an ideal observer on the nominal design model converges to (spec §13 closed forms).
ChannelDisturbance CalcChannelDisturbance(const StateVector& x, const StateVector& xdot,
                                          const QuadrotorParams& nominal);
// The same with the trigonometry of Euler(x) already computed.
ChannelDisturbance CalcChannelDisturbance(const StateVector& x, const StateVector& xdot,
                                          const QuadrotorParams& nominal, const EulerTrig& trig);

}  // namespace rotorlab
