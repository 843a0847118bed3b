#pragma once
// Parameters of the sensor models of spec §3. SI units; every standard deviation is 1 sigma of a
// zero-mean Gaussian, every random walk is a density (sigma_w: the bias moves by
// sigma_w sqrt(dt) N(0, 1) between two samples dt apart, so Var[b(t) - b(0)] = sigma_w^2 t).
//
//   gyro           w~_B   = w_B + b_g + n_g,            sigma_g = 0.002 rad/s      (inner rate)
//   AHRS attitude  eta~   = eta + n_eta,                sigma_eta = 0.002 rad      (inner rate)
//   accelerometer  f~_B   = f_B + b_a + b_fault + n_a,  sigma_a = 0.05 m/s^2       (outer rate)
//   GPS            p~_W   = p_W + n_p,                  sigma = (0.10, 0.10, 0.15) m (GPS rate),
//                  delivered gps_latency_s after it was measured
//   LiDAR altitude z~     = z + n_z,                    sigma = 0.02 m, lidar_hz, off by default
//
// b_fault is SensorFaults::accel_bias_B (D6, spec §13); it is a fault, not sensor noise, so the
// noise-free switch leaves it in.

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

inline constexpr double kMaxGpsLatency_s = 0.5;

struct SensorParams {
  // Sets every sigma, every initial bias and every bias random walk to 0 (spec §3): each reading
  // is then the truth exactly (plus any fault bias). Used for transient metrics and closed forms.
  bool noise_free = false;

  double gyro_sigma_radps = 0.002;
  Vec3 gyro_bias_radps = Vec3::Zero();  // b_g at t = 0, body frame
  double gyro_bias_walk_radps_per_sqrt_s = 0.0;

  double attitude_sigma_rad = 0.002;  // on each of phi, theta, psi

  double accel_sigma_mps2 = 0.05;
  Vec3 accel_bias_mps2 = Vec3::Zero();  // b_a at t = 0, body frame
  double accel_bias_walk_mps2_per_sqrt_s = 0.0;
  // true: the simulator hands the accelerometer the mean specific force over its sample period
  // (an integrating, delta-velocity accelerometer: the ideal anti-aliasing filter); false: the
  // value at the sampling instant. A point sample aliases rotor-speed chattering that is
  // synchronous with the loop into a bias of the position estimate (a sign-law SMC at 500 Hz
  // biases ẑ by ~2 cm).
  bool accel_averaging = true;

  Vec3 gps_sigma_m{0.10, 0.10, 0.15};  // world axes x, y, z
  double gps_latency_s = 0.0;          // [0, kMaxGpsLatency_s]

  bool lidar_enabled = false;
  double lidar_sigma_m = 0.02;
  double lidar_hz = 50.0;

  static void Declare(ParamDeclaration<SensorParams>& d);
  // Keys are the field names; vector entries are "name[i]".
  ValidationIssues Validate() const;
};

// The parameters the models actually use: `p` itself, or with noise_free every sigma, initial
// bias and random walk set to 0.
SensorParams EffectiveSensorParams(const SensorParams& p);

// Sampling rates of the sensors that follow the loop rates (spec §5); the LiDAR has its own
// (SensorParams::lidar_hz). The simulator fills it from its RateParams.
struct SensorRates {
  double inner_hz = 500.0;  // gyro and attitude
  double outer_hz = 100.0;  // accelerometer
  double gps_hz = 10.0;     // GPS measurements
  ValidationIssues Validate() const;
};

}  // namespace rotorlab
