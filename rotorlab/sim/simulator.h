#pragma once
// The multi-rate closed loop (spec §5). One physics tick at t_n = n h runs, in this order:
//   1. disturbances and faults for [t_n, t_n+1) are sampled into ExternalEffects;
//   2. (sensors: issue 4) the controller sees the true state;
//   3./4. on an inner tick: reference, controller (its outer loop flagged on outer ticks), mixer;
//   5. on a log tick: one SimLog row (true state, reference, achieved U, rotor speeds, true d_*);
//   6. the plant is integrated to t_n+1 with RK4, inputs held.
// After each step the state is checked for divergence (spec §2.3); a diverged run stops with the
// reason and time and never logs a non-finite state. Everything is allocated in the constructor:
// Step() allocates nothing and does no I/O.

#include <cstdint>
#include <memory>
#include <vector>

#include "rotorlab/control/controller.h"
#include "rotorlab/core/external_effects.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/core/state.h"
#include "rotorlab/disturbance/disturbance.h"
#include "rotorlab/dynamics/mixer.h"
#include "rotorlab/dynamics/plant.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/trajectory/trajectory.h"

namespace rotorlab {

enum class SimExit { kRunning, kCompleted, kDiverged };
const char* SimExitName(SimExit exit);

struct SimStatus {
  SimExit exit = SimExit::kRunning;
  DivergenceReason reason = DivergenceReason::kNone;
  double end_time_s = 0.0;        // time of the last valid state
  std::int64_t steps = 0;         // physics steps taken
};

// Wall-clock cost of the controller's Compute(), excluding the first kWarmupCalls calls (spec M9).
// Non-deterministic by nature: reported, never part of the log.
struct ControllerTiming {
  static constexpr int kWarmupCalls = 100;
  std::int64_t calls = 0;          // timed calls
  double mean_us = 0.0;
  double p99_us = 0.0;
};

struct SimResult {
  SimStatus status;
  ControllerTiming controller_timing;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;   // simulated seconds per wall second
  std::int64_t inner_ticks = 0;
  std::int64_t saturated_ticks = 0;
};

// Rows a SimLog needs for the whole horizon (including the final sample at t = T).
std::size_t LogCapacity(const ScenarioParams& scenario);

class Simulation {
 public:
  // Validates nothing: call scenario.Validate() first (the config layer does). Builds the plant,
  // mixer, trajectory and disturbances and resets to t = 0.
  Simulation(const ScenarioParams& scenario, Controller& controller);

  // Back to t = 0: initial condition, disturbances reseeded, controller reset.
  void Reset();

  // One physics tick. Returns false once the run has ended (horizon reached or diverged); the final
  // sample at t = T is logged when the horizon is reached.
  bool Step(SimLog& log);

  const SimStatus& status() const { return status_; }
  const StateVector& state() const { return x_; }
  double time() const { return static_cast<double>(n_) * h_; }
  std::int64_t inner_ticks() const { return inner_ticks_; }
  std::int64_t saturated_ticks() const { return saturated_ticks_; }
  // Raw per-call controller times [ns], excluding warm-up (valid for timed calls only).
  const std::vector<double>& controller_times_ns() const { return controller_ns_; }
  std::int64_t timed_calls() const { return timed_calls_; }
  const QuadrotorParams& controller_model() const { return controller_model_; }

 private:
  void LogRow(SimLog& log, double t);

  ScenarioParams scenario_;
  Controller& controller_;
  QuadrotorParams controller_model_;
  QuadrotorPlant plant_;
  Mixer mixer_;
  std::unique_ptr<Trajectory> trajectory_;
  std::vector<std::unique_ptr<Disturbance>> disturbances_;

  double h_;
  std::int64_t total_steps_;
  int inner_every_, outer_every_, log_every_;

  StateVector x_;
  PlantInput input_;
  MixerOutput mix_;
  Reference ref_;
  std::int64_t n_ = 0;
  SimStatus status_;
  std::int64_t inner_ticks_ = 0;
  std::int64_t saturated_ticks_ = 0;
  std::int64_t compute_calls_ = 0;
  std::int64_t timed_calls_ = 0;
  std::vector<double> controller_ns_;
};

// The controller's context for a scenario: its airframe model (the nominal airframe under any D5
// mismatch) and the loop periods. One definition, used by the simulator and by every caller.
ControllerContext MakeControllerContext(const ScenarioParams& scenario);
// The scenario's controller, built from scenario.controller with MakeControllerContext().
std::unique_ptr<Controller> MakeScenarioController(const ScenarioParams& scenario);

// Runs the whole scenario into `log` (reserved here) and measures wall time and controller cost.
SimResult Simulate(const ScenarioParams& scenario, Controller& controller, SimLog& log);

}  // namespace rotorlab
