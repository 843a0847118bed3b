#pragma once
// When a sensor running at rate_hz samples (spec §3, §5). The k-th sample (k = 0, 1, ...) is due at
// t_k = k / rate_hz and is taken by the first Tick(t) with t >= t_k - kSampleTimeTolerance_s. The
// clock counts samples instead of accumulating a period, so t_k carries no drift, and the 1 ns
// tolerance lets t_n = n * h computed in floating point hit the intended tick. One Tick takes at
// most one sample: if calls skip past several due times, the missed samples are dropped (never
// taken late in a burst) and the count resumes after t.
//
// Consequently a caller may tick the clock at every physics step or only on the steps where the
// rate is due; both give the same samples when the rate divides the physics rate. A rate that does
// not divide it samples on the first step at or after each t_k (jitter below one step).
// `t` must be non-decreasing between Reset()s.

#include <cstdint>

namespace rotorlab {

inline constexpr double kSampleTimeTolerance_s = 1e-9;

class SampleClock {
 public:
  explicit SampleClock(double rate_hz) : rate_hz_(rate_hz) {}

  void Reset() { next_ = 0; }

  // True when a sample is due at t; the clock then moves to the first sample time after t.
  bool Tick(double t);

  double rate_hz() const { return rate_hz_; }
  // Time of the next sample the clock waits for.
  double next_due_s() const { return static_cast<double>(next_) / rate_hz_; }

 private:
  double rate_hz_;
  std::int64_t next_ = 0;
};

}  // namespace rotorlab
