#pragma once
// Rate gyro (spec §3): w~_B = w_B + b_g + n_g, n_g ~ N(0, sigma_g^2 I3), b_g a random walk from
// gyro_bias_radps (biased_vector_noise.h). Body frame, rad/s. Stream "sensor/gyro".

#include <cstdint>
#include <string_view>

#include "rotorlab/core/types.h"
#include "rotorlab/sensors/biased_vector_noise.h"
#include "rotorlab/sensors/sensor_params.h"

namespace rotorlab {

class Gyro {
 public:
  static constexpr std::string_view kStreamName = "sensor/gyro";

  // Honours params.noise_free. Seeded as for scenario seed 0 until Reset().
  explicit Gyro(const SensorParams& params);

  void Reset(std::uint64_t scenario_seed);

  // One reading of the true body rate w_B at time t (six Gaussian draws, whatever w_B is).
  Vec3 Sample(double t, const Vec3& w_B) { return model_.Apply(t, w_B); }

  // The true bias at the last sample (b_g), for logging and estimator scoring.
  const Vec3& bias_B() const { return model_.bias(); }

 private:
  BiasedVectorNoise model_;
};

}  // namespace rotorlab
