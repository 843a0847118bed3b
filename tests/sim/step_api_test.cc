// The step API (simulator.h): the caller advances a scenario one control period at a time, letting
// the registered controller act or supplying the command. Driven with a built-in controller's own
// commands it must log exactly what Simulate() logs; Reset(seed) reruns bit for bit; bad commands
// are refused before anything is integrated.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/disturbance/disturbance_params.h"
#include "rotorlab/sim/simulator.h"
#include "sim_runs.h"

namespace rotorlab {
namespace {

bool SameLog(const SimLog& a, const SimLog& b) {
  return testing::BitwiseEqual(a, b);
}

// S1-like: estimator in the loop, the D1 disturbance, a short horizon.
ScenarioParams Helix(const char* controller, double horizon = 6.0) {
  ScenarioParams s;
  s.name = "step-api";
  s.horizon_s = horizon;
  s.controller = ControllerConfig(controller);
  PaperRandomParams d1;
  d1.start_s = 2.0;
  s.disturbances = {d1};
  return s;
}

SimLog Reference(const ScenarioParams& s, SimResult* result = nullptr) {
  return testing::SimulateToLog(s, result);
}

TEST(StepApi, RegisteredControllerGivesTheLogOfSimulate) {
  for (const char* name : {"dlsdf", "pid", "se3"}) {
    SCOPED_TRACE(name);
    const ScenarioParams s = Helix(name);
    SimResult expected;
    const SimLog reference = Reference(s, &expected);
    Simulation sim(s);
    int steps = 0;
    while (!sim.done()) {
      sim.Step();
      ++steps;
    }
    EXPECT_TRUE(SameLog(sim.log(), reference));
    const SimResult r = sim.Result();
    EXPECT_EQ(r.status.exit, expected.status.exit);
    EXPECT_EQ(r.inner_ticks, expected.inner_ticks);
    EXPECT_EQ(r.saturated_ticks, expected.saturated_ticks);
    EXPECT_EQ(r.controller_timing.calls, expected.controller_timing.calls);
    // One step per inner tick: 500 Hz over 6 s.
    EXPECT_EQ(steps, 3000);
  }
}

// The plant's aerodynamics, ground effect and battery act in the step API as in Simulate().
TEST(StepApi, AeroGroundEffectAndBatteryGiveTheLogOfSimulate) {
  ScenarioParams s = Helix("dlsdf");
  s.aero.enabled = true;
  s.ground_effect.enabled = true;
  s.battery.enabled = true;
  const SimLog reference = Reference(s);
  Simulation sim(s);
  while (!sim.done()) sim.Step();
  EXPECT_TRUE(SameLog(sim.log(), reference));
  EXPECT_NE(reference.at(3000, LogColumn::kAeroFx), 0.0);
  EXPECT_LT(reference.at(3000, LogColumn::kBatterySoc), 1.0);
  EXPECT_EQ(sim.observation().truth.battery_soc,
            reference.at(reference.rows() - 1, LogColumn::kBatterySoc));
}

TEST(StepApi, TheBatteryCapsRotorSpeedsAndItsEmptyingEndsTheRun) {
  ScenarioParams s = Helix("pd", 10.0);
  s.disturbances.clear();
  s.plant.motor_lag = false;  // the rotors at their command at once
  s.battery.enabled = true;
  s.battery.internal_resistance_ohm = 3.0;  // a hard sag under load
  s.battery.capacity_mAh = 5.0;             // empty within seconds at full power
  Simulation sim(s);
  EXPECT_TRUE(std::isfinite(sim.observation().truth.battery_voltage_V));
  const double omega_max = s.airframe.max_rotor_speed();
  const double v_full = s.battery.cell_count * s.battery.ocv_per_cell_V[10];
  int periods = 0;
  while (!sim.done()) {
    const Observation& obs = sim.StepRotorSpeeds(Vec4::Constant(omega_max));
    if (sim.done()) break;
    ++periods;
    // The command asks for the airframe's top speed; the sagging pack allows less.
    const double limit = omega_max * obs.truth.battery_voltage_V / v_full;
    EXPECT_LE(obs.truth.rotor_speed.maxCoeff(), limit * (1.0 + 1e-12));
    EXPECT_LT(obs.truth.rotor_speed.maxCoeff(), 0.95 * omega_max);
    ASSERT_LT(periods, 5000) << "the battery never emptied";
  }
  EXPECT_EQ(sim.status().exit, SimExit::kBatteryEmpty);
  EXPECT_GT(periods, 10);
  EXPECT_LT(sim.status().end_time_s, s.horizon_s);
  EXPECT_EQ(sim.Result().status.exit, SimExit::kBatteryEmpty);
}

TEST(StepApi, CallerSuppliedCommandsOfABuiltInGiveTheSameLog) {
  const ScenarioParams s = Helix("fsmc");
  const SimLog reference = Reference(s);
  auto mine = MakeScenarioController(s);  // the caller's own copy of the law
  Simulation sim(s);
  Observation obs = sim.observation();
  EXPECT_EQ(obs.control.t, 0.0);
  while (!sim.done()) obs = sim.Step(mine->Compute(obs.control));
  EXPECT_TRUE(SameLog(sim.log(), reference));
}

TEST(StepApi, ObservationCarriesTruthSensorsReferenceAndDhat) {
  ScenarioParams s = Helix("dlsdf", 3.0);
  Simulation sim(s);
  Observation obs = sim.observation();
  // At t = 0 the vehicle sits at the initial condition, the reference at the helix start.
  EXPECT_EQ(obs.truth.p_W, s.initial.position_m);
  EXPECT_NEAR(obs.control.ref.p_W.x(), 2.0, 1e-12);
  EXPECT_TRUE(obs.control.outer_tick);
  double last_t = -1.0;
  int outer = 0, steps = 0;
  bool saw_fix = false;
  while (!sim.done()) {
    EXPECT_GT(obs.control.t, last_t);
    last_t = obs.control.t;
    outer += obs.control.outer_tick ? 1 : 0;
    saw_fix |= obs.sensors.gps_valid;
    obs = sim.Step();
    ++steps;
  }
  // The outer loop is due every 5th inner tick (100 Hz of 500 Hz).
  EXPECT_EQ(outer * 5, steps);
  EXPECT_TRUE(saw_fix);
  // dlsdf's preset runs the LESO: after the disturbance's onset d̂ is not zero.
  EXPECT_GT(obs.control.dhat.translational.norm(), 0.0);
  // The estimate the controller saw tracks the truth to GPS accuracy.
  EXPECT_LT((obs.control.state.p_W - obs.truth.p_W).norm(), 0.5);
}

TEST(StepApi, ResetWithASeedRerunsBitForBit) {
  const ScenarioParams s = Helix("smc", 3.0);
  Simulation sim(s);
  auto run = [&](std::optional<std::uint64_t> seed) {
    sim.Reset(seed);
    while (!sim.done()) sim.Step();
    return sim.log();  // a copy
  };
  const SimLog first = run(7);
  const SimLog other = run(8);
  const SimLog again = run(7);
  EXPECT_TRUE(SameLog(first, again));
  EXPECT_FALSE(SameLog(first, other));  // the disturbance and sensor noise differ
  // Seed 7 through Reset equals a scenario written with seed 7.
  ScenarioParams seven = s;
  seven.seed = 7;
  EXPECT_TRUE(SameLog(first, Reference(seven)));
}

TEST(StepApi, HeldCommandsAndRotorSpeeds) {
  ScenarioParams s = Helix("pd", 1.0);
  s.disturbances.clear();
  s.initial.start_on_path = true;
  Simulation sim(s);
  // Hover thrust held for 100 periods (0.2 s): the vertical speed the run starts with (the helix
  // climbs at 0.1 m/s) stays, so z rises by 0.1 m/s x 0.2 s.
  const double hover = s.airframe.hover_thrust_N();
  const double z0 = sim.observation().truth.p_W.z();
  Observation obs = sim.Step(Command{hover, Vec3::Zero()}, 100);
  EXPECT_NEAR(obs.control.t, 0.2, 1e-12);
  EXPECT_NEAR(obs.truth.p_W.z(), z0 + 0.1 * 0.2, 1e-3);
  // Rotor speeds above the airframe's limit are clipped and reported.
  obs = sim.StepRotorSpeeds(Vec4::Constant(1e6));
  EXPECT_TRUE(sim.last_command_saturated());
  // Run out the horizon: the observation stays at the last tick.
  while (!sim.done()) sim.StepRotorSpeeds(Vec4::Constant(s.airframe.hover_rotor_speed()), 50);
  EXPECT_EQ(sim.status().exit, SimExit::kCompleted);
  const double t_end = sim.observation().control.t;
  sim.Step(Command{hover, Vec3::Zero()});
  EXPECT_EQ(sim.observation().control.t, t_end);
}

TEST(StepApi, NonFiniteCommandsAreRefusedAndNothingIsIntegrated) {
  Simulation sim(Helix("pd", 1.0));
  const double t0 = sim.observation().control.t;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sim.Step(Command{nan, Vec3::Zero()}), std::invalid_argument);
  EXPECT_THROW(sim.Step(Command{27.0, Vec3(0.0, std::numeric_limits<double>::infinity(), 0.0)}),
               std::invalid_argument);
  EXPECT_THROW(sim.StepRotorSpeeds(Vec4(1.0, nan, 1.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(sim.Step(Command{27.0, Vec3::Zero()}, 0), std::invalid_argument);
  EXPECT_EQ(sim.observation().control.t, t0);
  EXPECT_EQ(sim.log().rows(), 0u);
}

TEST(StepApi, IsOnlyForTheOwningConstructor) {
  const ScenarioParams s = Helix("pd", 1.0);
  auto controller = MakeScenarioController(s);
  Simulation sim(s, *controller);
  EXPECT_THROW(sim.Step(), std::logic_error);
  EXPECT_THROW(sim.Reset(std::optional<std::uint64_t>(3)), std::logic_error);
}

TEST(StepApi, WithoutALogTheRunIsTheSameAndHoldsNoHorizonBuffers) {
  const ScenarioParams s = Helix("dlsdf", 3.0);
  Simulation logged(s);
  Simulation bare(s, StepApiOptions{.keep_log = false});
  Command c;
  c.thrust_N = 27.0;
  c.tau_B = Vec3(1e-4, -2e-4, 0.0);
  while (!logged.done()) {
    const Observation& a = logged.Step(c, 5);
    const Observation& b = bare.Step(c, 5);
    ASSERT_EQ(std::memcmp(a.truth.p_W.data(), b.truth.p_W.data(), 3 * sizeof(double)), 0);
    ASSERT_EQ(std::memcmp(a.control.state.p_W.data(), b.control.state.p_W.data(), 24), 0);
    ASSERT_EQ(std::memcmp(a.control.dhat.rotational.data(), b.control.dhat.rotational.data(), 24),
              0);
  }
  EXPECT_TRUE(bare.done());
  EXPECT_EQ(logged.status().steps, bare.status().steps);
  EXPECT_GT(logged.log().rows(), 0u);
  EXPECT_EQ(bare.log().rows(), 0u);
  EXPECT_EQ(bare.log().capacity(), 0u);
  EXPECT_TRUE(bare.controller_times_ns().empty());
  bare.Reset(std::nullopt);
  EXPECT_FALSE(bare.done());
}

// A controller that reads the simulation flying it (SimulationAware): the true state at each call.
class TruthReader : public Controller, public SimulationAware {
 public:
  void AttachSimulation(const Simulation& simulation) override { sim_ = &simulation; }
  const Simulation* sim_ = nullptr;
  std::vector<std::pair<double, double>> seen;  // (t, true x) at each call
  int calls = 0;

 private:
  Command DoCompute(const ControlInput& in) override {
    seen.emplace_back(in.t, Position(sim_->state()).x());
    ++calls;
    Command c;
    c.thrust_N = 27.0;
    return c;
  }
  void DoReset() override {}
  std::unique_ptr<Controller> DoClone() const override {
    return std::make_unique<TruthReader>(*this);
  }
  std::string_view DoName() const override { return "truth_reader"; }
};

TEST(StepApi, SimulationAwareControllersAreAttached) {
  const ScenarioParams s = Helix("pd", 1.0);
  TruthReader reader;
  Simulation sim(s, reader);
  EXPECT_EQ(reader.sim_, &sim);
  SimLog log;
  log.Reserve(LogCapacity(s));
  while (sim.Tick(log)) {
  }
  ASSERT_EQ(reader.calls, 500);
  // The state it read is the logged true state of the same instant (log at 1 kHz).
  for (const auto& [t, x] : reader.seen) {
    ASSERT_EQ(x, log.at(static_cast<std::size_t>(std::llround(t * 1000.0)), LogColumn::kX)) << t;
  }
}

}  // namespace
}  // namespace rotorlab
