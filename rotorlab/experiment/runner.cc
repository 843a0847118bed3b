#include "rotorlab/experiment/runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include "rotorlab/experiment/run_scoring.h"

namespace rotorlab {

RunRecord ExecuteRun(const RunSpec& run, SimLog& log, const ControllerFactory& make_controller) {
  auto controller = make_controller ? make_controller(run) : MakeScenarioController(run.params);
  const SimResult result = Simulate(run.params, *controller, log);
  RunRecord record;
  record.index = run.index;
  record.scenario = run.scenario;
  record.controller = run.controller;
  record.seed = run.seed();
  record.exit = result.status.exit;
  record.reason = result.status.reason;
  record.end_time_s = result.status.end_time_s;
  record.metrics = ScoreRun(run.params, log);
  record.timing = result.controller_timing;
  record.wall_time_s = result.wall_time_s;
  return record;
}

std::vector<RunRecord> RunPlan(const ExperimentPlan& plan, const RunnerOptions& options,
                               const std::vector<bool>& skip, const RunDoneCallback& on_done) {
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (skip.empty() || !skip[i]) todo.push_back(i);
  }
  if (options.jobs > kMaxJobs) {
    throw std::invalid_argument(
        fmt::format("{} worker threads asked for; at most {}", options.jobs, kMaxJobs));
  }
  int jobs =
      options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::clamp(jobs, 1, std::max(1, static_cast<int>(todo.size())));

  std::mutex mutex;  // guards next, records, error, abandoned and the callback
  std::size_t next = 0;
  std::vector<RunRecord> records;
  records.reserve(todo.size());
  std::exception_ptr error;
  bool abandoned = false;  // a worker thread could not be started: no run starts any more

  auto worker = [&] {
    SimLog log;  // reused across this worker's runs: Simulate() reserves what each needs
    for (;;) {
      std::size_t run_index;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (error || abandoned || next >= todo.size()) return;
        if (options.stop && options.stop->load()) return;
        run_index = todo[next++];
      }
      try {
        RunRecord record = ExecuteRun(plan.runs[run_index], log, options.make_controller);
        const std::lock_guard<std::mutex> lock(mutex);
        if (on_done) on_done(record, log);
        records.push_back(std::move(record));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (options.on_error) {
          try {
            options.on_error(plan.runs[run_index], std::current_exception());
            continue;
          } catch (...) {
            // The callback itself failed: that stops the pool like any other error.
          }
        }
        if (!error) error = std::current_exception();
        return;
      }
    }
  };

  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    threads.reserve(static_cast<std::size_t>(jobs));
    std::string start_error;
    for (int j = 0; j < jobs; ++j) {
      try {
        threads.emplace_back(worker);
      } catch (const std::system_error& e) {
        // Joinable threads must be joined before `threads` goes (or std::terminate): stop the
        // ones started after their current run, join them, then report.
        const std::lock_guard<std::mutex> lock(mutex);
        abandoned = true;
        start_error =
            fmt::format("cannot start worker thread {} of {}: {}", j + 1, jobs, e.code().message());
        break;
      }
    }
    for (auto& t : threads) t.join();
    if (error) std::rethrow_exception(error);
    if (abandoned) throw ThreadStartError(start_error);
  }
  if (error) std::rethrow_exception(error);
  std::sort(records.begin(), records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  return records;
}

}  // namespace rotorlab
