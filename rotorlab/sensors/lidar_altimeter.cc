#include "rotorlab/sensors/lidar_altimeter.h"

namespace rotorlab {

LidarAltimeter::LidarAltimeter(const SensorParams& params)
    : sigma_(EffectiveSensorParams(params).lidar_sigma_m) {
  Reset(0);
}

void LidarAltimeter::Reset(std::uint64_t scenario_seed) {
  rng_.Seed(DeriveStreamSeed(scenario_seed, kStreamName));
}

double LidarAltimeter::Sample(double /*t*/, double z_W) {
  return z_W + sigma_ * rng_.Gaussian();
}

}  // namespace rotorlab
