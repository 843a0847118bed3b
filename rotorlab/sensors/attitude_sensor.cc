#include "rotorlab/sensors/attitude_sensor.h"

namespace rotorlab {

AttitudeSensor::AttitudeSensor(const SensorParams& params)
    : sigma_(EffectiveSensorParams(params).attitude_sigma_rad) {
  Reset(0);
}

void AttitudeSensor::Reset(std::uint64_t scenario_seed) {
  rng_.Seed(DeriveStreamSeed(scenario_seed, kStreamName));
}

Vec3 AttitudeSensor::Sample(double /*t*/, const Vec3& euler) {
  Vec3 n;
  for (int i = 0; i < 3; ++i) n[i] = rng_.Gaussian();
  return euler + sigma_ * n;
}

}  // namespace rotorlab
