// Plant and mixer micro benchmarks (issue 8): one RK4 step of the truth model (target ≤ 150 ns),
// one derivative evaluation (RK4 makes four) and one Mix() call, on states and commands recorded
// from a closed S1 loop.
#include <benchmark/benchmark.h>

#include <cstddef>

#include "bench_support.h"
#include "rotorlab/dynamics/mixer.h"
#include "rotorlab/dynamics/plant.h"

namespace rotorlab::bench {
namespace {

// The plant S1 integrates: the truth model with motor lag, on the true airframe.
QuadrotorPlant S1Plant(const ClosedLoopRecording& rec) {
  return QuadrotorPlant(rec.scenario.airframe, ResolvedPlantOptions(rec.scenario));
}

void BM_PlantRk4Step(benchmark::State& state) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  const QuadrotorPlant plant = S1Plant(rec);
  const std::size_t n = rec.states.size();
  std::size_t i = 0;
  for (auto _ : state) {
    StateVector x = rec.states[i];
    StepRk4(plant, x, rec.plant_inputs[i], rec.physics_dt_s);
    benchmark::DoNotOptimize(x);
    if (++i == n) i = 0;
  }
}
BENCHMARK(BM_PlantRk4Step);

void BM_PlantDerivatives(benchmark::State& state) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  const QuadrotorPlant plant = S1Plant(rec);
  const std::size_t n = rec.states.size();
  std::size_t i = 0;
  for (auto _ : state) {
    StateVector xdot = plant.CalcDerivatives(rec.states[i], rec.plant_inputs[i]);
    benchmark::DoNotOptimize(xdot);
    if (++i == n) i = 0;
  }
}
BENCHMARK(BM_PlantDerivatives);

void BM_Mixer(benchmark::State& state) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  const Mixer mixer(rec.scenario.airframe);
  const std::size_t n = rec.applied_commands.size();
  std::size_t i = 0;
  for (auto _ : state) {
    MixerOutput out = mixer.Mix(rec.applied_commands[i]);
    benchmark::DoNotOptimize(out);
    if (++i == n) i = 0;
  }
}
BENCHMARK(BM_Mixer);

}  // namespace
}  // namespace rotorlab::bench
