// Whole-run benchmarks (issue 8): Simulate() of the embedded S1 over its 100-s horizon for each
// paper preset and each baseline (target for dlsdf: ≥ 2,000× real time, ≤ 50 ms per run), the
// same with ScoreRun() added and ScoreRun() alone, and the heap allocations of the step after
// warm-up (target 0; tests/sim/no_alloc_test.cc is the test that keeps it).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bench_support.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/experiment/run_scoring.h"
#include "rotorlab/sim/simulator.h"

#if ROTORLAB_BENCH_COUNT_ALLOCATIONS
#include "allocation_counter.h"
#endif

namespace rotorlab::bench {
namespace {

// Simulated seconds per wall second over the timed iterations. A diverged run counts only the
// time it simulated, so a controller that falls over early cannot look fast.
void SetRealTimeFactor(benchmark::State& state, double simulated_s) {
  state.counters["real_time_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}

void LabelExit(benchmark::State& state, const SimResult& result) {
  if (result.status.exit != SimExit::kCompleted) {
    state.SetLabel(std::string(SimExitName(result.status.exit)) + " at " +
                   std::to_string(result.status.end_time_s) + " s");
  }
}

// The log (1 kHz, 53 columns) is allocated once outside the timed loop; Simulate() reserves it
// again each run, which reuses the storage and only refills it with zeros.
void BM_S1Run(benchmark::State& state, std::string_view name) {
  const ScenarioParams s = S1Scenario(name);
  auto controller = MakeScenarioController(s);
  SimLog log(LogCapacity(s));
  SimResult result;
  double simulated_s = 0.0;
  for (auto _ : state) {
    result = Simulate(s, *controller, log);
    benchmark::DoNotOptimize(result);
    simulated_s += result.status.end_time_s;
  }
  SetRealTimeFactor(state, simulated_s);
  // The simulator's own measurement of Compute() inside the loop (steady_clock per call).
  state.counters["controller_mean_ns"] = 1e3 * result.controller_timing.mean_us;
  LabelExit(state, result);
}
#define ROTORLAB_S1_RUN(name) \
  BENCHMARK_CAPTURE(BM_S1Run, name, #name)->Unit(benchmark::kMillisecond)->UseRealTime()
ROTORLAB_S1_RUN(smc);
ROTORLAB_S1_RUN(fsmc);
ROTORLAB_S1_RUN(dlsdf);
ROTORLAB_S1_RUN(pd);
ROTORLAB_S1_RUN(pid);
ROTORLAB_S1_RUN(lqr);
ROTORLAB_S1_RUN(se3);
ROTORLAB_S1_RUN(stsmc);
#undef ROTORLAB_S1_RUN

// The part of BM_S1Run that is not the loop: Simulate() re-zeroes the whole preallocated log (62
// columns x 100,002 rows, 50 MB) before each run.
void BM_S1LogRefill(benchmark::State& state) {
  const ScenarioParams s = S1Scenario("dlsdf");
  SimLog log(LogCapacity(s));
  for (auto _ : state) {
    log.Reserve(LogCapacity(s));
    benchmark::DoNotOptimize(log.column(LogColumn::kT).data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_S1LogRefill)->Unit(benchmark::kMillisecond)->UseRealTime();

// What an experiment worker does per run (ExecuteRun): simulate, then score the log.
void BM_S1RunScored(benchmark::State& state, std::string_view name) {
  const ScenarioParams s = S1Scenario(name);
  auto controller = MakeScenarioController(s);
  SimLog log(LogCapacity(s));
  SimResult result;
  double simulated_s = 0.0;
  for (auto _ : state) {
    result = Simulate(s, *controller, log);
    std::vector<NamedMetric> metrics = ScoreRun(s, log);
    benchmark::DoNotOptimize(result);
    benchmark::DoNotOptimize(metrics);
    simulated_s += result.status.end_time_s;
  }
  SetRealTimeFactor(state, simulated_s);
  LabelExit(state, result);
}
BENCHMARK_CAPTURE(BM_S1RunScored, dlsdf, "dlsdf")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_S1Score(benchmark::State& state, std::string_view name) {
  const ScenarioParams s = S1Scenario(name);
  auto controller = MakeScenarioController(s);
  SimLog log(LogCapacity(s));
  const SimResult result = Simulate(s, *controller, log);
  for (auto _ : state) {
    std::vector<NamedMetric> metrics = ScoreRun(s, log);
    benchmark::DoNotOptimize(metrics);
  }
  LabelExit(state, result);
}
BENCHMARK_CAPTURE(BM_S1Score, dlsdf, "dlsdf")->Unit(benchmark::kMillisecond)->UseRealTime();

#if ROTORLAB_BENCH_COUNT_ALLOCATIONS
// Every preset and baseline: 200 steps of warm-up, then the rest of the 100-s run counted. One
// measurement (it counts, it does not time), so one iteration and one repetition.
void BM_S1StepAllocations(benchmark::State& state) {
  constexpr int kWarmupSteps = 200;
  long allocations = 0;
  std::int64_t counted_steps = 0;
  for (auto _ : state) {
    allocations = 0;
    counted_steps = 0;
    for (const auto& names : {std::span<const std::string_view>(kPaperControllers),
                              std::span<const std::string_view>(kBaselineControllers)}) {
      for (std::string_view name : names) {
        const ScenarioParams s = S1Scenario(name);
        auto controller = MakeScenarioController(s);
        Simulation sim(s, *controller);
        SimLog log(LogCapacity(s));
        for (int i = 0; i < kWarmupSteps && sim.Tick(log); ++i) {
        }
        std::int64_t steps = 0;
        testing::StartCountingAllocations();
        while (sim.Tick(log)) ++steps;
        allocations += testing::StopCountingAllocations();
        counted_steps += steps;
      }
    }
  }
  state.counters["allocations"] = static_cast<double>(allocations);
  state.counters["counted_steps"] = static_cast<double>(counted_steps);
}
BENCHMARK(BM_S1StepAllocations)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(1);
#endif

}  // namespace
}  // namespace rotorlab::bench
