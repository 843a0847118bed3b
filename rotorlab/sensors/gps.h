#pragma once
// GPS position (spec §3, D6 of §13): p~_W = p_W + n_p, n_p ~ N(0, diag(sigma_x^2, sigma_y^2,
// sigma_z^2)) [m], world frame. A fix measured at t_m is delivered at the first Deliver(t) with
// t >= t_m + gps_latency_s (within kSampleTimeTolerance_s) and carries t_m, so an estimator can
// fuse it at the time it describes.
//
// Outage (SensorFaults::gps_outage): the receiver has no fix while it is true. A measurement taken
// during an outage is dropped, and an in-flight fix that falls due during an outage is discarded:
// nothing is delivered while the outage lasts, and fixes resume with the first measurement after
// it. Measure draws its three Gaussians whether or not the fix is dropped, so an outage never
// shifts the noise of the fixes that follow it.
//
// In-flight fixes sit in a ring buffer sized at construction for the latency and the measurement
// rate (ceil(latency * rate) + 2 slots); nothing is allocated afterwards. Measuring faster than
// `measurement_rate_hz` can overflow it: the oldest in-flight fix is then dropped (counted in
// dropped_on_overflow()). Stream "sensor/gps".

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "rotorlab/core/rng.h"
#include "rotorlab/core/types.h"
#include "rotorlab/sensors/sensor_params.h"

namespace rotorlab {

struct GpsFix {
  Vec3 p_W = Vec3::Zero();  // measured position [m]
  double t_meas_s = 0.0;    // when it was measured [s]; delivered at t_meas_s + latency
};

class Gps {
 public:
  static constexpr std::string_view kStreamName = "sensor/gps";

  // `measurement_rate_hz` (> 0) sizes the latency buffer. Honours params.noise_free.
  Gps(const SensorParams& params, double measurement_rate_hz);

  // Reseeds, empties the buffer and zeroes the overflow count.
  void Reset(std::uint64_t scenario_seed);

  // Measures the true position p_W at t and queues the fix for delivery at t + latency, unless
  // `outage`.
  void Measure(double t, const Vec3& p_W, bool outage);

  // The newest queued fix whose delivery time has come by t (older due fixes are superseded and
  // removed with it); nothing if none is due or while `outage` (due fixes are then discarded).
  std::optional<GpsFix> Deliver(double t, bool outage);

  double latency_s() const { return latency_s_; }
  int capacity() const { return static_cast<int>(buffer_.size()); }
  int in_flight() const { return size_; }
  std::int64_t dropped_on_overflow() const { return dropped_on_overflow_; }

 private:
  Vec3 sigma_m_;
  double latency_s_;
  Rng rng_;
  std::vector<GpsFix> buffer_;  // ring, oldest at head_
  int head_ = 0;
  int size_ = 0;
  std::int64_t dropped_on_overflow_ = 0;
};

}  // namespace rotorlab
