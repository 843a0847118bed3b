#include "rotorlab/dynamics/plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "rotorlab/core/rotation.h"
#include "rotorlab/dynamics/mixer.h"

namespace rotorlab {
namespace {

using state_index::kBodyRate;
using state_index::kEuler;
using state_index::kVelocity;

// Rotor speeds that produce `command` exactly with healthy rotors (no clipping).
Vec4 SpeedsFor(const QuadrotorParams& p, double thrust, const Vec3& tau_B = Vec3::Zero()) {
  Command c;
  c.thrust_N = thrust;
  c.tau_B = tau_B;
  return Mixer(p).SquaredSpeeds(c).cwiseSqrt();
}

// Input that holds the rotors where they are.
PlantInput HoldRotors(const StateVector& x) {
  PlantInput u;
  u.rotor_speed_cmd = RotorSpeed(x);
  return u;
}

std::vector<PlantOptions> AllOptions() {
  return {{PlantModel::kFull, true},
          {PlantModel::kFull, false},
          {PlantModel::kDesign, true},
          {PlantModel::kDesign, false}};
}

// Twenty states (k = 0..19) away from hover in every component, tilts within +-0.6 rad.
StateVector VariedState(const QuadrotorPlant& plant, int k) {
  const QuadrotorParams& p = plant.params();
  StateVector x = plant.HoverState();
  Position(x) = Vec3(0.1 * k, -0.2, 1.0);
  Velocity(x) = Vec3(0.3, 0.05 * k, -0.1);
  Euler(x) = Vec3(0.07 * k - 0.6, 0.4 - 0.05 * k, 0.9 * k - 5.0);
  BodyRate(x) = Vec3(0.5, -0.3 + 0.02 * k, 0.8);
  RotorSpeed(x) = SpeedsFor(p, (0.8 + 0.02 * k) * p.hover_thrust_N(), Vec3(0.02, 0.01, -0.003));
  return x;
}

// T-M1: hover is an equilibrium of every model variant.
TEST(Plant, HoverIsEquilibrium) {
  for (const QuadrotorParams& p : {PaperAirframe(), RealisticAirframe()}) {
    for (const PlantOptions& o : AllOptions()) {
      const QuadrotorPlant plant(p, o);
      const StateVector x = plant.HoverState();
      EXPECT_EQ(Position(x), Vec3::Zero());
      EXPECT_EQ(RotorSpeed(x), Vec4::Constant(p.hover_rotor_speed()));
      const StateVector xdot = plant.CalcDerivatives(x, HoldRotors(x));
      EXPECT_LT(xdot.cwiseAbs().maxCoeff(), 1e-12) << p.name << " " << xdot.transpose();
    }
  }
}

// T-M3: pure inputs at zero rates, and the paper's B-matrix numbers (E10).
TEST(Plant, PureInputsGiveBMatrixAccelerations) {
  const QuadrotorParams p = PaperAirframe();
  const double mg = p.hover_thrust_N(), l = p.arm_length_m;
  const Vec3& J = p.inertia_kgm2;
  for (const PlantModel model : {PlantModel::kFull, PlantModel::kDesign}) {
    const QuadrotorPlant plant(p, {model, false});
    for (int axis = 0; axis < 3; ++axis) {
      const double U = 0.7;  // U2, U3 [N] or U4 [N m]
      Vec3 tau = Vec3::Zero();
      tau[axis] = axis < 2 ? l * U : U;
      StateVector x = plant.HoverState();
      RotorSpeed(x) = SpeedsFor(p, mg, tau);
      const StateVector xdot = plant.CalcDerivatives(x, HoldRotors(x));
      const double b = xdot[kBodyRate + axis] / U;
      const double expected = axis < 2 ? l / J[axis] : 1.0 / J[axis];
      EXPECT_NEAR(b, expected, 1e-12 * expected);
      EXPECT_NEAR(b, axis < 2 ? 3.834 : 8.333, 5e-4);
      for (int other = 0; other < 3; ++other) {
        if (other != axis) {
          EXPECT_NEAR(xdot[kBodyRate + other], 0.0, 1e-12);
        }
      }
      EXPECT_LT(Velocity(xdot).norm(), 1e-12);
    }
  }
}

// T-M4: free fall is a quadratic in t, which RK4 integrates exactly.
TEST(Plant, FreeFallIsExactUnderRk4) {
  for (const PlantOptions& o : AllOptions()) {
    const QuadrotorParams p = RealisticAirframe();
    const QuadrotorPlant plant(p, o);
    StateVector x = StateVector::Zero();
    const Vec3 p0(1.0, -2.0, 50.0), v0(0.5, -0.25, 2.0);
    Position(x) = p0;
    Velocity(x) = v0;
    const PlantInput u;  // rotors off, commanded off
    const double h = 1e-3;
    const int steps = 3000;
    for (int n = 0; n < steps; ++n) StepRk4(plant, x, u, h);
    const double t = steps * h;
    const Vec3 expected = p0 + v0 * t - 0.5 * p.gravity_mps2 * t * t * Vec3::UnitZ();
    // Only rounding remains (observed 8e-13 m and 2e-12 m/s after 3000 steps).
    EXPECT_LT((Position(x) - expected).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LT((Velocity(x) - (v0 - p.gravity_mps2 * t * Vec3::UnitZ())).cwiseAbs().maxCoeff(),
              1e-11);
    EXPECT_EQ(Euler(x), Vec3::Zero());
  }
}

// T-M5: held tilt theta with U1 = m g / cos(theta): level flight accelerating at g tan(theta).
TEST(Plant, ConstantTiltAcceleratesHorizontally) {
  const QuadrotorParams p = PaperAirframe();
  const double g = p.gravity_mps2;
  for (const PlantModel model : {PlantModel::kFull, PlantModel::kDesign}) {
    const QuadrotorPlant plant(p, {model, true});
    for (double tilt : {-0.5, -0.1, 0.2, 0.45}) {
      for (int axis : {0, 1}) {  // roll, then pitch
        StateVector x = StateVector::Zero();
        x[kEuler + axis] = tilt;
        RotorSpeed(x) = SpeedsFor(p, p.hover_thrust_N() / std::cos(tilt));
        const StateVector xdot = plant.CalcDerivatives(x, HoldRotors(x));
        // +theta -> +x; +phi -> -y (spec §0).
        const Vec3 expected =
            axis == 1 ? Vec3(g * std::tan(tilt), 0, 0) : Vec3(0, -g * std::tan(tilt), 0);
        EXPECT_LT((Velocity(xdot) - expected).norm(), 1e-12);
        EXPECT_LT(xdot.segment<10>(kEuler).norm(), 1e-12);

        // Integrated for 1 s: the attitude holds and the position is the exact parabola.
        const PlantInput u = HoldRotors(x);
        for (int n = 0; n < 1000; ++n) StepRk4(plant, x, u, 1e-3);
        EXPECT_NEAR(x[kEuler + axis], tilt, 1e-12);
        EXPECT_LT((Position(x) - 0.5 * expected).norm(), 1e-11);
      }
    }
  }
}

// T-M8: each rotor follows the first-order lag exactly up to RK4 error.
TEST(Plant, MotorLagIsFirstOrder) {
  const QuadrotorParams p = RealisticAirframe();
  const QuadrotorPlant plant(p, {PlantModel::kFull, true});
  const double tau = p.motor_time_constant_s;
  const Vec4 omega0(400.0, 520.0, 610.0, 480.0);
  PlantInput u;
  u.rotor_speed_cmd = Vec4(550.0, 450.0, 505.0, 600.0);
  auto max_error = [&](double h) {
    StateVector x = plant.HoverState();
    RotorSpeed(x) = omega0;
    double err = 0.0;
    const int steps = static_cast<int>(std::lround(5.0 * tau / h));
    for (int n = 1; n <= steps; ++n) {
      StepRk4(plant, x, u, h);
      const Vec4 exact = u.rotor_speed_cmd + (omega0 - u.rotor_speed_cmd) * std::exp(-n * h / tau);
      err = std::max(err, (RotorSpeed(x) - exact).cwiseAbs().maxCoeff());
    }
    return err;
  };
  const double scale = (omega0 - u.rotor_speed_cmd).cwiseAbs().maxCoeff();
  const double e1 = max_error(1e-3);
  EXPECT_LT(e1, 1e-7 * scale);
  // The error is RK4's: fourth order in h.
  const double ratio = max_error(2e-3) / e1;
  EXPECT_GT(ratio, 14.0);
  EXPECT_LT(ratio, 18.0);

  // Without lag the rotors do not move by themselves and ApplyInstantRotors sets them.
  const QuadrotorPlant instant(p, {PlantModel::kFull, false});
  StateVector x = instant.HoverState();
  EXPECT_EQ(RotorSpeed(instant.CalcDerivatives(x, u)), Vec4::Zero());
  ApplyInstantRotors(instant, x, u);
  EXPECT_EQ(RotorSpeed(x), u.rotor_speed_cmd);
  StateVector y = plant.HoverState();
  ApplyInstantRotors(plant, y, u);  // with lag: untouched
  EXPECT_EQ(RotorSpeed(y), Vec4::Constant(p.hover_rotor_speed()));
}

// T-M6: torque-free rigid body keeps its kinetic energy and world-frame angular momentum.
TEST(Plant, TorqueFreeSpinConservesEnergyAndMomentum) {
  QuadrotorParams p = PaperAirframe();
  p.inertia_kgm2 = Vec3(0.0652, 0.09, 0.12);  // asymmetric, obeys the triangle inequality
  p.rotor_inertia_kgm2 = 0.0;
  ASSERT_TRUE(p.Validate().empty());
  const QuadrotorPlant plant(p, {PlantModel::kFull, true});
  const Vec3& J = p.inertia_kgm2;
  StateVector x = StateVector::Zero();
  Euler(x) = Vec3(0.1, -0.2, 0.3);
  // Mostly about z_B so that pitch stays far from the Euler singularity over the run.
  BodyRate(x) = Vec3(0.07, -0.05, 0.6);
  const PlantInput u;  // rotors off: no thrust, no torque (gravity does not torque the body)
  auto energy = [&](const StateVector& s) {
    const Vec3 w = BodyRate(s);
    return 0.5 * w.dot(J.cwiseProduct(w));
  };
  auto momentum_W = [&](const StateVector& s) {
    return Vec3(RotationZYX(Euler(s)) * J.cwiseProduct(BodyRate(s)));
  };
  const double e0 = energy(x);
  const Vec3 L0 = momentum_W(x);
  double max_theta = 0.0, max_e = 0.0, max_l = 0.0;
  for (int n = 0; n < 10000; ++n) {
    StepRk4(plant, x, u, 1e-3);
    max_theta = std::max(max_theta, std::abs(x[kEuler + 1]));
    max_e = std::max(max_e, std::abs(energy(x) - e0) / e0);
    max_l = std::max(max_l, (momentum_W(x) - L0).norm() / L0.norm());
  }
  EXPECT_LT(max_theta, 1.0);
  EXPECT_LT(max_e, 1e-9);
  EXPECT_LT(max_l, 1e-9);
  // The body really tumbled: its body-frame rate direction moved.
  EXPECT_GT((BodyRate(x) - Vec3(0.07, -0.05, 0.6)).norm(), 0.01);
}

// T-M7: the design model matches the full model to second order in angles and rates.
TEST(Plant, DesignModelAgreesToSecondOrder) {
  const QuadrotorParams p = PaperAirframe();  // J_r = 0, the design model's assumption
  const QuadrotorPlant full(p, {PlantModel::kFull, true});
  const QuadrotorPlant design(p, {PlantModel::kDesign, true});
  const double deg = kPi / 180.0;
  const Vec3 eta0(5 * deg, -4 * deg, 3 * deg);
  const Vec3 w0(0.5, -0.4, 0.3);       // rad/s
  const Vec3 tau0(0.05, -0.03, 0.02);  // N m
  // Returns (kinematic error, Euler-acceleration error, translational error) at scale eps.
  auto errors = [&](double eps) {
    StateVector xf = StateVector::Zero();
    Euler(xf) = eps * eta0;
    BodyRate(xf) = eps * w0;
    Velocity(xf) = Vec3(1.0, -0.5, 0.2);
    RotorSpeed(xf) = SpeedsFor(p, p.hover_thrust_N(), eps * tau0);
    const PlantInput u = HoldRotors(xf);
    const StateVector df = full.CalcDerivatives(xf, u);
    // Same numbers read as Euler rates: eta' differs by (W - I) w = O(eps^2).
    const StateVector dd_same = design.CalcDerivatives(xf, u);
    const double kin = (Euler(df) - Euler(dd_same)).norm();
    // Physically matched design state: its rate slot holds the true Euler rates W w. The true
    // Euler acceleration is W w' + (dW/dt) w, dW/dt by a central difference along eta'.
    const Vec3 eta = Euler(xf);
    const Vec3 eta_dot = Euler(df);
    const double dt = 1e-6;
    const Mat3 W_dot =
        (EulerRateMatrix(eta + dt * eta_dot) - EulerRateMatrix(eta - dt * eta_dot)) / (2 * dt);
    const Vec3 eta_ddot = EulerRateMatrix(eta) * BodyRate(df) + W_dot * BodyRate(xf);
    StateVector xd = xf;
    BodyRate(xd) = eta_dot;
    const StateVector dd = design.CalcDerivatives(xd, u);
    const double acc = (BodyRate(dd) - eta_ddot).norm();
    const double trans =
        (Velocity(dd) - Velocity(df)).norm() + (Position(dd) - Position(df)).norm();
    return Vec3(kin, acc, trans);
  };
  const Vec3 e1 = errors(1.0), e2 = errors(0.5), e4 = errors(0.25);
  // Second order in (angles, rates): below (|eta| + |w|)^2 = 0.69 at eps = 1 (observed 0.047 and
  // 0.28; the Euler-acceleration error is dominated by rate products such as theta' r), and it
  // falls by 4 each time eps halves.
  const double second_order = std::pow(eta0.norm() + w0.norm(), 2);
  EXPECT_LT(e1[0], second_order);
  EXPECT_LT(e1[1], second_order);
  EXPECT_GT(e1[0], 1e-3);  // the check has something to measure
  EXPECT_GT(e1[1], 1e-3);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(e1[k] / e2[k], 4.0, 0.6) << k;
    EXPECT_NEAR(e2[k] / e4[k], 4.0, 0.4) << k;
  }
  EXPECT_LT(e1[2], 1e-15);  // translational part is the same equation
}

// Design model equations written out (spec §2.4), with an external torque.
TEST(Plant, DesignModelEquations) {
  const QuadrotorParams paper = PaperAirframe();
  {
    const Vec3& J = paper.inertia_kgm2;
    EXPECT_NEAR((J.y() - J.z()) / J.x(), -0.8405, 1e-4);  // a1
    EXPECT_NEAR((J.z() - J.x()) / J.y(), 0.8405, 1e-4);   // a2
    EXPECT_EQ((J.x() - J.y()) / J.z(), 0.0);              // a3
  }
  QuadrotorParams asymmetric = paper;
  asymmetric.inertia_kgm2 = Vec3(0.0652, 0.09, 0.12);
  for (const QuadrotorParams& p : {paper, asymmetric}) {
    const QuadrotorPlant design(p, {PlantModel::kDesign, false});
    const Vec3& J = p.inertia_kgm2;
    const double a1 = (J.y() - J.z()) / J.x(), a2 = (J.z() - J.x()) / J.y(),
                 a3 = (J.x() - J.y()) / J.z();
    StateVector x = StateVector::Zero();
    Euler(x) = Vec3(0.1, 0.2, -0.3);
    const Vec3 rates(0.3, -0.6, 0.9);
    BodyRate(x) = rates;
    const Vec3 U(0.4, -0.3, 0.2);  // (U2, U3, U4)
    const double l = p.arm_length_m;
    RotorSpeed(x) = SpeedsFor(p, p.hover_thrust_N(), Vec3(l * U[0], l * U[1], U[2]));
    PlantInput u = HoldRotors(x);
    u.effects.torque_B = Vec3(0.01, 0.02, -0.03);
    const StateVector xdot = design.CalcDerivatives(x, u);
    const Vec3& te = u.effects.torque_B;
    EXPECT_EQ(Euler(xdot), rates);
    EXPECT_NEAR(xdot[kBodyRate], a1 * rates[1] * rates[2] + l * U[0] / J.x() + te.x() / J.x(),
                1e-12);
    EXPECT_NEAR(xdot[kBodyRate + 1], a2 * rates[0] * rates[2] + l * U[1] / J.y() + te.y() / J.y(),
                1e-12);
    EXPECT_NEAR(xdot[kBodyRate + 2], a3 * rates[0] * rates[1] + U[2] / J.z() + te.z() / J.z(),
                1e-12);
  }
}

// Truth model equations written out (spec §2.3, expanded form) at a generic state.
TEST(Plant, FullModelEquations) {
  QuadrotorParams p = RealisticAirframe();
  p.inertia_kgm2 = Vec3(0.0652, 0.09, 0.12);
  const QuadrotorPlant plant(p, {PlantModel::kFull, true});
  const Vec3& J = p.inertia_kgm2;
  const double Jr = p.rotor_inertia_kgm2, l = p.arm_length_m;
  StateVector x = StateVector::Zero();
  Position(x) = Vec3(1, 2, 3);
  Velocity(x) = Vec3(0.4, -0.2, 0.1);
  Euler(x) = Vec3(0.3, -0.4, 2.0);
  const double P = 0.5, Q = -0.7, R = 0.9;
  BodyRate(x) = Vec3(P, Q, R);
  const Vec4 omega(530.0, 470.0, 515.0, 490.0);
  RotorSpeed(x) = omega;
  PlantInput u;
  u.rotor_speed_cmd = Vec4(540.0, 460.0, 500.0, 510.0);
  u.effects.force_W = Vec3(0.3, -0.6, 0.9);
  u.effects.torque_B = Vec3(0.01, -0.02, 0.03);
  u.effects.added_mass_kg = 0.1;
  const StateVector xdot = plant.CalcDerivatives(x, u);

  Vec4 F, Qd;
  for (int k = 0; k < 4; ++k) {
    F[k] = p.thrust_coeff * omega[k] * omega[k];
    Qd[k] = p.drag_coeff * omega[k] * omega[k];
  }
  const double U1 = F.sum(), U2 = F[3] - F[1], U3 = F[2] - F[0];
  const double U4 = -Qd[0] + Qd[1] - Qd[2] + Qd[3];
  const Vec4 omega_dot = (u.rotor_speed_cmd - omega) / p.motor_time_constant_s;
  const double wr = omega[0] - omega[1] + omega[2] - omega[3];
  const double wr_dot = omega_dot[0] - omega_dot[1] + omega_dot[2] - omega_dot[3];
  const Vec3& te = u.effects.torque_B;
  const double m = p.mass_kg + 0.1;

  EXPECT_EQ(Position(xdot), Velocity(x));
  const Vec3 a_W =
      (RotationZYX(Euler(x)) * Vec3(0, 0, U1) + u.effects.force_W) / m - Vec3(0, 0, p.gravity_mps2);
  EXPECT_LT((Velocity(xdot) - a_W).norm(), 1e-13);
  EXPECT_LT((Euler(xdot) - EulerRateMatrix(Euler(x)) * BodyRate(x)).norm(), 1e-14);
  EXPECT_NEAR(xdot[kBodyRate], (l * U2 + (J.y() - J.z()) * Q * R - Jr * Q * wr + te.x()) / J.x(),
              1e-12);
  EXPECT_NEAR(xdot[kBodyRate + 1],
              (l * U3 + (J.z() - J.x()) * P * R + Jr * P * wr + te.y()) / J.y(), 1e-12);
  EXPECT_NEAR(xdot[kBodyRate + 2], (U4 + (J.x() - J.y()) * P * Q - Jr * wr_dot + te.z()) / J.z(),
              1e-12);
  EXPECT_LT((RotorSpeed(xdot) - omega_dot).norm(), 1e-12);
}

// T-M9: accelerometer specific force.
TEST(Plant, SpecificForce) {
  const QuadrotorParams p = PaperAirframe();
  const QuadrotorPlant plant(p, {PlantModel::kFull, true});
  StateVector x = plant.HoverState();
  const Vec3 f_hover = plant.CalcSpecificForceB(x, plant.CalcDerivatives(x, HoldRotors(x)));
  EXPECT_LT((f_hover - Vec3(0, 0, p.gravity_mps2)).norm(), 1e-12);

  Euler(x) = Vec3(0.2, -0.3, 1.1);
  BodyRate(x) = Vec3(0.3, 0.1, -0.2);
  Velocity(x) = Vec3(2.0, -1.0, 0.5);
  const double U1 = 0.9 * p.hover_thrust_N();
  RotorSpeed(x) = SpeedsFor(p, U1, Vec3(0.1, -0.05, 0.02));
  PlantInput u = HoldRotors(x);
  u.effects.force_W = Vec3(3.0, -2.0, 1.5);
  u.effects.torque_B = Vec3(0.1, 0.2, 0.3);  // torques do not change the specific force
  for (double added : {0.0, 0.2}) {
    u.effects.added_mass_kg = added;
    const double m = p.mass_kg + added;
    const Vec3 f = plant.CalcSpecificForceB(x, plant.CalcDerivatives(x, u));
    const Vec3 expected =
        RotationZYX(Euler(x)).transpose() * u.effects.force_W / m + Vec3(0, 0, U1 / m);
    EXPECT_LT((f - expected).norm(), 1e-12);
  }
}

// External force is in W, torque in B.
TEST(Plant, ExternalForceAndTorqueFrames) {
  const QuadrotorParams p = RealisticAirframe();
  const QuadrotorPlant plant(p, {PlantModel::kFull, true});
  StateVector x = plant.HoverState();
  Euler(x) = Vec3(0.3, -0.2, 1.0);
  RotorSpeed(x).setZero();
  PlantInput u = HoldRotors(x);
  u.effects.force_W = Vec3(1.0, 2.0, 3.0);
  u.effects.torque_B = Vec3(0.01, -0.02, 0.03);
  const StateVector xdot = plant.CalcDerivatives(x, u);
  EXPECT_LT((Velocity(xdot) - (u.effects.force_W / p.mass_kg - Vec3(0, 0, p.gravity_mps2))).norm(),
            1e-14);
  EXPECT_LT((BodyRate(xdot) - u.effects.torque_B.cwiseQuotient(p.inertia_kgm2)).norm(), 1e-14);
}

// Gyroscopic terms: -w x (J_r Omega_r e3) = (-J_r q Omega_r, +J_r p Omega_r, 0) and -J_r Omega_r'.
TEST(Plant, GyroscopicTermsOfSpinningRotors) {
  const QuadrotorParams p = RealisticAirframe();
  ASSERT_GT(p.rotor_inertia_kgm2, 0.0);
  QuadrotorParams no_jr = p;
  no_jr.rotor_inertia_kgm2 = 0.0;
  const double Jr = p.rotor_inertia_kgm2;
  const Vec3& J = p.inertia_kgm2;
  StateVector x = StateVector::Zero();
  RotorSpeed(x) = Vec4(560.0, 450.0, 540.0, 470.0);
  const double omega_r = 560.0 - 450.0 + 540.0 - 470.0;
  BodyRate(x) = Vec3(0.8, 0.0, 0.0);
  {
    const PlantInput u = HoldRotors(x);  // Omega' = 0
    const StateVector a = QuadrotorPlant(p, {PlantModel::kFull, true}).CalcDerivatives(x, u);
    const StateVector b = QuadrotorPlant(no_jr, {PlantModel::kFull, true}).CalcDerivatives(x, u);
    const Vec3 diff = BodyRate(a) - BodyRate(b);
    EXPECT_NEAR(diff.y(), Jr * 0.8 * omega_r / J.y(), 1e-12);
    EXPECT_NEAR(diff.x(), 0.0, 1e-15);
    EXPECT_NEAR(diff.z(), 0.0, 1e-15);
    EXPECT_GT(diff.y(), 0.0);
  }
  BodyRate(x) = Vec3(0.0, 0.6, 0.0);
  {
    const PlantInput u = HoldRotors(x);
    const StateVector a = QuadrotorPlant(p, {PlantModel::kFull, true}).CalcDerivatives(x, u);
    const StateVector b = QuadrotorPlant(no_jr, {PlantModel::kFull, true}).CalcDerivatives(x, u);
    EXPECT_NEAR(a[kBodyRate] - b[kBodyRate], -Jr * 0.6 * omega_r / J.x(), 1e-12);
  }
  // Spinning rotors up produces the reaction torque -J_r Omega_r' about z_B.
  BodyRate(x).setZero();
  PlantInput u = HoldRotors(x);
  u.rotor_speed_cmd[0] += 20.0;  // Omega_1' = 20/tau_m
  const StateVector a = QuadrotorPlant(p, {PlantModel::kFull, true}).CalcDerivatives(x, u);
  const StateVector b = QuadrotorPlant(no_jr, {PlantModel::kFull, true}).CalcDerivatives(x, u);
  EXPECT_NEAR(a[kBodyRate + 2] - b[kBodyRate + 2], -Jr * (20.0 / p.motor_time_constant_s) / J.z(),
              1e-12);
  // Without lag Omega_r' = 0: no reaction.
  const StateVector c = QuadrotorPlant(p, {PlantModel::kFull, false}).CalcDerivatives(x, u);
  const StateVector d = QuadrotorPlant(no_jr, {PlantModel::kFull, false}).CalcDerivatives(x, u);
  EXPECT_EQ(c[kBodyRate + 2], d[kBodyRate + 2]);
  // The design model ignores J_r.
  BodyRate(x) = Vec3(0.8, 0.0, 0.0);
  const StateVector e = QuadrotorPlant(p, {PlantModel::kDesign, true}).CalcDerivatives(x, u);
  const StateVector f = QuadrotorPlant(no_jr, {PlantModel::kDesign, true}).CalcDerivatives(x, u);
  EXPECT_EQ(BodyRate(e), BodyRate(f));
}

// D3: payload at nominal hover thrust sinks at m g/(m + dm) - g.
TEST(Plant, PayloadClosedForm) {
  const QuadrotorParams p = PaperAirframe();
  const QuadrotorPlant plant(p, {PlantModel::kFull, true});
  StateVector x = plant.HoverState();
  PlantInput u = HoldRotors(x);
  u.effects.added_mass_kg = 0.2;
  const StateVector xdot = plant.CalcDerivatives(x, u);
  const double m = p.mass_kg, g = p.gravity_mps2;
  EXPECT_NEAR(xdot[kVelocity + 2], m * g / (m + 0.2) - g, 1e-12);
  EXPECT_NEAR(xdot[kVelocity + 2], -0.6651, 1e-4);
  EXPECT_LT(BodyRate(xdot).norm(), 1e-12);
}

// D4: rotor 1 at 80 % effectiveness, all rotors at hover speed.
TEST(Plant, RotorLossClosedForm) {
  for (const QuadrotorParams& p : {PaperAirframe(), RealisticAirframe()}) {
    const QuadrotorPlant plant(p, {PlantModel::kFull, true});
    StateVector x = plant.HoverState();
    PlantInput u = HoldRotors(x);
    const double eta = 0.8;
    u.effects.rotor_effectiveness = Vec4(eta, 1, 1, 1);
    const StateVector xdot = plant.CalcDerivatives(x, u);
    const double mg = p.hover_thrust_N(), g = p.gravity_mps2;
    const double c_tau = p.drag_coeff / p.thrust_coeff;
    const Vec3& J = p.inertia_kgm2;
    EXPECT_NEAR(xdot[kVelocity + 2], (3 + eta) / 4 * g - g, 1e-12);  // = -0.05 g
    EXPECT_NEAR(xdot[kBodyRate], 0.0, 1e-12);
    // Rotor 1 (+x_B) weaker: pitch up (tau_y = l (F3 - F1) > 0).
    EXPECT_NEAR(xdot[kBodyRate + 1], p.arm_length_m * (1 - eta) * mg / 4 / J.y(), 1e-10);
    // Less CCW drag from rotor 1: net yaw torque + c_tau (1 - eta) m g/4.
    EXPECT_NEAR(xdot[kBodyRate + 2], c_tau * (1 - eta) * mg / 4 / J.z(), 1e-10);
  }
}

// d_* closed forms of spec §13 (D4 re-trimmed hover and D3 payload hover).
TEST(Plant, ChannelDisturbanceClosedForms) {
  const QuadrotorParams p = PaperAirframe();
  const QuadrotorPlant plant(p, {PlantModel::kFull, true});
  const double mg = p.hover_thrust_N(), kt = p.thrust_coeff;
  {
    const double eta = 0.8;
    StateVector x = plant.HoverState();
    RotorSpeed(x) = Vec4(std::sqrt(mg / (4 * eta * kt)), std::sqrt(mg / (4 * kt)),
                         std::sqrt(mg / (4 * kt)), std::sqrt(mg / (4 * kt)));
    PlantInput u = HoldRotors(x);
    u.effects.rotor_effectiveness = Vec4(eta, 1, 1, 1);
    const StateVector xdot = plant.CalcDerivatives(x, u);
    EXPECT_LT(xdot.segment<6>(kVelocity).norm(), 1e-12);  // re-trimmed: a true equilibrium
    const ChannelDisturbance d = CalcChannelDisturbance(x, xdot, p);
    EXPECT_NEAR(d.rotational.x(), 0.0, 1e-12);
    EXPECT_NEAR(d.rotational.y(), 6.465, 1e-3);
    EXPECT_NEAR(d.rotational.z(), 4.756, 1e-3);
    EXPECT_NEAR(d.translational.z(), -0.613, 1e-3);
    EXPECT_NEAR(d.translational.x(), 0.0, 1e-12);
    EXPECT_NEAR(d.translational.y(), 0.0, 1e-12);
  }
  {
    StateVector x = plant.HoverState();
    RotorSpeed(x).setConstant(std::sqrt((p.mass_kg + 0.2) * p.gravity_mps2 / (4 * kt)));
    PlantInput u = HoldRotors(x);
    u.effects.added_mass_kg = 0.2;
    const StateVector xdot = plant.CalcDerivatives(x, u);
    const ChannelDisturbance d = CalcChannelDisturbance(x, xdot, p);
    EXPECT_NEAR(d.translational.z(), -p.gravity_mps2 * 0.2 / p.mass_kg, 1e-12);
    EXPECT_NEAR(d.translational.z(), -0.7135, 1e-4);
    EXPECT_LT(d.rotational.norm(), 1e-12);
  }
}

TEST(Plant, ChannelDisturbanceIsExternalEffectsOverNominalModel) {
  const QuadrotorParams p = PaperAirframe();
  const QuadrotorPlant plant(p, {PlantModel::kFull, true});
  StateVector x = plant.HoverState();
  Euler(x) = Vec3(0.1, -0.2, 0.4);
  BodyRate(x) = Vec3(0.5, -0.3, 0.8);  // gyroscopic w x Jw is in the nominal model: no d
  RotorSpeed(x) = SpeedsFor(p, 1.1 * p.hover_thrust_N(), Vec3(0.2, 0.1, -0.3));
  PlantInput u = HoldRotors(x);
  EXPECT_LT(CalcChannelDisturbance(x, plant.CalcDerivatives(x, u), p).translational.norm(), 1e-12);
  EXPECT_LT(CalcChannelDisturbance(x, plant.CalcDerivatives(x, u), p).rotational.norm(), 1e-12);
  u.effects.force_W = Vec3(1.0, -2.0, 0.5);
  u.effects.torque_B = Vec3(0.02, 0.01, -0.03);
  const ChannelDisturbance d = CalcChannelDisturbance(x, plant.CalcDerivatives(x, u), p);
  EXPECT_LT((d.translational - u.effects.force_W / p.mass_kg).norm(), 1e-12);
  EXPECT_LT((d.rotational - u.effects.torque_B.cwiseQuotient(p.inertia_kgm2)).norm(), 1e-12);
}

// The simulator evaluates the attitude's sin and cos once per step and hands them to the
// derivative, the specific force and the logged disturbance (issue 8): the same bits as each
// computing its own.
TEST(Plant, SharedTrigonometryGivesTheSameBits) {
  const QuadrotorParams p = PaperAirframe();
  QuadrotorParams nominal = p;
  nominal.mass_kg *= 1.1;
  for (const PlantOptions& options : AllOptions()) {
    const QuadrotorPlant plant(p, options);
    for (int k = 0; k < 20; ++k) {
      const StateVector x = VariedState(plant, k);
      PlantInput u = HoldRotors(x);
      u.rotor_speed_cmd *= 1.05;
      u.effects.force_W = Vec3(0.3, -0.1, 0.2);
      const EulerTrig trig = CalcEulerTrig(Euler(x));
      const StateVector xdot = plant.CalcDerivatives(x, u);
      EXPECT_EQ(plant.CalcDerivatives(x, u, trig), xdot);
      EXPECT_EQ(plant.CalcSpecificForceB(x, xdot, trig), plant.CalcSpecificForceB(x, xdot));
      EXPECT_EQ(plant.CalcSpecificForceB(x, xdot),
                Vec3(RotationZYX(Euler(x)).transpose() *
                     (Vec3(Velocity(xdot)) + p.gravity_mps2 * Vec3::UnitZ())));
      const ChannelDisturbance a = CalcChannelDisturbance(x, xdot, nominal, trig);
      const ChannelDisturbance b = CalcChannelDisturbance(x, xdot, nominal);
      EXPECT_EQ(a.translational, b.translational);
      EXPECT_EQ(a.rotational, b.rotational);
      StateVector y1 = x, y2 = x;
      StepRk4(plant, y1, u, 1e-3);
      StepRk4(plant, y2, u, 1e-3, xdot);
      EXPECT_EQ(y1, y2);
    }
  }
}

// StepRk4 against the textbook scheme built from CalcDerivatives alone: the later stages' attitude
// trigonometry comes from the first stage's by angle addition (EulerTrigAfter), so the two agree to
// rounding, including body rates fast enough to take the library path.
TEST(Plant, Rk4IsTheTextbookSchemeToRounding) {
  const QuadrotorParams p = PaperAirframe();
  for (const PlantOptions& options : AllOptions()) {
    const QuadrotorPlant plant(p, options);
    for (int k = 0; k < 40; ++k) {
      StateVector x = VariedState(plant, k % 20);
      // Then x 200, up to 200 rad/s: past kSmallAngleMaxRad for h/2 = 0.5 ms above 125 rad/s.
      if (k >= 20) BodyRate(x) *= 200.0;
      PlantInput u = HoldRotors(x);
      u.rotor_speed_cmd *= 1.05;
      const double h = 1e-3;
      const StateVector k1 = plant.CalcDerivatives(x, u);
      const StateVector k2 = plant.CalcDerivatives(x + 0.5 * h * k1, u);
      const StateVector k3 = plant.CalcDerivatives(x + 0.5 * h * k2, u);
      const StateVector k4 = plant.CalcDerivatives(x + h * k3, u);
      const StateVector textbook = x + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
      StateVector y = x;
      StepRk4(plant, y, u, h);
      for (int i = 0; i < kStateSize; ++i) {
        EXPECT_NEAR(y[i], textbook[i], 1e-15 * (1.0 + std::abs(textbook[i])))
            << "state " << i << ", case " << k;
      }
    }
  }
}

TEST(Plant, DivergenceReasons) {
  const QuadrotorPlant plant(PaperAirframe(), {});
  const StateVector hover = plant.HoverState();
  EXPECT_EQ(CheckDivergence(hover), DivergenceReason::kNone);
  StateVector x = hover;
  x[kEuler + 2] = 3.0;  // yaw is unbounded
  x[kEuler] = 1.49;
  Position(x) = Vec3(999.0, 0.0, 0.0);
  EXPECT_EQ(CheckDivergence(x), DivergenceReason::kNone);
  x = hover;
  x[kEuler] = 1.51;
  EXPECT_EQ(CheckDivergence(x), DivergenceReason::kTilt);
  x = hover;
  x[kEuler + 1] = -1.51;
  EXPECT_EQ(CheckDivergence(x), DivergenceReason::kTilt);
  x = hover;
  Position(x) = Vec3(600.0, -600.0, 600.0);
  EXPECT_EQ(CheckDivergence(x), DivergenceReason::kPosition);
  for (int i = 0; i < kStateSize; ++i) {
    x = hover;
    x[i] =
        i % 2 ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
    if (i != kEuler) x[kEuler] = 2.0;  // non-finite is reported before tilt
    EXPECT_EQ(CheckDivergence(x), DivergenceReason::kNonFinite) << i;
  }
  EXPECT_STREQ(DivergenceReasonName(DivergenceReason::kNone), "none");
  EXPECT_STREQ(DivergenceReasonName(DivergenceReason::kNonFinite), "non_finite_state");
  EXPECT_STREQ(DivergenceReasonName(DivergenceReason::kTilt), "tilt_exceeded");
  EXPECT_STREQ(DivergenceReasonName(DivergenceReason::kPosition), "position_exceeded");
}

}  // namespace
}  // namespace rotorlab
