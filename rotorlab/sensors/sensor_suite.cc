#include "rotorlab/sensors/sensor_suite.h"

namespace rotorlab {

SensorSuite::SensorSuite(const SensorParams& params, const SensorRates& rates)
    : params_(EffectiveSensorParams(params)),
      rates_(rates),
      gyro_(params),
      attitude_(params),
      accelerometer_(params),
      gps_(params, rates.gps_hz),
      lidar_(params),
      inner_clock_(rates.inner_hz),
      outer_clock_(rates.outer_hz),
      gps_clock_(rates.gps_hz),
      lidar_clock_(params.lidar_hz) {
  Reset(0);
}

void SensorSuite::Reset(std::uint64_t scenario_seed) {
  gyro_.Reset(scenario_seed);
  attitude_.Reset(scenario_seed);
  accelerometer_.Reset(scenario_seed);
  gps_.Reset(scenario_seed);
  lidar_.Reset(scenario_seed);
  inner_clock_.Reset();
  outer_clock_.Reset();
  gps_clock_.Reset();
  lidar_clock_.Reset();
  gyro_B_ = euler_ = accel_B_ = Vec3::Zero();
  gps_fix_.reset();
  gps_new_fix_ = false;
  lidar_z_.reset();
}

bool SensorSuite::SampleInner(double t, const StateVector& x) {
  if (!inner_clock_.Tick(t)) return false;
  gyro_B_ = gyro_.Sample(t, BodyRate(x));
  euler_ = attitude_.Sample(t, Euler(x));
  return true;
}

bool SensorSuite::SampleAccelerometer(double t, const Vec3& specific_force_B,
                                      const SensorFaults& faults) {
  if (!outer_clock_.Tick(t)) return false;
  accel_B_ = accelerometer_.Sample(t, specific_force_B, faults.accel_bias_B);
  return true;
}

bool SensorSuite::SampleGps(double t, const StateVector& x, const SensorFaults& faults) {
  if (gps_clock_.Tick(t)) gps_.Measure(t, Position(x), faults.gps_outage);
  const std::optional<GpsFix> fix = gps_.Deliver(t, faults.gps_outage);
  gps_new_fix_ = fix.has_value();
  if (fix) gps_fix_ = fix;
  return gps_new_fix_;
}

std::optional<double> SensorSuite::SampleLidar(double t, const StateVector& x) {
  if (!params_.lidar_enabled || !lidar_clock_.Tick(t)) return std::nullopt;
  lidar_z_ = lidar_.Sample(t, Position(x).z());
  return lidar_z_;
}

}  // namespace rotorlab
