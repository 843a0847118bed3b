#pragma once
// The three-axis error model shared by the gyro and the accelerometer (spec §3):
//   y_k = u_k + b_k + sigma n_k,                                  n_k ~ N(0, I3)
//   b_0 = initial_bias,  b_k = b_{k-1} + sigma_w sqrt(t_k - t_{k-1}) z_k,  z_k ~ N(0, I3)
// so Var[b(t_k) - b_0] = sigma_w^2 (t_k - t_0) per axis, whatever the sample spacing.
//
// Every Apply draws exactly six Gaussians (z_k first, then n_k; z_0 is drawn and discarded), so the
// stream position depends only on the number of samples: never on the state, sigma or sigma_w.
// With sigma = sigma_w = 0 and initial_bias = 0 the output is u exactly.

#include <cstdint>

#include "rotorlab/core/rng.h"
#include "rotorlab/core/types.h"

namespace rotorlab {

class BiasedVectorNoise {
 public:
  BiasedVectorNoise(double sigma, const Vec3& initial_bias, double bias_walk_per_sqrt_s);

  // Seeds the generator with `stream_seed` (already derived for the sensor) and restores b_0.
  void Reset(std::uint64_t stream_seed);

  // u + b(t) + sigma n; advances the bias walk from the previous Apply to t.
  Vec3 Apply(double t, const Vec3& u);

  const Vec3& bias() const { return bias_; }

 private:
  double sigma_;
  Vec3 initial_bias_;
  double bias_walk_;
  Rng rng_;
  Vec3 bias_;
  double t_previous_ = 0.0;
  bool started_ = false;
};

}  // namespace rotorlab
