// Fuzzy reaching laws and controller updates (issue 8): FLC₂ (target ≤ 15 ns) and FLC₁ (≤ 5 ns)
// per evaluation on a table of 1024 input pairs, and each controller's Compute() (the paper's
// presets ≤ 300 ns) replaying the 1000 ControlInputs its own closed S1 loop produced.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <random>
#include <string_view>

#include "bench_support.h"
#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::bench {
namespace {

constexpr std::size_t kFlcInputs = 1024;  // a power of two: the index wraps with a mask

struct FlcInput {
  double xi_sn = 0.0;
  double xi_o = 0.0;
  double g = 0.0;  // signed distance, FLC₁'s input
};

// Uniform over a little more than the universe, so the clipping paths are taken too; a fixed seed
// keeps every run of the suite on the same table.
const std::array<FlcInput, kFlcInputs>& FlcInputs() {
  static const std::array<FlcInput, kFlcInputs> table = [] {
    std::array<FlcInput, kFlcInputs> t{};
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> u(-1.2 * fuzzy::kUniverse, 1.2 * fuzzy::kUniverse);
    for (FlcInput& in : t) {
      in.xi_sn = u(rng);
      in.xi_o = u(rng);
      in.g = fuzzy::SignedDistance(in.xi_sn, in.xi_o);
    }
    return t;
  }();
  return table;
}

void BM_Flc2(benchmark::State& state) {
  const auto& table = FlcInputs();
  std::size_t i = 0;
  for (auto _ : state) {
    double out = fuzzy::EvaluateFlc2(table[i].xi_sn, table[i].xi_o);
    benchmark::DoNotOptimize(out);
    i = (i + 1) & (kFlcInputs - 1);
  }
}
BENCHMARK(BM_Flc2);

void BM_Flc1(benchmark::State& state) {
  const auto& table = FlcInputs();
  std::size_t i = 0;
  for (auto _ : state) {
    double out = fuzzy::EvaluateFlc1(table[i].g);
    benchmark::DoNotOptimize(out);
    i = (i + 1) & (kFlcInputs - 1);
  }
}
BENCHMARK(BM_Flc1);

// One Compute() of a fresh controller on the inputs its closed loop saw, in order, so integrators,
// command filters and observers' outputs evolve as in the run. The replay wraps every 1000 calls
// (one jump back in time; the laws use their fixed loop periods, not ControlInput::t).
void BM_ControllerUpdate(benchmark::State& state, std::string_view name) {
  const ClosedLoopRecording& rec = S1Recording(name);
  auto controller = MakeScenarioController(rec.scenario);
  const std::size_t n = rec.control_inputs.size();
  std::size_t i = 0;
  for (auto _ : state) {
    Command cmd = controller->Compute(rec.control_inputs[i]);
    benchmark::DoNotOptimize(cmd);
    if (++i == n) i = 0;
  }
}
BENCHMARK_CAPTURE(BM_ControllerUpdate, smc, "smc");
BENCHMARK_CAPTURE(BM_ControllerUpdate, fsmc, "fsmc");
BENCHMARK_CAPTURE(BM_ControllerUpdate, dlsdf, "dlsdf");
BENCHMARK_CAPTURE(BM_ControllerUpdate, pd, "pd");
BENCHMARK_CAPTURE(BM_ControllerUpdate, pid, "pid");
BENCHMARK_CAPTURE(BM_ControllerUpdate, lqr, "lqr");
BENCHMARK_CAPTURE(BM_ControllerUpdate, se3, "se3");
BENCHMARK_CAPTURE(BM_ControllerUpdate, stsmc, "stsmc");

}  // namespace
}  // namespace rotorlab::bench
