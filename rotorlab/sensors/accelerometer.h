#pragma once
// Accelerometer (spec §2.3, §3): f~_B = f_B + b_fault + b_a + n_a, with the specific force
// f_B = R^T (v' + g e3) supplied by the caller (QuadrotorPlant::CalcSpecificForceB; (0, 0, g) in
// hover), n_a ~ N(0, sigma_a^2 I3), b_a a random walk from accel_bias_mps2 (biased_vector_noise.h)
// and b_fault = SensorFaults::accel_bias_B (D6). Body frame, m/s^2. Stream "sensor/accelerometer".

#include <cstdint>
#include <string_view>

#include "rotorlab/core/types.h"
#include "rotorlab/sensors/biased_vector_noise.h"
#include "rotorlab/sensors/sensor_params.h"

namespace rotorlab {

class Accelerometer {
 public:
  static constexpr std::string_view kStreamName = "sensor/accelerometer";

  // Honours params.noise_free (which leaves fault biases in). Seeded as for seed 0 until Reset().
  explicit Accelerometer(const SensorParams& params);

  void Reset(std::uint64_t scenario_seed);

  // One reading at time t of the true specific force f_B with the fault bias b_fault added.
  Vec3 Sample(double t, const Vec3& specific_force_B, const Vec3& fault_bias_B) {
    return model_.Apply(t, specific_force_B + fault_bias_B);
  }

  // The sensor's own bias b_a at the last sample (fault bias excluded).
  const Vec3& bias_B() const { return model_.bias(); }

 private:
  BiasedVectorNoise model_;
};

}  // namespace rotorlab
