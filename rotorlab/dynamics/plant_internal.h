#pragma once
// Internal to rotorlab/dynamics: the pieces the paper's rotor model (plant.cc) and the general one
// (plant_general.cc) share. They live in two translation units so that adding the general model
// did not change how GCC inlines the paper's RK4 step (one unit with both pushed the stage code
// past its inlining limits: 1573 -> 1872 instructions per step, measured with callgrind).

#include "rotorlab/core/rotation.h"
#include "rotorlab/dynamics/plant.h"

namespace rotorlab::plant_internal {

// eta' and w' (spec §2.3, §2.4) from the total body torque; `spin` maps a vector of the four
// rotor speeds (or their rates) to Omega_r, the rotors' net spin about z_B.
template <class Spin>
[[gnu::always_inline]] inline void AttitudeDerivatives(const QuadrotorParams& P,
                                                       const PlantOptions& options,
                                                       const StateVector& x, const EulerTrig& trig,
                                                       const Vec3& torque, Spin spin,
                                                       StateVector& xdot) {
  const double cf = trig.cf, sf = trig.sf, ct = trig.ct, st = trig.st;
  const Vec3& J = P.inertia_kgm2;
  const double p = x[state_index::kBodyRate], q = x[state_index::kBodyRate + 1],
               r = x[state_index::kBodyRate + 2];
  if (options.model == PlantModel::kFull) {
    // eta' = W(eta) w (spec §2.3); singular at theta = +-pi/2, guarded by CheckDivergence.
    const double sq_cr = sf * q + cf * r;
    Euler(xdot) = Vec3(p + sq_cr * st / ct, cf * q - sf * r, sq_cr / ct);
    // J w' = tau - w x (J w) - w x (J_r Omega_r e3) - J_r Omega_r' e3 + tau_ext.
    const double Jr = P.rotor_inertia_kgm2;
    const double omega_r = spin(RotorSpeed(x));
    const double omega_r_dot = spin(RotorSpeed(xdot));
    BodyRate(xdot) = Vec3((torque.x() + (J.y() - J.z()) * q * r - Jr * q * omega_r) / J.x(),
                          (torque.y() + (J.z() - J.x()) * p * r + Jr * p * omega_r) / J.y(),
                          (torque.z() + (J.x() - J.y()) * p * q - Jr * omega_r_dot) / J.z());
  } else {
    // Design model (spec §2.4): the w slot holds the Euler rates, eta' = w, J_r = 0.
    Euler(xdot) = BodyRate(x);
    BodyRate(xdot) = Vec3((torque.x() + (J.y() - J.z()) * q * r) / J.x(),
                          (torque.y() + (J.z() - J.x()) * p * r) / J.y(),
                          (torque.z() + (J.x() - J.y()) * p * q) / J.z());
  }
}

// RK4's later stages with `deriv(y, get_trig)` the derivative: the attitude's sin and cos at
// each later stage come from the first stage's by angle addition (EulerTrigAfter), the stage
// angles being eta + c k_eta with c k_eta a fraction of a step's turn.
template <class Deriv>
[[gnu::always_inline]] inline void Rk4Stages(Deriv deriv, StateVector& x, double h,
                                             const StateVector& k1, const EulerTrig& trig) {
  const double h2 = 0.5 * h;
  const Vec3 eta = Euler(x);
  const StateVector k2 =
      deriv(x + h2 * k1, [&] { return EulerTrigAfter(eta, trig, h2 * Euler(k1)); });
  const StateVector k3 =
      deriv(x + h2 * k2, [&] { return EulerTrigAfter(eta, trig, h2 * Euler(k2)); });
  const StateVector k4 =
      deriv(x + h * k3, [&] { return EulerTrigAfter(eta, trig, h * Euler(k3)); });
  x += (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
}

// CalcChannelDisturbance's common part, given the nominal U1 and torque of the rotor speeds.
[[gnu::always_inline]] inline ChannelDisturbance ChannelDisturbanceOf(
    const StateVector& x, const StateVector& xdot, const QuadrotorParams& nominal,
    const EulerTrig& trig, double U1, const Vec3& tau_B) {
  const Vec3 model_acc_W =
      (U1 / nominal.mass_kg) * ThrustDirectionW(trig) - nominal.gravity_mps2 * Vec3::UnitZ();
  const Vec3 w_B = BodyRate(x);
  const Vec3& J = nominal.inertia_kgm2;
  // -w x (J w), written out as in the truth model.
  const Vec3 gyro((J.y() - J.z()) * w_B.y() * w_B.z(), (J.z() - J.x()) * w_B.x() * w_B.z(),
                  (J.x() - J.y()) * w_B.x() * w_B.y());
  const Vec3 model_wdot = (tau_B + gyro).cwiseQuotient(J);
  ChannelDisturbance d;
  d.translational = Velocity(xdot) - model_acc_W;
  d.rotational = BodyRate(xdot) - model_wdot;
  return d;
}

// CalcChannelDisturbance for a nominal airframe that is not the paper's geometry.
ChannelDisturbance GeneralChannelDisturbance(const StateVector& x, const StateVector& xdot,
                                             const QuadrotorParams& nominal, const EulerTrig& trig);

// The general rotor model (plant_general.cc), for every RotorModel but kPaper.
// aero_out, when not null, receives what the aerodynamics and the ground add.
StateVector GeneralDerivatives(const QuadrotorPlant& plant, const StateVector& x,
                               const PlantInput& u, const EulerTrig& trig,
                               PlantAeroOutputs* aero_out = nullptr);
PlantAeroOutputs GeneralAeroOutputs(const QuadrotorPlant& plant, const StateVector& x,
                                    const PlantInput& u, const EulerTrig& trig);
void GeneralRk4Stages(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h,
                      const StateVector& k1, const EulerTrig& trig);
// A whole step, the first stage included.
void GeneralStepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h);

}  // namespace rotorlab::plant_internal
