#pragma once
// AHRS attitude (spec §3): eta~ = eta + n_eta, n_eta ~ N(0, sigma_eta^2 I3), on the ZYX Euler
// angles (phi, theta, psi) [rad]. The paper does not estimate attitude, so it is taken as measured.
// Yaw is not wrapped: the reading follows the state's psi, as the controllers expect. Stream
// "sensor/attitude"; three draws per sample.

#include <cstdint>
#include <string_view>

#include "rotorlab/core/rng.h"
#include "rotorlab/core/types.h"
#include "rotorlab/sensors/sensor_params.h"

namespace rotorlab {

class AttitudeSensor {
 public:
  static constexpr std::string_view kStreamName = "sensor/attitude";

  explicit AttitudeSensor(const SensorParams& params);

  void Reset(std::uint64_t scenario_seed);

  // One reading of the true Euler angles. `t` is unused (white noise) but kept for the pattern.
  Vec3 Sample(double t, const Vec3& euler);

 private:
  double sigma_;
  Rng rng_;
};

}  // namespace rotorlab
