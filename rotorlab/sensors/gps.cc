#include "rotorlab/sensors/gps.h"

#include <cmath>

#include "rotorlab/sensors/sample_clock.h"

namespace rotorlab {
namespace {

int BufferCapacity(double latency_s, double rate_hz) {
  // Fixes in flight at any time were measured within the last `latency` seconds, at most one per
  // period: floor(latency * rate) + 1. One more for rounding at the boundary.
  return static_cast<int>(std::ceil(latency_s * rate_hz)) + 2;
}

}  // namespace

Gps::Gps(const SensorParams& params, double measurement_rate_hz)
    : sigma_m_(EffectiveSensorParams(params).gps_sigma_m),
      latency_s_(params.gps_latency_s),
      buffer_(static_cast<std::size_t>(BufferCapacity(params.gps_latency_s, measurement_rate_hz))) {
  Reset(0);
}

void Gps::Reset(std::uint64_t scenario_seed) {
  rng_.Seed(DeriveStreamSeed(scenario_seed, kStreamName));
  head_ = size_ = 0;
  dropped_on_overflow_ = 0;
}

void Gps::Measure(double t, const Vec3& p_W, bool outage) {
  Vec3 n;
  for (int i = 0; i < 3; ++i) n[i] = rng_.Gaussian();
  if (outage) return;
  const int cap = capacity();
  if (size_ == cap) {
    head_ = (head_ + 1) % cap;
    --size_;
    ++dropped_on_overflow_;
  }
  GpsFix& slot = buffer_[static_cast<std::size_t>((head_ + size_) % cap)];
  slot.p_W = p_W + sigma_m_.cwiseProduct(n);
  slot.t_meas_s = t;
  ++size_;
}

std::optional<GpsFix> Gps::Deliver(double t, bool outage) {
  std::optional<GpsFix> newest;
  const int cap = capacity();
  // Fixes are queued in measurement order, so the due ones are a prefix of the queue.
  while (size_ > 0) {
    const GpsFix& oldest = buffer_[static_cast<std::size_t>(head_)];
    if (t < oldest.t_meas_s + latency_s_ - kSampleTimeTolerance_s) break;
    newest = oldest;
    head_ = (head_ + 1) % cap;
    --size_;
  }
  if (outage) return std::nullopt;
  return newest;
}

}  // namespace rotorlab
