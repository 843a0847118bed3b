// The six-channel observer bank (spec §10, §11.2): each kind routes the channels to the right
// observer, self-initialises, and estimates the disturbances of an ideal vehicle model.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rotorlab/core/rotation.h"
#include "rotorlab/estimation/acceleration.h"
#include "rotorlab/estimation/disturbance_observer_bank.h"

namespace rotorlab {
namespace {

constexpr double kG = 9.81;
constexpr double kOuter = 0.01, kInner = 0.002;

// A point mass under thrust along R(η) e3, gravity and a constant external acceleration, integrated
// exactly over each outer step (attitude held), plus Euler channels η̈ = f + u + d (exact ZOH).
struct ToyVehicle {
  Vec3 p = Vec3(0.0, 0.0, 1.0), v = Vec3::Zero();
  Vec3 eta = Vec3(0.05, -0.04, 0.3), eta_dot = Vec3::Zero();
  Vec3 d_trans = Vec3(0.3, -0.2, -0.7135);
  Vec3 d_rot = Vec3(0.5, -1.0, 0.2);
  double thrust_accel = kG;

  Vec3 acceleration() const {
    Vec3 a = thrust_accel * ThrustDirectionW(eta) + d_trans;
    a.z() -= kG;
    return a;
  }
  Vec3 specific_force_B() const {  // what the accelerometer reads
    return RotationZYX(eta).transpose() * (acceleration() + Vec3(0.0, 0.0, kG));
  }
  void StepTranslation(double h) {
    const Vec3 a = acceleration();
    p += h * v + 0.5 * h * h * a;
    v += h * a;
  }
  void StepAttitude(const Vec3& f, const Vec3& u, double h) {
    const Vec3 acc = f + u + d_rot;
    eta += h * eta_dot + 0.5 * h * h * acc;
    eta_dot += h * acc;
  }
};

ChannelDisturbance Fly(const ObserverParams& params, ToyVehicle& truth, double t_end) {
  DisturbanceObserverBank bank(params, kOuter, kInner, kG);
  const int inner_per_outer = static_cast<int>(std::round(kOuter / kInner));
  const int outer_steps = static_cast<int>(std::round(t_end / kOuter));
  for (int n = 0; n < outer_steps; ++n) {
    // A hover-like thrust that keeps z bounded, and attitude inputs that keep η small.
    truth.thrust_accel = (kG + 0.7135 - 2.0 * truth.v.z() - (truth.p.z() - 1.0)) /
                         (std::cos(truth.eta.x()) * std::cos(truth.eta.y()));
    bank.UpdatePosition({truth.p, truth.eta, truth.thrust_accel, truth.specific_force_B()}, kOuter);
    truth.StepTranslation(kOuter);  // attitude held over the outer step, as the observer assumes
    for (int i = 0; i < inner_per_outer; ++i) {
      const Vec3 f(0.01 * truth.eta_dot.y(), -0.02 * truth.eta_dot.x(), 0.0);
      const Vec3 u = -25.0 * (truth.eta - Vec3(0.05, -0.04, 0.3)) - 10.0 * truth.eta_dot;
      bank.UpdateAttitude(truth.eta, f, u, kInner);
      truth.StepAttitude(f, u, kInner);
    }
  }
  return bank.estimate();
}

TEST(ObserverBank, EsoEstimatesEveryChannelOfTheToyVehicle) {
  ToyVehicle truth;
  const ChannelDisturbance d = Fly(ObserverParams{}, truth, 15.0);
  // The attitude is nearly held, so the position channels see a constant disturbance.
  EXPECT_LT((d.translational - truth.d_trans).cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_LT((d.rotational - truth.d_rot).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(ObserverBank, AccelerationKindUsesTheAccelerometerForTranslation) {
  ToyVehicle truth;
  ObserverParams params;
  params.kind = ObserverKind::kAcceleration;
  const ChannelDisturbance d = Fly(params, truth, 15.0);
  EXPECT_LT((d.translational - truth.d_trans).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((d.rotational - truth.d_rot).cwiseAbs().maxCoeff(), 1e-6);
  DisturbanceObserverBank bank(params, kOuter, kInner, kG);
  EXPECT_FALSE(bank.position_eso(0).has_value());
  EXPECT_TRUE(bank.acceleration_observer().has_value());
  EXPECT_TRUE(bank.attitude_eso(2).has_value());
  EXPECT_TRUE(bank.attitude_eso(2)->params().wrap_angle);
  EXPECT_FALSE(bank.attitude_eso(0)->params().wrap_angle);
}

TEST(ObserverBank, NoneKindEstimatesZero) {
  ObserverParams params;
  params.kind = ObserverKind::kNone;
  params.attitude_bandwidth_radps = 500.0;  // not checked: nothing runs
  DisturbanceObserverBank bank(params, kOuter, kInner, kG);
  bank.UpdatePosition({Vec3::Ones(), Vec3::Zero(), 20.0, Vec3::Ones()}, kOuter);
  bank.UpdateAttitude(Vec3::Ones(), Vec3::Ones(), Vec3::Ones(), kInner);
  EXPECT_EQ(bank.estimate().translational, Vec3::Zero());
  EXPECT_EQ(bank.estimate().rotational, Vec3::Zero());
  EXPECT_FALSE(bank.position_initialized());
}

TEST(ObserverBank, InitialisesOnFirstUpdateAndHoversAtZero) {
  DisturbanceObserverBank bank(ObserverParams{}, kOuter, kInner, kG);
  EXPECT_FALSE(bank.position_initialized());
  const Vec3 p(1.0, -2.0, 3.0), eta(0.0, 0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    bank.UpdatePosition({p, eta, kG, Vec3(0.0, 0.0, kG)}, kOuter);
    bank.UpdateAttitude(eta, Vec3::Zero(), Vec3::Zero(), kInner);
  }
  EXPECT_TRUE(bank.position_initialized());
  EXPECT_TRUE(bank.attitude_initialized());
  EXPECT_DOUBLE_EQ(bank.position_eso(2)->z1(), p.z());
  EXPECT_LT(bank.estimate().translational.norm(), 1e-12);
  EXPECT_EQ(bank.estimate().rotational, Vec3::Zero());
  bank.Reset();
  EXPECT_FALSE(bank.position_initialized());
  EXPECT_FALSE(bank.attitude_initialized());
}

TEST(ObserverBank, EstimateRateIsBeta3TimesTheOutputError) {
  DisturbanceObserverBank bank(ObserverParams{}, kOuter, kInner, kG);
  bank.ResetPosition(Vec3::Zero());
  bank.UpdatePosition({Vec3(0.01, 0.0, 0.0), Vec3::Zero(), kG, Vec3::Zero()}, kOuter);
  EXPECT_DOUBLE_EQ(bank.estimate_rate().translational.x(), 64.0 * 0.01);
  EXPECT_DOUBLE_EQ(bank.estimate().translational.x(), kOuter * 64.0 * 0.01);
}

TEST(ObserverBank, RejectsInvalidParamsAndEulerStepsAboveTheLimit) {
  ObserverParams bad;
  bad.position_bandwidth_radps = -1.0;
  EXPECT_THROW(DisturbanceObserverBank(bad, kOuter, kInner), std::invalid_argument);
  ObserverParams fast;
  fast.attitude_bandwidth_radps = 60.0;  // 60 * 0.002 = 0.12 > 0.1
  EXPECT_THROW(DisturbanceObserverBank(fast, kOuter, kInner), std::invalid_argument);
  fast.discretisation = EsoDiscretisation::kZoh;
  EXPECT_NO_THROW(DisturbanceObserverBank(fast, kOuter, kInner));
  EXPECT_THROW(DisturbanceObserverBank(ObserverParams{}, 0.0, kInner), std::invalid_argument);
  EXPECT_THROW(DisturbanceObserverBank(ObserverParams{}, kOuter, kInner, std::nan("")),
               std::invalid_argument);
}

}  // namespace
}  // namespace rotorlab
