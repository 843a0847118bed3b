// A plugin's controller, trajectory and disturbance keep the simulation step allocation-free
// (issue 14 §2): loaded with dlopen into a program linked against librotorlab.so, as the CLI
// loads them, and flown through both the scenario's loop and the step API.
#include <gtest/gtest.h>

#include <string>

#include "allocation_counter.h"
#include "rotorlab/rotorlab.h"

namespace rotorlab {
namespace {

ScenarioParams PluginScenario() {
  LoadPlugin(std::string(ROTORLAB_TEST_PLUGINS) + "/librotorlab_test_plugin.so");
  ScenarioParams s;
  s.horizon_s = 4.0;
  s.controller = ControllerConfig("test_scaled_pd");
  s.trajectory = TrajectoryConfig("test_line");
  s.disturbances = {DisturbanceConfig("test_push"), PaperRandomParams{1.0}};
  return s;
}

// The counter sees allocations made inside librotorlab.so and inside the plugin (the factory
// runs there), so a zero below means something.
TEST(PluginNoAllocation, CounterSeesLibraryAndPluginAllocations) {
  const ScenarioParams s = PluginScenario();
  testing::StartCountingAllocations();
  auto controller = MakeScenarioController(s);
  EXPECT_GT(testing::StopCountingAllocations(), 0);
}

TEST(PluginNoAllocation, TickWithPluginKinds) {
  const ScenarioParams s = PluginScenario();
  ASSERT_EQ(s.controller.name(), "test_scaled_pd");
  auto controller = MakeScenarioController(s);
  Simulation sim(s, *controller);
  SimLog log(LogCapacity(s));
  for (int i = 0; i < 200 && sim.Tick(log); ++i) {
  }
  testing::StartCountingAllocations();
  while (sim.Tick(log)) {
  }
  EXPECT_EQ(testing::StopCountingAllocations(), 0) << "heap allocations inside Simulation::Tick()";
  EXPECT_EQ(sim.status().exit, SimExit::kCompleted);
}

TEST(PluginNoAllocation, StepApiWithPluginKinds) {
  Simulation sim(PluginScenario());
  for (int i = 0; i < 20; ++i) sim.Step();
  testing::StartCountingAllocations();
  while (!sim.done()) sim.Step();
  EXPECT_EQ(testing::StopCountingAllocations(), 0) << "heap allocations inside Simulation::Step()";
}

}  // namespace
}  // namespace rotorlab
