#include "rotorlab/dynamics/plant.h"

#include <cmath>

#include "rotorlab/core/rotation.h"
#include "rotorlab/dynamics/plant_internal.h"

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

void AeroParams::Declare(ParamDeclaration<AeroParams>& d) {
  using P = AeroParams;
  d.Field("enabled", &P::enabled).Doc("the aerodynamics on");
  d.Field("frame_drag", &P::frame_drag)
      .Doc("frame (parasitic) drag, quadratic in the airspeed, at the centre of mass");
  d.Field("rotor_drag", &P::rotor_drag)
      .Doc(
          "rotor drag (H-force, `rotor_drag_coeff`) and induced inflow (`induced_inflow_coeff`) at "
          "each hub");
  d.Field("translational_lift", &P::translational_lift).Doc("translational lift at each rotor");
  d.Field("blade_flapping", &P::blade_flapping).Doc("blade-flapping moment at each hub");
}

void GroundEffectParams::Declare(ParamDeclaration<GroundEffectParams>& d) {
  using P = GroundEffectParams;
  d.Field("enabled", &P::enabled).Doc("ground effect on");
  d.Field("ground_height_m", &P::ground_height_m)
      .Unit("m")
      .Closed(-10000.0, 10000.0)
      .Doc("height of the ground plane, world z");
}

QuadrotorPlant::QuadrotorPlant(const QuadrotorParams& params, const PlantOptions& options,
                               const AeroParams& aero_params,
                               const GroundEffectParams& ground_effect)
    : params_(params), options_(options), aero_(aero_params), ground_effect_(ground_effect) {
  const bool aero = aero_params.enabled;
  const bool ground = ground_effect.enabled;
  if (aero && ground) {
    rotor_model_ = RotorModel::kAeroGround;
  } else if (aero) {
    rotor_model_ = RotorModel::kAero;
  } else if (ground) {
    rotor_model_ = RotorModel::kGround;
  } else {
    rotor_model_ = params.IsPaperGeometry() ? RotorModel::kPaper : RotorModel::kGeometry;
  }
  geometry_.r_B = params.RotorPositionsB();
  geometry_.directions = params.rotor_directions;
  if (aero) {
    const AeroParams& a = aero_params;
    if (a.frame_drag) geometry_.frame_drag = params.frame_drag_coeff;
    if (a.rotor_drag) {
      geometry_.rotor_drag = params.rotor_drag_coeff;
      geometry_.inflow_drag = params.induced_inflow_coeff;
    }
    if (a.translational_lift) geometry_.lift = params.translational_lift_coeff;
    if (a.blade_flapping) geometry_.flapping = params.flapping_coeff;
  }
  geometry_.rotor_radius_m = params.rotor_radius_m;
  geometry_.ground_height_m = ground_effect.ground_height_m;
}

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

  plant_internal::AttitudeDerivatives(
      P, options, x, trig, tau_B + fx.torque_B,
      [](const auto& o) { return o[0] - o[1] + o[2] - o[3]; }, xdot);
  return xdot;
}

}  // namespace

StateVector QuadrotorPlant::CalcDerivatives(const StateVector& x, const PlantInput& u) const {
  if (rotor_model_ == RotorModel::kPaper) {
    return Derivatives(params_, options_, x, u, [&x] { return CalcEulerTrig(Euler(x)); });
  }
  return plant_internal::GeneralDerivatives(*this, x, u, CalcEulerTrig(Euler(x)));
}

StateVector QuadrotorPlant::CalcDerivatives(const StateVector& x, const PlantInput& u,
                                            const EulerTrig& trig) const {
  if (rotor_model_ == RotorModel::kPaper) {
    return Derivatives(params_, options_, x, u, [&trig] { return trig; });
  }
  return plant_internal::GeneralDerivatives(*this, x, u, trig);
}

StateVector QuadrotorPlant::CalcDerivatives(const StateVector& x, const PlantInput& u,
                                            const EulerTrig& trig,
                                            PlantAeroOutputs& aero_out) const {
  if (rotor_model_ == RotorModel::kPaper) {
    aero_out = PlantAeroOutputs{};
    return Derivatives(params_, options_, x, u, [&trig] { return trig; });
  }
  return plant_internal::GeneralDerivatives(*this, x, u, trig, &aero_out);
}

PlantAeroOutputs QuadrotorPlant::GeneralAeroOutputs(const StateVector& x, const PlantInput& u,
                                                    const EulerTrig& trig) const {
  return plant_internal::GeneralAeroOutputs(*this, x, u, trig);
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
  if (params_.rotor_layout == RotorLayout::kExplicit) {
    RotorSpeed(x) = params_.HoverRotorSpeeds();
  } else {
    RotorSpeed(x).setConstant(params_.hover_rotor_speed());
  }
  return x;
}

namespace {

// CalcDerivatives with its body inlined into the integrator: a stage's derivative then stays in
// registers for the next stage, where the returned vector used to be stored and reloaded (its
// 8-byte stores read back with 16-byte loads, which stalls store forwarding on every stage).
void Rk4Stages(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h,
               const StateVector& k1, const EulerTrig& trig) {
  plant_internal::Rk4Stages(
      [&](const StateVector& y, auto get_trig) {
        return Derivatives(plant.params(), plant.options(), y, u, get_trig);
      },
      x, h, k1, trig);
}

}  // namespace

void StepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h) {
  if (plant.rotor_model() != RotorModel::kPaper) {
    plant_internal::GeneralStepRk4(plant, x, u, h);
    return;
  }
  const EulerTrig trig = CalcEulerTrig(Euler(x));
  Rk4Stages(plant, x, u, h,
            Derivatives(plant.params(), plant.options(), x, u, [&trig] { return trig; }), trig);
}

void StepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h,
             const StateVector& xdot_start) {
  StepRk4(plant, x, u, h, xdot_start, CalcEulerTrig(Euler(x)));
}

void StepRk4(const QuadrotorPlant& plant, StateVector& x, const PlantInput& u, double h,
             const StateVector& xdot_start, const EulerTrig& trig) {
  if (plant.rotor_model() != RotorModel::kPaper) {
    plant_internal::GeneralRk4Stages(plant, x, u, h, xdot_start, trig);
    return;
  }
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
  if (!nominal.IsPaperGeometry()) [[unlikely]] {
    return plant_internal::GeneralChannelDisturbance(x, xdot, nominal, trig);
  }
  const Vec4 w = RotorSpeed(x).cwiseAbs2();
  const double kt = nominal.thrust_coeff;
  const double U1 = kt * w.sum();
  const Vec3 tau_B(nominal.arm_length_m * kt * (w[3] - w[1]),
                   nominal.arm_length_m * kt * (w[2] - w[0]),
                   nominal.drag_coeff * (-w[0] + w[1] - w[2] + w[3]));
  return plant_internal::ChannelDisturbanceOf(x, xdot, nominal, trig, U1, tau_B);
}

}  // namespace rotorlab
