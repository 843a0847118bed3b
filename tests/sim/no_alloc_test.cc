// The simulation step allocates nothing after construction (DEVELOPERS.md, issue 2).
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

void ExpectNoAllocationInSteps(const ScenarioParams& s) {
  auto controller = MakeScenarioController(s);
  Simulation sim(s, *controller);
  SimLog log(LogCapacity(s));
  for (int i = 0; i < 200 && sim.Step(log); ++i) {
  }
  testing::StartCountingAllocations();
  while (sim.Step(log)) {
  }
  EXPECT_EQ(testing::StopCountingAllocations(), 0) << "heap allocations inside Simulation::Step()";
  EXPECT_EQ(sim.status().exit, SimExit::kCompleted);
}

TEST(NoAllocation, CountingWorks) {
  testing::StartCountingAllocations();
  double* volatile p = new double(1.0);  // volatile: the new/delete pair must not be elided
  const long n = testing::StopCountingAllocations();
  delete p;
  EXPECT_EQ(n, 1);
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

TEST(NoAllocation, EveryRegisteredController) {
  for (const auto& entry : ControllerRegistry()) {
    SCOPED_TRACE(std::string(entry.name));
    ScenarioParams s;
    s.horizon_s = 4.0;
    s.disturbances = {PaperRandomParams{1.0}};
    s.controller = entry.defaults;
    ExpectNoAllocationInSteps(s);
  }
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
