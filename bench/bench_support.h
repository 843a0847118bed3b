#pragma once
// Shared set-up of the benchmark suite (issue 8, bench/README.md): the embedded S1 scenario with a
// chosen controller, and a recording of what one closed S1 loop fed to each piece, so that the
// micro benchmarks replay realistic inputs instead of one constant the compiler could fold.
// Set-up code only: nothing here is timed.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/control/controller.h"
#include "rotorlab/core/state.h"
#include "rotorlab/core/types.h"
#include "rotorlab/dynamics/plant.h"
#include "rotorlab/estimation/disturbance_observer_bank.h"
#include "rotorlab/estimation/position_estimator.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::bench {

// The paper's presets and the baselines, in the order the table lists them.
inline constexpr std::string_view kPaperControllers[] = {"smc", "fsmc", "dlsdf"};
inline constexpr std::string_view kBaselineControllers[] = {"pd", "pid", "lqr", "se3", "stsmc"};

// The built-in s1-paper scenario (parsed from the text compiled into the library, so the suite
// runs from any working directory) with `controller` at its registry defaults, then `overrides`
// ("dotted.key=value", as --set takes them).
ScenarioParams S1Scenario(std::string_view controller,
                          const std::vector<std::string>& overrides = {});

// The rotorlab CLI the memory benchmark runs as a child process: bench_main.cc sets it from
// --rotorlab_cli=PATH, by default the `rotorlab` next to the benchmark executable.
void SetCliPath(std::filesystem::path path);
const std::filesystem::path& CliPath();

// One outer tick of the position estimator: the world-frame acceleration it is propagated with
// and, when the GPS delivered a fix on that tick, the fix. The fix time is kept as its age at
// delivery, so a replay on an estimator whose clock has moved on still sees the same latency.
struct EstimatorTick {
  Vec3 a_W = Vec3::Zero();
  bool has_fix = false;
  Vec3 fix_p_W = Vec3::Zero();
  double fix_age_s = 0.0;
};

// One inner tick of the attitude observer, as the simulator computes its arguments.
struct AttitudeObserverTick {
  Vec3 euler_hat = Vec3::Zero();
  Vec3 f_att = Vec3::Zero();
  Vec3 u_mod_att = Vec3::Zero();
};

// What one closed loop gave each piece over a window of a run, plus the estimator and observers
// as they were at the start of the window (both copy by value and carry on identically).
struct ClosedLoopRecording {
  explicit ClosedLoopRecording(const Simulation& sim)
      : estimator(sim.estimator()), observers(sim.observers()) {}

  ScenarioParams scenario;
  double inner_dt_s = 0.0;
  double outer_dt_s = 0.0;
  double physics_dt_s = 0.0;
  double gravity_mps2 = 0.0;
  std::vector<ControlInput> control_inputs;    // every inner tick
  std::vector<Command> applied_commands;       // Û after every inner tick (the mixer's inputs)
  std::vector<StateVector> states;             // true state before every physics step
  std::vector<PlantInput> plant_inputs;        // what the next state's rotors and S1's force imply
  std::vector<EstimatorTick> estimator_ticks;  // every outer tick
  std::vector<PositionObserverInput> position_ticks;  // every outer tick
  std::vector<AttitudeObserverTick> attitude_ticks;   // every inner tick
  PositionEstimator estimator;
  DisturbanceObserverBank observers;
};

// The recorded window: 2 s from the disturbance's onset at 25 s, 1000 inner ticks.
inline constexpr double kRecordStartS = 25.0;
inline constexpr double kRecordWindowS = 2.0;

// Runs S1 with `controller` up to kRecordStartS and records the next kRecordWindowS. Computed
// once per controller and cached: a benchmark function is called several times per suite run.
const ClosedLoopRecording& S1Recording(std::string_view controller);

}  // namespace rotorlab::bench
