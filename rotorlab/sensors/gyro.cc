#include "rotorlab/sensors/gyro.h"

#include "rotorlab/core/rng.h"

namespace rotorlab {
namespace {

BiasedVectorNoise MakeModel(const SensorParams& raw) {
  const SensorParams p = EffectiveSensorParams(raw);
  return BiasedVectorNoise(p.gyro_sigma_radps, p.gyro_bias_radps,
                           p.gyro_bias_walk_radps_per_sqrt_s);
}

}  // namespace

Gyro::Gyro(const SensorParams& params) : model_(MakeModel(params)) {
  Reset(0);
}

void Gyro::Reset(std::uint64_t scenario_seed) {
  model_.Reset(DeriveStreamSeed(scenario_seed, kStreamName));
}

}  // namespace rotorlab
