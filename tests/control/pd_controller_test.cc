#include "rotorlab/control/pd_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

TEST(CascadedPd, TiltIsCappedForAnyPositionError) {
  ControllerContext ctx;
  PdParams p;
  p.max_tilt_rad = 0.3;
  CascadedPdController c(p, ctx);
  ControlInput in;
  in.ref.p_W = Vec3(100.0, -50.0, 1.0);
  c.Compute(in);
  EXPECT_LE(TiltAngle(c.attitude_setpoint()), 0.3 + 1e-12);
}

TEST(CascadedPd, FeedForwardAccelerationTiltsTheSetpoint) {
  ControllerContext ctx;
  CascadedPdController c(PdParams{}, ctx);
  ControlInput in;
  in.ref.a_W = Vec3(1.0, 0.0, 0.0);
  c.Compute(in);
  EXPECT_NEAR(c.attitude_setpoint().y(), std::atan(1.0 / ctx.model.gravity_mps2), 1e-12);
}

TEST(CascadedPd, DisturbanceEstimateIsCancelled) {
  // A known upward disturbance of 1 m/s^2 lowers the thrust by m * 1 at hover.
  ControllerContext ctx;
  CascadedPdController c(PdParams{}, ctx);
  ControlInput in;
  in.dhat.translational = Vec3(0, 0, 1.0);
  const Command cmd = c.Compute(in);
  EXPECT_NEAR(cmd.thrust_N, ctx.model.mass_kg * (ctx.model.gravity_mps2 - 1.0), 1e-12);
}

TEST(CascadedPd, OuterLoopHoldsBetweenOuterTicks) {
  ControllerContext ctx;
  CascadedPdController c(PdParams{}, ctx);
  ControlInput in;
  in.ref.p_W = Vec3(0.2, 0, 0);
  c.Compute(in);
  const Vec3 setpoint = c.attitude_setpoint();
  in.outer_tick = false;
  in.ref.p_W = Vec3(-5, 0, 0);
  c.Compute(in);
  EXPECT_EQ(c.attitude_setpoint(), setpoint);
}

}  // namespace
}  // namespace rotorlab
