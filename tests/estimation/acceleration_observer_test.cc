// Acceleration-based observer, variant B (spec §10.2, T-E5): exact first-order step response,
// 90% at ln 10/ω_f, gravity cancellation, recovery of an external acceleration at any attitude.
#include "rotorlab/estimation/acceleration_observer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

constexpr double kG = 9.81;

TEST(AccelerationObserverTE5, StepIsExactFirstOrderAndReaches90PercentAtLn10OverOmega) {
  for (const double wf : {3.0, 5.0, 10.0}) {
    SCOPED_TRACE(wf);
    const double h = 0.01;
    AccelerationObserver obs({wf});
    const Vec3 d(0.4, -0.7, 1.2);
    double t90 = -1.0;
    for (int k = 1; k <= 300; ++k) {
      obs.UpdateRaw(d, h);
      const double t = k * h;
      const Vec3 expected = d * (1.0 - std::exp(-wf * t));
      ASSERT_LT((obs.d_hat_W() - expected).cwiseAbs().maxCoeff(), 1e-13) << "t = " << t;
      ASSERT_LT((obs.d_hat_rate_W() - wf * (d - obs.d_hat_W())).norm(), 1e-12);
      if (t90 < 0.0 && obs.d_hat_W().z() >= 0.9 * d.z()) t90 = t;
    }
    // The first sample at or after ln 10/ω_f.
    const double theory = std::log(10.0) / wf;
    EXPECT_GE(t90, theory - 1e-12);
    EXPECT_LT(t90, theory + h);
  }
}

TEST(AccelerationObserverTE5, GravityCancelsInHover) {
  AccelerationObserver obs({5.0});
  const double m = 2.75;
  for (int k = 0; k < 100; ++k) {
    obs.Update(Vec3(0.0, 0.0, 0.3), Vec3(0.0, 0.0, kG), m * kG / m, 0.01);  // any yaw
  }
  EXPECT_EQ(obs.d_raw_W(), Vec3::Zero());
  EXPECT_EQ(obs.d_hat_W(), Vec3::Zero());
}

// The accelerometer reads f_B = Rᵀ F_ext/m + (0, 0, U1/m) (T-M9), so d_raw = F_ext/m.
TEST(AccelerationObserverTE5, RawDisturbanceIsTheExternalAccelerationAtAnyAttitude) {
  const Vec3 a_ext(0.3, -0.5, -0.7135);
  for (const Vec3& euler : {Vec3(0.0, 0.0, 0.0), Vec3(0.4, -0.3, 2.0), Vec3(-0.5, 0.5, -3.0)}) {
    const double thrust_accel = 11.3;
    const Vec3 f_B = RotationZYX(euler).transpose() * a_ext + Vec3(0.0, 0.0, thrust_accel);
    EXPECT_LT((AccelerationObserver::RawDisturbance(euler, f_B, thrust_accel) - a_ext).norm(),
              1e-14);
  }
}

TEST(AccelerationObserverTE5, ResetClearsAndStepSizeMayChange) {
  AccelerationObserver obs({5.0});
  obs.UpdateRaw(Vec3::Ones(), 0.01);
  obs.Reset();
  EXPECT_EQ(obs.d_hat_W(), Vec3::Zero());
  EXPECT_EQ(obs.d_hat_rate_W(), Vec3::Zero());
  // Two half steps equal one full step for a held input (exact discretisation).
  AccelerationObserver a({5.0}), b({5.0});
  a.UpdateRaw(Vec3::Ones(), 0.01);
  b.UpdateRaw(Vec3::Ones(), 0.005);
  b.UpdateRaw(Vec3::Ones(), 0.005);
  EXPECT_LT((a.d_hat_W() - b.d_hat_W()).norm(), 1e-15);
}

TEST(AccelerationObserverTE5, RejectsNonPositiveBandwidth) {
  EXPECT_THROW(AccelerationObserver({0.0}), std::invalid_argument);
  EXPECT_THROW(AccelerationObserver({-5.0}), std::invalid_argument);
  EXPECT_THROW(AccelerationObserver({std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace rotorlab
