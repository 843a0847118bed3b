// Properties of the fixed-step RK4 integrator on the full plant (spec §2.5): fourth-order
// convergence, and agreement with an independent adaptive integrator (Boost.Odeint dopri5).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "rotorlab/core/rotation.h"
#include "rotorlab/dynamics/plant.h"

namespace rotorlab {
namespace {

using state_index::kEuler;

// A tilted, rotating, off-trim state with rotors away from their command (motor lag active).
StateVector ManoeuvreStart(const QuadrotorParams& p) {
  StateVector x = StateVector::Zero();
  Position(x) = Vec3(1.0, -2.0, 3.0);
  Velocity(x) = Vec3(1.0, 0.5, -0.2);
  Euler(x) = Vec3(0.2, -0.15, 0.3);
  BodyRate(x) = Vec3(0.5, -0.3, 0.2);
  RotorSpeed(x) = p.hover_rotor_speed() * Vec4(0.9, 1.05, 1.1, 0.95);
  return x;
}

StateVector Integrate(const QuadrotorPlant& plant, StateVector x, const PlantInput& u, double t_end,
                      int steps) {
  const double h = t_end / steps;
  for (int n = 0; n < steps; ++n) StepRk4(plant, x, u, h);
  return x;
}

// Error norm that weights every component by its natural scale.
double ScaledNorm(const StateVector& d, const QuadrotorParams& p) {
  StateVector s = d;
  RotorSpeed(s) /= p.hover_rotor_speed();
  return s.norm();
}

TEST(Rk4Property, FourthOrderConvergence) {
  for (const QuadrotorParams& p : {PaperAirframe(), RealisticAirframe()}) {
    const QuadrotorPlant plant(p, {PlantModel::kFull, true});
    const StateVector x0 = ManoeuvreStart(p);
    PlantInput u;
    u.rotor_speed_cmd = p.hover_rotor_speed() * Vec4(1.02, 0.98, 1.01, 0.99);
    u.effects.force_W = Vec3(0.5, -0.3, 0.2);
    u.effects.torque_B = Vec3(0.01, -0.02, 0.005);
    const double T = 0.4;  // one held-input interval, integrated with h, h/2, h/4
    const StateVector x1 = Integrate(plant, x0, u, T, 100);   // 4 ms
    const StateVector x2 = Integrate(plant, x0, u, T, 200);   // 2 ms
    const StateVector x4 = Integrate(plant, x0, u, T, 400);   // 1 ms
    const StateVector xr = Integrate(plant, x0, u, T, 6400);  // reference
    const double e1 = ScaledNorm(x1 - xr, p), e2 = ScaledNorm(x2 - xr, p),
                 e4 = ScaledNorm(x4 - xr, p);
    EXPECT_GT(e1 / e2, 14.0) << p.name << " e = " << e1 << " " << e2 << " " << e4;
    EXPECT_LT(e1 / e2, 18.0) << p.name;
    EXPECT_GT(e2 / e4, 14.0) << p.name;
    EXPECT_LT(e2 / e4, 18.0) << p.name;
    // The manoeuvre is nontrivial: the state moved well away from its start.
    EXPECT_GT((Euler(xr) - Euler(x0)).norm(), 0.05);
  }
}

using OdeState = std::array<double, kStateSize>;

struct OdeSystem {
  const QuadrotorPlant* plant;
  const PlantInput* input;
  void operator()(const OdeState& x, OdeState& dxdt, double /*t*/) const {
    Eigen::Map<StateVector>(dxdt.data()) =
        plant->CalcDerivatives(Eigen::Map<const StateVector>(x.data()), *input);
  }
};

// Rotor commands of a gentle open-loop flight: collective and differential sinusoids around hover,
// cosines so that the attitude stays bounded rather than drifting.
Vec4 FlightCommand(const QuadrotorParams& p, double t) {
  const double wh = p.hover_rotor_speed();
  const double collective = 0.002 * std::sin(2 * kPi * 0.3 * t);
  const double roll = 0.002 * std::cos(2 * kPi * 0.5 * t);
  const double pitch = 0.002 * std::cos(2 * kPi * 0.7 * t + 0.3);
  const double yaw = 0.005 * std::cos(2 * kPi * 0.2 * t);
  return wh * Vec4(1 + collective - pitch - yaw, 1 + collective - roll + yaw,
                   1 + collective + pitch - yaw, 1 + collective + roll + yaw);
}

TEST(Rk4Property, MatchesOdeintDopri5OnPiecewiseHeldFlight) {
  namespace odeint = boost::numeric::odeint;
  const QuadrotorParams p = RealisticAirframe();
  ASSERT_GT(p.rotor_inertia_kgm2, 0.0);
  const QuadrotorPlant plant(p, {PlantModel::kFull, true});
  StateVector x = plant.HoverState();
  OdeState y;
  Eigen::Map<StateVector>(y.data()) = x;
  PlantInput u;
  u.effects.force_W = Vec3(0.3, -0.2, 0.1);
  const OdeSystem system{&plant, &u};
  auto stepper = odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<OdeState>());
  const double h = 1e-3;
  const int steps = 10000;  // 10 s
  // Our RK4 again with 10 substeps per held interval: its truncation error is 10^4 times smaller,
  // so it must agree with dopri5 far more closely than the 1-ms RK4 does.
  StateVector x_fine = x;
  double max_tilt = 0.0, max_pos = 0.0, max_att = 0.0, max_rate = 0.0, max_rotor = 0.0;
  double max_fine = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double t = n * h;
    u.rotor_speed_cmd = FlightCommand(p, t);
    StepRk4(plant, x, u, h);
    for (int k = 0; k < 10; ++k) StepRk4(plant, x_fine, u, h / 10);
    odeint::integrate_adaptive(stepper, system, y, t, t + h, h / 4);
    const Eigen::Map<const StateVector> ref(y.data());
    max_pos = std::max(max_pos,
                       (Position(x) - Position(ref)).norm() + (Velocity(x) - Velocity(ref)).norm());
    max_att = std::max(max_att, (Euler(x) - Euler(ref)).norm());
    max_rate = std::max(max_rate, (BodyRate(x) - BodyRate(ref)).norm());
    max_rotor =
        std::max(max_rotor, (RotorSpeed(x) - RotorSpeed(ref)).norm() / p.hover_rotor_speed());
    max_fine = std::max(max_fine, ScaledNorm(x_fine - ref, p));
    max_tilt = std::max(max_tilt, TiltAngle(Euler(x)));
  }
  // A sane flight that still exercised attitude, position and the gyroscopic terms.
  EXPECT_LT(max_tilt, 0.3);
  EXPECT_GT(max_tilt, 0.05);
  EXPECT_LT(Position(x).norm(), 50.0);
  EXPECT_GT(Position(x).norm(), 1.0);
  EXPECT_EQ(CheckDivergence(x), DivergenceReason::kNone);
  // Observed (realistic airframe, 1-ms RK4): pos+vel 2.3e-9 m, euler 1.4e-11 rad, rates 8.6e-11
  // rad/s, rotors 1.5e-10 relative; the 0.1-ms RK4 is ~1e-11 away.
  EXPECT_LT(max_pos, 1e-8);
  EXPECT_LT(max_att, 1e-9);
  EXPECT_LT(max_rate, 1e-9);
  EXPECT_LT(max_rotor, 1e-9);
  EXPECT_LT(max_fine, 5e-10);
  EXPECT_LT(max_fine, 0.1 * (max_pos + max_rotor));
}

}  // namespace
}  // namespace rotorlab
