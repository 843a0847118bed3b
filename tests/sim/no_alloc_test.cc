// The simulation step allocates nothing after construction (DEVELOPERS.md, issue 2).
#include <atomic>
#include <cstdlib>
#include <new>
#include <gtest/gtest.h>

#include "rotorlab/sim/simulator.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace rotorlab {
namespace {

void ExpectNoAllocationInSteps(const ScenarioParams& s) {
  auto controller = MakeScenarioController(s);
  Simulation sim(s, *controller);
  SimLog log(LogCapacity(s));
  for (int i = 0; i < 200 && sim.Step(log); ++i) {
  }
  g_allocations = 0;
  g_counting = true;
  while (sim.Step(log)) {
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "heap allocations inside Simulation::Step()";
  EXPECT_EQ(sim.status().exit, SimExit::kCompleted);
}

TEST(NoAllocation, CountingWorks) {
  g_allocations = 0;
  g_counting = true;
  auto* p = new double(1.0);
  g_counting = false;
  delete p;
  EXPECT_EQ(g_allocations.load(), 1);
}

TEST(NoAllocation, StepWithEveryDisturbance) {
  ScenarioParams s;
  s.horizon_s = 12.0;
  PaperRandomParams d1 = PaperRandomYaw();
  d1.start_s = 1.0;
  WindParams wind;
  wind.start_s = 2.0;
  wind.gust_start_s = 3.0;
  wind.turbulence = TurbulenceModel::kDryden;
  s.disturbances = {d1, wind, PayloadParams{0.2, 4.0, 8.0}, RotorLossParams{2, 0.9, 5.0},
                    StepForceParams{6.0, 7.0, Vec3(0.1, 0, 0), Vec3(0, 0, 0.01)},
                    GpsOutageParams{6.0, 1.0}, AccelBiasStepParams{7.0, Vec3(0.1, 0, 0)},
                    ParameterMismatchParams{0.1, 0.0, 0.0, 0.0, 0.0}};
  ExpectNoAllocationInSteps(s);
}

TEST(NoAllocation, DesignModelWithoutMotorLag) {
  ScenarioParams s;
  s.horizon_s = 3.0;
  s.plant.model = PlantModel::kDesign;
  s.plant.motor_lag = false;
  ExpectNoAllocationInSteps(s);
}

}  // namespace
}  // namespace rotorlab
