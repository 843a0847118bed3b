#pragma once
// Every sensor of spec §3, owned by one object that the simulator samples on step 2 of each tick
// (spec §5: after the faults for [t_n, t_n+1) are set, from the state at t_n).
//
// Scheduling: the SUITE decides when each sensor samples. Each SampleX(t, ...) call consults the
// sensor's SampleClock (sample_clock.h): sample k is due at k / rate and is taken by the first call
// with t >= k / rate - 1 ns; otherwise the call returns "nothing sampled" and draws nothing. Time
// is never accumulated, so a run is bit-for-bit reproducible. The simulator may therefore call
// every SampleX at every physics step, or only on the steps of the matching rate (inner, outer,
// GPS); with rates that divide the physics rate (RateParams::Validate) both give identical
// readings. Calls must come in non-decreasing t; Reset() starts again at t = 0.
//
//   SampleInner          gyro + attitude             rates.inner_hz
//   SampleAccelerometer  accelerometer               rates.outer_hz (caller computes f_B only then)
//   SampleGps            GPS measurement at rates.gps_hz; delivery of due fixes on EVERY call, so
//                        call it at least on every outer tick (a latency that is a multiple of the
//                        outer period is then met exactly; others round up to the next call)
//   SampleLidar          LiDAR altitude              params.lidar_hz, only when lidar_enabled
//
// Determinism and pairing: each sensor has its own stream DeriveStreamSeed(scenario_seed,
// "sensor/<name>"); the number of draws per sample is fixed and never depends on the state, the
// faults or the parameters' values, so the same seed gives the same noise sequence for any
// controller, and adding a sensor never shifts another's draws.
//
// No Sample call allocates or does I/O. Readings are zero (and the optional ones empty) until the
// first sample after construction or Reset(). The suite has value semantics: a copy continues
// exactly like the original (copying allocates the GPS buffer; do it outside the step).
// The constructor does not validate: call SensorParams::Validate() and SensorRates::Validate().

#include <cstdint>
#include <optional>

#include "rotorlab/core/external_effects.h"
#include "rotorlab/core/state.h"
#include "rotorlab/core/types.h"
#include "rotorlab/sensors/accelerometer.h"
#include "rotorlab/sensors/attitude_sensor.h"
#include "rotorlab/sensors/gps.h"
#include "rotorlab/sensors/gyro.h"
#include "rotorlab/sensors/lidar_altimeter.h"
#include "rotorlab/sensors/sample_clock.h"
#include "rotorlab/sensors/sensor_params.h"

namespace rotorlab {

class SensorSuite {
 public:
  // Seeded as for scenario seed 0 until Reset().
  SensorSuite(const SensorParams& params, const SensorRates& rates);

  // Reseeds every sensor from `scenario_seed`, restores the initial biases, empties the GPS
  // buffer, clears every reading and restarts every clock at t = 0.
  void Reset(std::uint64_t scenario_seed);

  // Gyro (w_B of x) and attitude (euler of x) when the inner rate is due. True if sampled.
  bool SampleInner(double t, const StateVector& x);

  // Accelerometer when the outer rate is due: the true specific force f_B (body frame,
  // QuadrotorPlant::CalcSpecificForceB) plus faults.accel_bias_B plus the sensor's own errors.
  // True if sampled.
  bool SampleAccelerometer(double t, const Vec3& specific_force_B, const SensorFaults& faults);

  // Measures p_W of x when the GPS rate is due, then delivers the newest fix that has come due
  // (latency). faults.gps_outage drops measurements and deliveries (gps.h). True when a new fix
  // was delivered on this call; gps_fix() then holds it.
  bool SampleGps(double t, const StateVector& x, const SensorFaults& faults);

  // The new altitude reading if the LiDAR is enabled and due, else nothing.
  std::optional<double> SampleLidar(double t, const StateVector& x);

  // Latest readings.
  const Vec3& gyro_B() const { return gyro_B_; }    // rad/s, body frame
  const Vec3& euler() const { return euler_; }      // (phi, theta, psi) rad
  const Vec3& accel_B() const { return accel_B_; }  // m/s^2, body frame
  // Latest delivered fix (kept through outages), and whether the latest SampleGps call delivered
  // it.
  const std::optional<GpsFix>& gps_fix() const { return gps_fix_; }
  bool gps_new_fix() const { return gps_new_fix_; }
  const std::optional<double>& lidar_z() const { return lidar_z_; }  // m

  // The sensors themselves, for their true biases (logging, estimator scoring) and GPS buffer.
  const Gyro& gyro() const { return gyro_; }
  const AttitudeSensor& attitude() const { return attitude_; }
  const Accelerometer& accelerometer() const { return accelerometer_; }
  const Gps& gps() const { return gps_; }
  const LidarAltimeter& lidar() const { return lidar_; }

  // The parameters in use (noise_free already applied: EffectiveSensorParams) and the rates.
  const SensorParams& params() const { return params_; }
  const SensorRates& rates() const { return rates_; }

 private:
  SensorParams params_;
  SensorRates rates_;

  Gyro gyro_;
  AttitudeSensor attitude_;
  Accelerometer accelerometer_;
  Gps gps_;
  LidarAltimeter lidar_;

  SampleClock inner_clock_;
  SampleClock outer_clock_;
  SampleClock gps_clock_;
  SampleClock lidar_clock_;

  Vec3 gyro_B_ = Vec3::Zero();
  Vec3 euler_ = Vec3::Zero();
  Vec3 accel_B_ = Vec3::Zero();
  std::optional<GpsFix> gps_fix_;
  bool gps_new_fix_ = false;
  std::optional<double> lidar_z_;
};

}  // namespace rotorlab
