// Deterministic sources: step force (spec §14 M7), payload D3, rotor loss D4, sensor faults D6.
// Each is checked on the step grid t_n = n dt, at and around its switching times.

#include <gtest/gtest.h>

#include "rotorlab/disturbance/payload_disturbance.h"
#include "rotorlab/disturbance/rotor_loss_disturbance.h"
#include "rotorlab/disturbance/sensor_fault_disturbances.h"
#include "rotorlab/disturbance/step_force_disturbance.h"
#include "test_util.h"

namespace rotorlab {
namespace {

using disturbance_test::ApplyOnce;
using disturbance_test::HoverState;

constexpr double kDt = 0.001;

TEST(StepForce, ActsOverItsWindowOnly) {
  StepForceParams p;
  p.start_s = 2.0;
  p.end_s = 3.0;
  p.force_N = Vec3(1.0, -2.0, 0.5);
  p.torque_Nm = Vec3(0.01, 0.0, -0.02);
  StepForceDisturbance d(p);
  d.Reset(1);
  for (long long n = 0; n < 4000; ++n) {
    const ExternalEffects e = ApplyOnce(d, n * kDt, kDt, HoverState());
    const bool on = n >= 2000 && n < 3000;
    ASSERT_EQ(e.force_W, on ? p.force_N : Vec3::Zero()) << n;
    ASSERT_EQ(e.torque_B, on ? p.torque_Nm : Vec3::Zero()) << n;
    ASSERT_EQ(e.added_mass_kg, 0.0);
  }
  p.end_s.reset();
  StepForceDisturbance forever(p);
  EXPECT_EQ(ApplyOnce(forever, 1e4, kDt, HoverState()).force_W, p.force_N);
  EXPECT_EQ(forever.Clone()->name(), "step_force");
}

// Time accumulated by repeated addition lands just below the onset; the step must still switch.
TEST(StepForce, OnsetIsRobustToAccumulatedTime) {
  StepForceParams p;
  p.start_s = 0.3;
  p.force_N = Vec3(0.0, 0.0, 1.0);
  StepForceDisturbance d(p);
  double t = 0.0;
  int first_on = -1;
  for (int n = 0; n < 400; ++n, t += kDt) {
    if (first_on < 0 && ApplyOnce(d, t, kDt, HoverState()).force_W.z() != 0.0) first_on = n;
  }
  EXPECT_EQ(first_on, 300);
}

TEST(Payload, AddedMassFromStartUntilRelease) {
  PayloadParams p;
  p.added_mass_kg = 0.2;
  p.start_s = 4.0;
  p.release_s = 6.5;
  PayloadDisturbance d(p);
  d.Reset(0);
  for (long long n = 0; n < 8000; ++n) {
    const ExternalEffects e = ApplyOnce(d, n * kDt, kDt, HoverState());
    const bool on = n >= 4000 && n < 6500;
    ASSERT_EQ(e.added_mass_kg, on ? 0.2 : 0.0) << n;
    ASSERT_EQ(e.force_W, Vec3::Zero());
  }
  p.release_s.reset();
  PayloadDisturbance kept(p);
  EXPECT_EQ(ApplyOnce(kept, 100.0, kDt, HoverState()).added_mass_kg, 0.2);
  EXPECT_EQ(ApplyOnce(kept, 3.999, kDt, HoverState()).added_mass_kg, 0.0);
  // Two payloads add.
  ExternalEffects e;
  kept.Apply(50.0, kDt, HoverState(), e);
  kept.Apply(50.0, kDt, HoverState(), e);
  EXPECT_DOUBLE_EQ(e.added_mass_kg, 0.4);
}

TEST(RotorLoss, ScalesOnlyTheNamedRotor) {
  for (int rotor = 1; rotor <= 4; ++rotor) {
    RotorLossParams p;
    p.rotor = rotor;
    p.effectiveness = 0.8;
    p.start_s = 5.0;
    RotorLossDisturbance d(p);
    d.Reset(0);
    EXPECT_EQ(ApplyOnce(d, 4.999, kDt, HoverState()).rotor_effectiveness, Vec4::Ones());
    const Vec4 eta = ApplyOnce(d, 5.0, kDt, HoverState()).rotor_effectiveness;
    for (int i = 0; i < 4; ++i) EXPECT_EQ(eta[i], i == rotor - 1 ? 0.8 : 1.0) << rotor << i;
  }
  // Two losses on one rotor compound.
  RotorLossParams p;
  p.rotor = 3;
  p.effectiveness = 0.5;
  p.start_s = 0.0;
  RotorLossDisturbance d(p);
  ExternalEffects e;
  d.Apply(1.0, kDt, HoverState(), e);
  d.Apply(1.0, kDt, HoverState(), e);
  EXPECT_EQ(e.rotor_effectiveness, Vec4(1.0, 1.0, 0.25, 1.0));
  EXPECT_EQ(d.Clone()->name(), "rotor_loss");
}

TEST(GpsOutage, WindowIsHalfOpen) {
  GpsOutageParams p;
  p.start_s = 1.5;
  p.duration_s = 0.25;
  GpsOutageDisturbance d(p);
  d.Reset(0);
  for (long long n = 0; n < 3000; ++n) {
    const ExternalEffects e = ApplyOnce(d, n * kDt, kDt, HoverState());
    ASSERT_EQ(e.sensor_faults.gps_outage, n >= 1500 && n < 1750) << n;
    ASSERT_EQ(e.sensor_faults.accel_bias_B, Vec3::Zero());
  }
  // OR-ed: an outage never clears another source's outage.
  ExternalEffects e;
  e.sensor_faults.gps_outage = true;
  d.Apply(0.0, kDt, HoverState(), e);
  EXPECT_TRUE(e.sensor_faults.gps_outage);
  EXPECT_EQ(d.Clone()->name(), "gps_outage");
}

TEST(AccelBiasStep, BiasFromStart) {
  AccelBiasStepParams p;
  p.start_s = 2.0;
  p.bias_mps2 = Vec3(0.2, -0.1, 0.05);
  AccelBiasStepDisturbance d(p);
  d.Reset(0);
  for (long long n = 1990; n < 2010; ++n) {
    const ExternalEffects e = ApplyOnce(d, n * kDt, kDt, HoverState());
    ASSERT_EQ(e.sensor_faults.accel_bias_B, n >= 2000 ? p.bias_mps2 : Vec3::Zero()) << n;
    ASSERT_FALSE(e.sensor_faults.gps_outage);
    ASSERT_EQ(e.force_W, Vec3::Zero());
  }
  ExternalEffects e;
  e.sensor_faults.accel_bias_B = Vec3(1.0, 1.0, 1.0);
  d.Apply(3.0, kDt, HoverState(), e);
  EXPECT_EQ(e.sensor_faults.accel_bias_B, Vec3(1.2, 0.9, 1.05));
  EXPECT_EQ(d.Clone()->name(), "accel_bias_step");
}

}  // namespace
}  // namespace rotorlab
