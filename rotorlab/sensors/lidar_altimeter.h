#pragma once
// LiDAR altimeter (spec §3, optional): z~ = z + n_z, n_z ~ N(0, sigma_z^2), z the world height [m].
// The spec's model is the height itself, not the slant range along z_B, and there is no ground
// model. Stream "sensor/lidar"; one draw per sample.

#include <cstdint>
#include <string_view>

#include "rotorlab/core/rng.h"
#include "rotorlab/sensors/sensor_params.h"

namespace rotorlab {

class LidarAltimeter {
 public:
  static constexpr std::string_view kStreamName = "sensor/lidar";

  explicit LidarAltimeter(const SensorParams& params);

  void Reset(std::uint64_t scenario_seed);

  // One reading of the true height z_W at time t (unused: white noise).
  double Sample(double t, double z_W);

 private:
  double sigma_;
  Rng rng_;
};

}  // namespace rotorlab
