// Sample() is called every control tick: it must not allocate (architecture: no heap in the step).
// This binary replaces the global operator new to count allocations; it is kept apart from the
// other trajectory tests so the replacement affects nothing else.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "rotorlab/trajectory/trajectory.h"
#include "trajectory_test_util.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return ::operator new(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace rotorlab {
namespace {

TEST(TrajectorySample, DoesNotAllocate) {
  for (const auto& [label, params] : testing::AllKinds()) {
    const auto traj = MakeTrajectory(params);
    const long before = g_allocations.load();
    double sink = 0.0;
    for (int i = 0; i < 1000; ++i) {
      const Reference r = traj->Sample(0.001 * i);
      sink += r.p_W.x() + r.s_W.y() + r.yaw;
    }
    const long after = g_allocations.load();
    EXPECT_EQ(after - before, 0) << label;
    EXPECT_TRUE(std::isfinite(sink)) << label;
  }
  // The counter works: a Clone() does allocate.
  const auto traj = MakeTrajectory(HelixParams{});
  const long before = g_allocations.load();
  const auto copy = traj->Clone();
  EXPECT_GT(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace rotorlab
