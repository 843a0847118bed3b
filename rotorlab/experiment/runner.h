#pragma once
// Executes an ExperimentPlan on a pool of threads. Each run is independent and deterministic
// (own controller, own Simulation, own seeded streams), so the records are identical whatever the
// number of threads; only the timing fields differ between executions. No file I/O here: the
// caller's callback writes results as runs finish.

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/metrics/run_metrics.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {

struct RunRecord {
  std::size_t index = 0;
  std::string scenario;
  std::string controller;
  std::uint64_t seed = 0;
  SimExit exit = SimExit::kRunning;
  DivergenceReason reason = DivergenceReason::kNone;
  double end_time_s = 0.0;
  std::vector<NamedMetric> metrics;  // MetricTable() order
  // Measured, not deterministic (spec M9): never part of metrics.csv.
  ControllerTiming timing;
  double wall_time_s = 0.0;

  // Ended before the horizon (diverged, or the battery emptied): its metrics describe a truncated
  // log, so statistics count it as a failure.
  bool diverged() const { return exit == SimExit::kDiverged || exit == SimExit::kBatteryEmpty; }
};

// Builds a run's controller on the thread that flies it (and destroys it there once the run is
// scored). The default is MakeScenarioController(run.params); the Python module supplies the
// controllers of its Python labels this way.
using ControllerFactory = std::function<std::unique_ptr<Controller>(const RunSpec& run)>;

// One run: simulate into `log` and score it (experiment/run_scoring.h). `make_controller` empty:
// the scenario's registered controller.
RunRecord ExecuteRun(const RunSpec& run, SimLog& log,
                     const ControllerFactory& make_controller = {});

// A run that threw instead of finishing (RunnerOptions::on_error).
using RunErrorCallback = std::function<void(const RunSpec& run, const std::exception_ptr& error)>;

struct RunnerOptions {
  int jobs = 0;  // worker threads; 0 = std::thread::hardware_concurrency()
  const std::atomic<bool>* stop = nullptr;  // when set, no new run starts; running runs finish
  ControllerFactory make_controller;        // empty: MakeScenarioController
  // Empty: the first run that throws stops the pool and RunPlan rethrows its exception. Set: a
  // run that throws is reported here (serialised with the done callback; it has no record) and
  // every other run still runs, so which runs finish does not depend on the thread count.
  RunErrorCallback on_error;
};

// Called once per finished run, never concurrently (the runner serialises the calls); `log` is
// the run's log, valid only during the call.
using RunDoneCallback = std::function<void(const RunRecord& record, const SimLog& log)>;

// The most worker threads RunPlan starts (RunnerOptions::jobs; the CLI's --jobs refuses more).
inline constexpr int kMaxJobs = 1024;

// A worker thread could not be started (std::thread threw: no memory for its stack, a process
// limit). The threads already started finished the runs they had begun and started no other, so
// every finished run went through the done callback: the plan is interrupted, not failed.
struct ThreadStartError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs every plan.runs[i] with !skip[i] (skip may be empty: run all). Returns the records of the
// runs executed, sorted by index. Exceptions from a run (a bug, not a divergence) stop the pool
// and are rethrown here after the workers have joined; a worker thread that cannot be started
// stops the pool the same way and throws ThreadStartError once the others have joined (never
// std::terminate). More than kMaxJobs jobs throws std::invalid_argument before any run starts.
std::vector<RunRecord> RunPlan(const ExperimentPlan& plan, const RunnerOptions& options,
                               const std::vector<bool>& skip, const RunDoneCallback& on_done);

}  // namespace rotorlab
