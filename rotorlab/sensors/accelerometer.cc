#include "rotorlab/sensors/accelerometer.h"

#include "rotorlab/core/rng.h"

namespace rotorlab {
namespace {

BiasedVectorNoise MakeModel(const SensorParams& raw) {
  const SensorParams p = EffectiveSensorParams(raw);
  return BiasedVectorNoise(p.accel_sigma_mps2, p.accel_bias_mps2,
                           p.accel_bias_walk_mps2_per_sqrt_s);
}

}  // namespace

Accelerometer::Accelerometer(const SensorParams& params) : model_(MakeModel(params)) {
  Reset(0);
}

void Accelerometer::Reset(std::uint64_t scenario_seed) {
  model_.Reset(DeriveStreamSeed(scenario_seed, kStreamName));
}

}  // namespace rotorlab
