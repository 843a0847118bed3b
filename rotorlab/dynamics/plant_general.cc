// The general rotor model of QuadrotorPlant (plant.h): any rotor geometry, the aerodynamics and
// the ground effect. The paper's closed forms are in plant.cc.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "rotorlab/dynamics/plant_internal.h"

namespace rotorlab::plant_internal {
namespace {

// a x b, written out (Eigen's cross() needs <Eigen/Geometry>).
inline Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
          a.x() * b.y() - a.y() * b.x()};
}

// The general rotor model: any geometry, and with kAero / kGround the aerodynamics and the ground
// effect (plant.h). `aero_out`, when not null, receives what the aerodynamics and the ground add
// (the log's columns); it is null (and its code dead) in the integrator's stages.
template <bool kAero, bool kGround, class GetTrig>
[[gnu::always_inline]] inline StateVector ModelDerivatives(
    const QuadrotorParams& P, const RotorGeometry& G, const PlantOptions& options,
    const StateVector& x, const PlantInput& u, GetTrig get_trig, PlantAeroOutputs* aero_out) {
  const ExternalEffects& fx = u.effects;
  const Vec4 omega = RotorSpeed(x);
  const Vec4 w_eff = fx.rotor_effectiveness.cwiseProduct(omega.cwiseAbs2());
  const EulerTrig trig = get_trig();

  // Thrust F_i = eta_i K_t Omega_i^2, times the ground-effect factor k_i.
  Vec4 thrust = P.thrust_coeff * w_eff;
  Vec4 ground = Vec4::Ones();
  if constexpr (kGround) {
    // Height of hub i: p_z + (R r_i)_z - ground, with (R r)_z = -s_theta x + c_theta (s_phi y +
    // c_phi z).
    const double R = G.rotor_radius_m;
    const double floor = 0.5 * R;
    for (int i = 0; i < 4; ++i) {
      const double z_i = x[state_index::kPosition + 2] - G.ground_height_m - trig.st * G.r_B(i, 0) +
                         trig.ct * (trig.sf * G.r_B(i, 1) + trig.cf * G.r_B(i, 2));
      const double ratio = R / (4.0 * std::max(z_i, floor));
      ground[i] = 1.0 / (1.0 - ratio * ratio);
    }
    thrust = thrust.cwiseProduct(ground);
  }
  const double U1 = thrust.sum();
  // sum r_i x (F_i e3) = (sum y_i F_i, -sum x_i F_i, 0); yaw reaction sum s_i eta_i K_d Omega_i^2.
  Vec3 tau_B(G.r_B.col(1).dot(thrust), -G.r_B.col(0).dot(thrust),
             P.drag_coeff * G.directions.dot(w_eff));
  const Vec3 z_B_W = ThrustDirectionW(trig);
  Vec3 force_W = U1 * z_B_W + fx.force_W;

  if constexpr (kAero) {
    const Mat3 R = RotationZYX(trig);
    const Vec3 v_a = R.transpose() * (Vec3(Velocity(x)) - fx.wind_W);
    const Vec3 w_B = BodyRate(x);
    Vec3 aero_force = -v_a.norm() * G.frame_drag.cwiseProduct(v_a);
    Vec3 aero_moment = Vec3::Zero();
    for (int i = 0; i < 4; ++i) {
      const Vec3 r_i = G.r_B.row(i).transpose();
      const Vec3 v_i = v_a + Cross(w_B, r_i);
      // H-force, plus the translational lift along z_B (scaled like the rotor's thrust).
      const double lift =
          G.lift * (v_i.x() * v_i.x() + v_i.y() * v_i.y()) * fx.rotor_effectiveness[i] * ground[i];
      const Vec3 hub(-omega[i] * G.rotor_drag * v_i.x(), -omega[i] * G.rotor_drag * v_i.y(),
                     lift - omega[i] * G.inflow_drag * v_i.z());
      aero_force += hub;
      // Flapping: k_flap Omega_i (v_i x e3) = k_flap Omega_i (v_i,y, -v_i,x, 0).
      aero_moment += Cross(r_i, hub) +
                     Vec3(G.flapping * omega[i] * v_i.y(), -G.flapping * omega[i] * v_i.x(), 0.0);
    }
    force_W += R * aero_force;
    tau_B += aero_moment;
    if (aero_out != nullptr) {
      aero_out->force_B = aero_force;
      aero_out->moment_B = aero_moment;
    }
  }
  if (aero_out != nullptr) aero_out->ground_effect_factor = 0.25 * ground.sum();

  StateVector xdot;
  Position(xdot) = Velocity(x);
  const double m_true = P.mass_kg + fx.added_mass_kg;
  Velocity(xdot) = force_W / m_true - P.gravity_mps2 * Vec3::UnitZ();
  if (options.motor_lag) {
    RotorSpeed(xdot) = (u.rotor_speed_cmd - omega) / P.motor_time_constant_s;
  } else {
    RotorSpeed(xdot).setZero();
  }
  // Omega_r = -sum s_i Omega_i (a rotor spins about -s_i z_B).
  const Vec4 spin = -G.directions;
  AttitudeDerivatives(
      P, options, x, trig, tau_B + fx.torque_B, [&spin](const auto& o) { return spin.dot(o); },
      xdot);
  return xdot;
}

template <RotorModel M>
inline constexpr bool kHasAero = M == RotorModel::kAero || M == RotorModel::kAeroGround;
template <RotorModel M>
inline constexpr bool kHasGround = M == RotorModel::kGround || M == RotorModel::kAeroGround;

// The derivative of rotor model M.
template <RotorModel M, class GetTrig>
[[gnu::always_inline]] inline StateVector Derivatives(const QuadrotorPlant& plant,
                                                      const StateVector& x, const PlantInput& u,
                                                      GetTrig get_trig,
                                                      PlantAeroOutputs* aero_out = nullptr) {
  if constexpr (M == RotorModel::kPaper) {
    static_assert(M != RotorModel::kPaper, "the paper's model is in plant.cc");
  } else {
    return ModelDerivatives<kHasAero<M>, kHasGround<M>>(plant.params(), plant.geometry(),
                                                        plant.options(), x, u, get_trig, aero_out);
  }
}

// Calls fn(std::integral_constant<RotorModel, M>{}) for the plant's rotor model.
template <class Fn>
decltype(auto) WithRotorModel(RotorModel model, Fn&& fn) {
  switch (model) {
    case RotorModel::kPaper:  // not this file's (plant.cc keeps it); treated as kGeometry
    case RotorModel::kGeometry:
      return fn(std::integral_constant<RotorModel, RotorModel::kGeometry>{});
    case RotorModel::kAero:
      return fn(std::integral_constant<RotorModel, RotorModel::kAero>{});
    case RotorModel::kGround:
      return fn(std::integral_constant<RotorModel, RotorModel::kGround>{});
    case RotorModel::kAeroGround:
      return fn(std::integral_constant<RotorModel, RotorModel::kAeroGround>{});
  }
  return fn(std::integral_constant<RotorModel, RotorModel::kGeometry>{});
}

}  // namespace

// flatten: every call inside is inlined (without it GCC left Cross, RotationZYX, EulerTrigAfter
// and Eigen's small assignments out of line here: 5184 instructions per aero step, 2200 with it).
[[gnu::flatten]] StateVector GeneralDerivatives(const QuadrotorPlant& plant, const StateVector& x,
                                                const PlantInput& u, const EulerTrig& trig,
                                                PlantAeroOutputs* aero_out) {
  if (aero_out != nullptr) {
    *aero_out = PlantAeroOutputs{};
    return WithRotorModel(plant.rotor_model(), [&](auto model) {
      return Derivatives<decltype(model)::value>(
          plant, x, u, [&trig] { return trig; }, aero_out);
    });
  }
  return WithRotorModel(plant.rotor_model(), [&](auto model) {
    return Derivatives<decltype(model)::value>(plant, x, u, [&trig] { return trig; });
  });
}

[[gnu::flatten]] PlantAeroOutputs GeneralAeroOutputs(const QuadrotorPlant& plant,
                                                     const StateVector& x, const PlantInput& u,
                                                     const EulerTrig& trig) {
  PlantAeroOutputs out;
  WithRotorModel(plant.rotor_model(), [&](auto model) {
    return Derivatives<decltype(model)::value>(
        plant, x, u, [&trig] { return trig; }, &out);
  });
  return out;
}

[[gnu::flatten]] void GeneralRk4Stages(const QuadrotorPlant& plant, StateVector& x,
                                       const PlantInput& u, double h, const StateVector& k1,
                                       const EulerTrig& trig) {
  WithRotorModel(plant.rotor_model(), [&](auto model) {
    Rk4Stages(
        [&](const StateVector& y, auto get_trig) {
          return Derivatives<decltype(model)::value>(plant, y, u, get_trig);
        },
        x, h, k1, trig);
  });
}

ChannelDisturbance GeneralChannelDisturbance(const StateVector& x, const StateVector& xdot,
                                             const QuadrotorParams& nominal,
                                             const EulerTrig& trig) {
  const Vec4 w = RotorSpeed(x).cwiseAbs2();
  const double kt = nominal.thrust_coeff;
  const Mat43 r = nominal.RotorPositionsB();
  const Vec4 f = kt * w;
  const Vec3 tau_B(r.col(1).dot(f), -r.col(0).dot(f),
                   nominal.drag_coeff * nominal.rotor_directions.dot(w));
  return ChannelDisturbanceOf(x, xdot, nominal, trig, kt * w.sum(), tau_B);
}

[[gnu::flatten]] void GeneralStepRk4(const QuadrotorPlant& plant, StateVector& x,
                                     const PlantInput& u, double h) {
  WithRotorModel(plant.rotor_model(), [&](auto model) {
    auto deriv = [&](const StateVector& y, auto get_trig) {
      return Derivatives<decltype(model)::value>(plant, y, u, get_trig);
    };
    const EulerTrig trig = CalcEulerTrig(Euler(x));
    Rk4Stages(deriv, x, h, deriv(x, [&trig] { return trig; }), trig);
  });
}

}  // namespace rotorlab::plant_internal
