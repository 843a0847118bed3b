#include "rotorlab/sensors/biased_vector_noise.h"

#include <algorithm>
#include <cmath>

namespace rotorlab {

BiasedVectorNoise::BiasedVectorNoise(double sigma, const Vec3& initial_bias,
                                     double bias_walk_per_sqrt_s)
    : sigma_(sigma),
      initial_bias_(initial_bias),
      bias_walk_(bias_walk_per_sqrt_s),
      bias_(initial_bias) {}

void BiasedVectorNoise::Reset(std::uint64_t stream_seed) {
  rng_.Seed(stream_seed);
  bias_ = initial_bias_;
  t_previous_ = 0.0;
  started_ = false;
}

Vec3 BiasedVectorNoise::Apply(double t, const Vec3& u) {
  Vec3 z_walk, z_noise;
  for (int i = 0; i < 3; ++i) z_walk[i] = rng_.Gaussian();
  for (int i = 0; i < 3; ++i) z_noise[i] = rng_.Gaussian();
  if (started_) bias_ += (bias_walk_ * std::sqrt(std::max(0.0, t - t_previous_))) * z_walk;
  started_ = true;
  t_previous_ = t;
  return u + bias_ + sigma_ * z_noise;
}

}  // namespace rotorlab
