// Plant and mixer micro benchmarks (issue 8): one RK4 step of the truth model (target ≤ 150 ns),
// one derivative evaluation (RK4 makes four) and one Mix() call, on states and commands recorded
// from a closed S1 loop. Issue 19: the same step with the general rotor model (x layout), with the
// aerodynamics on in a 3 m/s wind, and with the aerodynamics and ground effect on.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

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

// The S1 states stepped by `plant` with the recorded inputs plus a wind (the aerodynamics' only
// extra input).
void StepRecorded(benchmark::State& state, const QuadrotorPlant& plant, const Vec3& wind_W) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  std::vector<PlantInput> inputs = rec.plant_inputs;
  for (PlantInput& u : inputs) u.effects.wind_W = wind_W;
  const std::size_t n = rec.states.size();
  std::size_t i = 0;
  for (auto _ : state) {
    StateVector x = rec.states[i];
    StepRk4(plant, x, inputs[i], rec.physics_dt_s);
    benchmark::DoNotOptimize(x);
    if (++i == n) i = 0;
  }
}

void BM_PlantRk4StepXLayout(benchmark::State& state) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  QuadrotorParams airframe = rec.scenario.airframe;
  airframe.rotor_layout = RotorLayout::kX;
  StepRecorded(state, QuadrotorPlant(airframe, ResolvedPlantOptions(rec.scenario)), Vec3::Zero());
}
BENCHMARK(BM_PlantRk4StepXLayout);

void BM_PlantRk4StepAero(benchmark::State& state) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  AeroParams aero;
  aero.enabled = true;
  StepRecorded(state,
               QuadrotorPlant(rec.scenario.airframe, ResolvedPlantOptions(rec.scenario), aero),
               Vec3(3.0, 0.0, 0.0));
}
BENCHMARK(BM_PlantRk4StepAero);

void BM_PlantRk4StepAeroGround(benchmark::State& state) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  AeroParams aero;
  aero.enabled = true;
  GroundEffectParams ground;
  ground.enabled = true;
  StepRecorded(
      state,
      QuadrotorPlant(rec.scenario.airframe, ResolvedPlantOptions(rec.scenario), aero, ground),
      Vec3(3.0, 0.0, 0.0));
}
BENCHMARK(BM_PlantRk4StepAeroGround);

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
