// Sample() is called every control tick: it must not allocate (architecture: no heap in the step).
// This binary links the allocation counter (it replaces the global operator new); it is kept
// apart from the other trajectory tests so the replacement affects nothing else.

#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.h"
#include "rotorlab/trajectory/trajectory.h"
#include "trajectory_test_util.h"


namespace rotorlab {
namespace {

TEST(TrajectorySample, DoesNotAllocate) {
  for (const auto& [label, params] : testing::AllKinds()) {
    const auto traj = MakeTrajectory(params);
    rotorlab::testing::StartCountingAllocations();
    double sink = 0.0;
    for (int i = 0; i < 1000; ++i) {
      const Reference r = traj->Sample(0.001 * i);
      sink += r.p_W.x() + r.s_W.y() + r.yaw;
    }
    EXPECT_EQ(rotorlab::testing::StopCountingAllocations(), 0) << label;
    EXPECT_TRUE(std::isfinite(sink)) << label;
  }
  // The counter works: a Clone() does allocate.
  const auto traj = MakeTrajectory(HelixParams{});
  rotorlab::testing::StartCountingAllocations();
  const auto copy = traj->Clone();
  EXPECT_GT(rotorlab::testing::StopCountingAllocations(), 0);
}

}  // namespace
}  // namespace rotorlab
