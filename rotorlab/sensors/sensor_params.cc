#include "rotorlab/sensors/sensor_params.h"

#include <fmt/format.h>

#include <string_view>

namespace rotorlab {
void SensorParams::Declare(ParamDeclaration<SensorParams>& d) {
  using P = SensorParams;
  d.Field("noise_free", &P::noise_free)
      .Doc(
          "every σ, initial bias and bias walk set to 0 (transient metrics, closed forms); D6 "
          "faults and the latency stay");
  d.Field("gyro_sigma_radps", &P::gyro_sigma_radps)
      .Unit("rad/s")
      .NonNegative()
      .Doc("gyro noise σ_g");
  d.Field("gyro_bias_radps", &P::gyro_bias_radps)
      .Unit("rad/s")
      .Doc("gyro bias at t = 0, body axes");
  d.Field("gyro_bias_walk_radps_per_sqrt_s", &P::gyro_bias_walk_radps_per_sqrt_s)
      .Unit("rad/s/√s")
      .NonNegative()
      .Doc("gyro bias random walk density");
  d.Field("attitude_sigma_rad", &P::attitude_sigma_rad)
      .Unit("rad")
      .NonNegative()
      .Doc("AHRS noise σ_η on φ, θ, ψ");
  d.Field("accel_sigma_mps2", &P::accel_sigma_mps2)
      .Unit("m/s²")
      .NonNegative()
      .Doc("accelerometer noise σ_a");
  d.Field("accel_bias_mps2", &P::accel_bias_mps2)
      .Unit("m/s²")
      .Doc("accelerometer bias at t = 0, body axes");
  d.Field("accel_bias_walk_mps2_per_sqrt_s", &P::accel_bias_walk_mps2_per_sqrt_s)
      .Unit("m/s²/√s")
      .NonNegative()
      .Doc("accelerometer bias random walk density");
  d.Field("accel_averaging", &P::accel_averaging)
      .Doc(
          "the accelerometer reads the mean specific force over its sample period (an "
          "integrating accelerometer, the ideal anti-aliasing filter; the estimator then predicts "
          "over that period with it); `false`: a point sample at the sampling instant, held over "
          "the next period (aliases loop-synchronous chattering into an estimate bias)");
  d.Field("gps_sigma_m", &P::gps_sigma_m).Unit("m").NonNegative().Doc("GPS noise per world axis");
  d.Field("gps_latency_s", &P::gps_latency_s)
      .Unit("s")
      .Closed(0.0, kMaxGpsLatency_s)
      .Doc("delay between a fix's measurement and its delivery (the estimator replays it)");
  d.Field("lidar_enabled", &P::lidar_enabled)
      .Doc("LiDAR altimeter on: its readings update the estimator's z");
  // Checked even while the LiDAR is off, so that switching it on never reveals a bad value.
  d.Field("lidar_sigma_m", &P::lidar_sigma_m).Unit("m").NonNegative().Doc("LiDAR noise");
  d.Field("lidar_hz", &P::lidar_hz)
      .Unit("Hz")
      .Positive()
      .Note("divides `rates.outer_hz` when enabled")
      .Doc("LiDAR rate");
}

ValidationIssues SensorParams::Validate() const {
  return CheckDeclared(*this);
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
