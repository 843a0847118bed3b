#include "rotorlab/sensors/sensor_params.h"

#include <fmt/format.h>

#include <string_view>

namespace rotorlab {
ValidationIssues SensorParams::Validate() const {
  ValidationIssues out;
  CheckNonNegative(out, "gyro_sigma_radps", gyro_sigma_radps);
  CheckEachFinite(out, "gyro_bias_radps", gyro_bias_radps);
  CheckNonNegative(out, "gyro_bias_walk_radps_per_sqrt_s", gyro_bias_walk_radps_per_sqrt_s);
  CheckNonNegative(out, "attitude_sigma_rad", attitude_sigma_rad);
  CheckNonNegative(out, "accel_sigma_mps2", accel_sigma_mps2);
  CheckEachFinite(out, "accel_bias_mps2", accel_bias_mps2);
  CheckNonNegative(out, "accel_bias_walk_mps2_per_sqrt_s", accel_bias_walk_mps2_per_sqrt_s);
  CheckEachNonNegative(out, "gps_sigma_m", gps_sigma_m);
  CheckInterval(out, "gps_latency_s", gps_latency_s, {0.0, kMaxGpsLatency_s});
  // Checked even while the LiDAR is off, so that switching it on never reveals a bad value.
  CheckNonNegative(out, "lidar_sigma_m", lidar_sigma_m);
  CheckPositive(out, "lidar_hz", lidar_hz);
  return out;
}

SensorParams EffectiveSensorParams(const SensorParams& p) {
  if (!p.noise_free) return p;
  SensorParams q = p;
  q.gyro_sigma_radps = 0.0;
  q.gyro_bias_radps = Vec3::Zero();
  q.gyro_bias_walk_radps_per_sqrt_s = 0.0;
  q.attitude_sigma_rad = 0.0;
  q.accel_sigma_mps2 = 0.0;
  q.accel_bias_mps2 = Vec3::Zero();
  q.accel_bias_walk_mps2_per_sqrt_s = 0.0;
  q.gps_sigma_m = Vec3::Zero();
  q.lidar_sigma_m = 0.0;
  return q;
}

ValidationIssues SensorRates::Validate() const {
  ValidationIssues out;
  CheckPositive(out, "inner_hz", inner_hz);
  CheckPositive(out, "outer_hz", outer_hz);
  CheckPositive(out, "gps_hz", gps_hz);
  return out;
}

}  // namespace rotorlab
