#include "rotorlab/dynamics/plant.h"

#include <cmath>

#include "rotorlab/core/rotation.h"

namespace rotorlab {

void PlantOptions::Declare(ParamDeclaration<PlantOptions>& d) {
  d.Field("model", &PlantOptions::model, kPlantModelNames)
      .Doc(
          "`full`: the nonlinear 6-DOF truth model (docs/model.md §2.3); `design`: the small-angle "
          "control-design model (docs/model.md §2.4)");
  d.Field("motor_lag", &PlantOptions::motor_lag)
      .Doc(
          "first-order lag on each rotor speed with `motor_time_constant_s`; `false`: the rotors "
          "follow the command instantly (\"paper mode\")");
}

QuadrotorPlant::QuadrotorPlant(const QuadrotorParams& params, const PlantOptions& options)
    : params_(params), options_(options) {}

namespace {

// The body of both CalcDerivatives overloads, inlined into each. `get_trig` yields the attitude's
// sin and cos; the plain overload computes them here, after the rotor forces (whose arithmetic
// then overlaps the library calls) and without passing them through memory: that keeps RK4's
// stages as fast as they were before the simulator started sharing its first-stage trigonometry.
template <class GetTrig>
[[gnu::always_inline]] inline StateVector Derivatives(const QuadrotorParams& P,
                                                      const PlantOptions& options,
                                                      const StateVector& x, const PlantInput& u,
                                                      GetTrig get_trig) {
  const ExternalEffects& fx = u.effects;

  // Rotor forces and torques (spec §2.2) from the actual rotor speeds, with effectiveness eta_i.
  const Vec4 omega = RotorSpeed(x);
  const Vec4 w_eff = fx.rotor_effectiveness.cwiseProduct(omega.cwiseAbs2());
  const double U1 = P.thrust_coeff * w_eff.sum();
  const Vec3 tau_B(P.arm_length_m * P.thrust_coeff * (w_eff[3] - w_eff[1]),
                   P.arm_length_m * P.thrust_coeff * (w_eff[2] - w_eff[0]),
                   P.drag_coeff * (-w_eff[0] + w_eff[1] - w_eff[2] + w_eff[3]));

  // Trigonometry once, shared by the thrust direction and the Euler-rate matrix.
  const EulerTrig trig = get_trig();
  const double cf = trig.cf, sf = trig.sf, ct = trig.ct, st = trig.st;
  const Vec3 z_B_W = ThrustDirectionW(trig);

  StateVector xdot;
  Position(xdot) = Velocity(x);
  const double m_true = P.mass_kg + fx.added_mass_kg;
  Velocity(xdot) = (U1 * z_B_W + fx.force_W) / m_true - P.gravity_mps2 * Vec3::UnitZ();

  if (options.motor_lag) {
    RotorSpeed(xdot) = (u.rotor_speed_cmd - omega) / P.motor_time_constant_s;
  } else {
    RotorSpeed(xdot).setZero();
  }

  const Vec3& J = P.inertia_kgm2;
  const double p = x[state_index::kBodyRate], q = x[state_index::kBodyRate + 1],
               r = x[state_index::kBodyRate + 2];
  const Vec3 torque = tau_B + fx.torque_B;
  if (options.model == PlantModel::kFull) {
    // eta' = W(eta) w (spec §2.3); singular at theta = +-pi/2, guarded by CheckDivergence.
    const double sq_cr = sf * q + cf * r;
    Euler(xdot) = Vec3(p + sq_cr * st / ct, cf * q - sf * r, sq_cr / ct);
    // J w' = tau - w x (J w) - w x (J_r Omega_r e3) - J_r Omega_r' e3 + tau_ext.
    const double Jr = P.rotor_inertia_kgm2;
    const double omega_r = omega[0] - omega[1] + omega[2] - omega[3];
    const Vec4 od = RotorSpeed(xdot);
    const double omega_r_dot = od[0] - od[1] + od[2] - od[3];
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
  return xdot;
}

}  // namespace

StateVector QuadrotorPlant::CalcDerivatives(const StateVector& x, const PlantInput& u) const {
  return Derivatives(params_, options_, x, u, [&x] { return CalcEulerTrig(Euler(x)); });
}

StateVector QuadrotorPlant::CalcDerivatives(const StateVector& x, const PlantInput& u,
                                            const EulerTrig& trig) const {
  return Derivatives(params_, options_, x, u, [&trig] { return trig; });
}

Vec3 QuadrotorPlant::CalcSpecificForceB(const StateVector& x, const StateVector& xdot) const {
  return CalcSpecificForceB(x, xdot, CalcEulerTrig(Euler(x)));
}

Vec3 QuadrotorPlant::CalcSpecificForceB(const StateVector& /*x*/, const StateVector& xdot,
                                        const EulerTrig& trig) const {
  const Vec3 a_W = Velocity(xdot);
  return RotationZYX(trig).transpose() * (a_W + params_.gravity_mps2 * Vec3::UnitZ());
}

StateVector QuadrotorPlant::HoverState() const {
  StateVector x = StateVector::Zero();
  RotorSpeed(x).setConstant(params_.hover_rotor_speed());
  return x;
}

namespace {

// CalcDerivatives with its body inlined into the integrator: a stage's derivative then stays in
// registers for the next stage, where the returned vector used to be stored and reloaded (its
// 8-byte stores read back with 16-byte loads, which stalls store forwarding on every stage).
// The attitude's sin and cos at each later stage come from the first stage's by angle addition
// (EulerTrigAfter): the stage angles are eta + c k_eta with c k_eta a fraction of a step's turn.
template <class GetTrig>
[[gnu::always_inline]] inline StateVector StageDerivatives(const QuadrotorPlant& plant,
                                                           const StateVector& y,
                                                           const PlantInput& u, GetTrig get_trig) {
  return Derivatives(plant.params(), plant.options(), y, u, get_trig);
}

void Rk4Stages(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h,
               const StateVector& k1, const EulerTrig& trig) {
  const double h2 = 0.5 * h;
  const Vec3 eta = Euler(x);
  const StateVector k2 = StageDerivatives(
      plant, x + h2 * k1, u, [&] { return EulerTrigAfter(eta, trig, h2 * Euler(k1)); });
  const StateVector k3 = StageDerivatives(
      plant, x + h2 * k2, u, [&] { return EulerTrigAfter(eta, trig, h2 * Euler(k2)); });
  const StateVector k4 = StageDerivatives(plant, x + h * k3, u,
                                          [&] { return EulerTrigAfter(eta, trig, h * Euler(k3)); });
  x += (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
}

}  // namespace

void StepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h) {
  const EulerTrig trig = CalcEulerTrig(Euler(x));
  Rk4Stages(plant, x, u, h, StageDerivatives(plant, x, u, [&trig] { return trig; }), trig);
}

void StepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h,
             const StateVector& xdot_start) {
  Rk4Stages(plant, x, u, h, xdot_start, CalcEulerTrig(Euler(x)));
}

void StepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h,
             const StateVector& xdot_start, const EulerTrig& trig) {
  Rk4Stages(plant, x, u, h, xdot_start, trig);
}

void ApplyInstantRotors(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u) {
  if (!plant.options().motor_lag) RotorSpeed(x) = u.rotor_speed_cmd;
}

DivergenceReason CheckDivergence(const StateVector& x) {
  if (!x.allFinite()) return DivergenceReason::kNonFinite;
  constexpr double kMaxTiltRad = 1.5;
  constexpr double kMaxPositionM = 1e3;
  if (std::abs(x[state_index::kEuler]) > kMaxTiltRad ||
      std::abs(x[state_index::kEuler + 1]) > kMaxTiltRad) {
    return DivergenceReason::kTilt;
  }
  if (Position(x).norm() > kMaxPositionM) return DivergenceReason::kPosition;
  return DivergenceReason::kNone;
}

const char* DivergenceReasonName(DivergenceReason reason) {
  switch (reason) {
    case DivergenceReason::kNone:
      return "none";
    case DivergenceReason::kNonFinite:
      return "non_finite_state";
    case DivergenceReason::kTilt:
      return "tilt_exceeded";
    case DivergenceReason::kPosition:
      return "position_exceeded";
  }
  return "unknown";
}

ChannelDisturbance CalcChannelDisturbance(const StateVector& x, const StateVector& xdot,
                                          const QuadrotorParams& nominal) {
  return CalcChannelDisturbance(x, xdot, nominal, CalcEulerTrig(Euler(x)));
}

ChannelDisturbance CalcChannelDisturbance(const StateVector& x, const StateVector& xdot,
                                          const QuadrotorParams& nominal, const EulerTrig& trig) {
  const Vec4 w = RotorSpeed(x).cwiseAbs2();
  const double kt = nominal.thrust_coeff;
  const double U1 = kt * w.sum();
  const Vec3 tau_B(nominal.arm_length_m * kt * (w[3] - w[1]),
                   nominal.arm_length_m * kt * (w[2] - w[0]),
                   nominal.drag_coeff * (-w[0] + w[1] - w[2] + w[3]));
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

}  // namespace rotorlab
