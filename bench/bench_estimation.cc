// Estimation micro benchmarks (issue 8): one outer tick of the position estimator (predict, and
// the GPS correction on the ticks a fix arrives, replayed from its measurement time) and one
// update of each group of C-DLSDF's disturbance observer (attitude at 500 Hz, position at 100 Hz),
// on the inputs recorded from a closed S1 loop with dlsdf.
#include <benchmark/benchmark.h>

#include <cstddef>

#include "bench_support.h"

namespace rotorlab::bench {
namespace {

// Averaged over outer ticks: one in ten carries a GPS fix (10 Hz GPS, 100 Hz outer loop).
void BM_PositionEstimatorStep(benchmark::State& state) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  PositionEstimator pe = rec.estimator;
  const std::size_t n = rec.estimator_ticks.size();
  std::size_t i = 0;
  for (auto _ : state) {
    const EstimatorTick& tick = rec.estimator_ticks[i];
    pe.Predict(tick.a_W, rec.outer_dt_s);
    if (tick.has_fix) {
      FixStatus status = pe.CorrectPosition(tick.fix_p_W, pe.time() - tick.fix_age_s);
      benchmark::DoNotOptimize(status);
    }
    benchmark::DoNotOptimize(pe);
    if (++i == n) i = 0;
  }
}
BENCHMARK(BM_PositionEstimatorStep);

void BM_ObserverAttitudeUpdate(benchmark::State& state) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  DisturbanceObserverBank bank = rec.observers;
  const std::size_t n = rec.attitude_ticks.size();
  std::size_t i = 0;
  for (auto _ : state) {
    const AttitudeObserverTick& tick = rec.attitude_ticks[i];
    bank.UpdateAttitude(tick.euler_hat, tick.f_att, tick.u_mod_att, rec.inner_dt_s);
    benchmark::DoNotOptimize(bank.estimate());
    if (++i == n) i = 0;
  }
}
BENCHMARK(BM_ObserverAttitudeUpdate);

void BM_ObserverPositionUpdate(benchmark::State& state) {
  const ClosedLoopRecording& rec = S1Recording("dlsdf");
  DisturbanceObserverBank bank = rec.observers;
  const std::size_t n = rec.position_ticks.size();
  std::size_t i = 0;
  for (auto _ : state) {
    bank.UpdatePosition(rec.position_ticks[i], rec.outer_dt_s);
    benchmark::DoNotOptimize(bank.estimate());
    if (++i == n) i = 0;
  }
}
BENCHMARK(BM_ObserverPositionUpdate);

}  // namespace
}  // namespace rotorlab::bench
