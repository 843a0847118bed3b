#pragma once
// Seeded random numbers that are bit-identical across standard libraries.
//
// std::mt19937_64's output sequence is fixed by the C++ standard, but std::normal_distribution and
// std::uniform_real_distribution are implementation-defined, so we map raw 64-bit words to doubles
// ourselves and draw Gaussians with Box-Muller. Each noise source gets its own stream, derived from
// the scenario seed and the source's name, so adding a source does not shift the others' draws.

#include <cstdint>
#include <random>
#include <string_view>

namespace rotorlab {

// SplitMix64 finaliser: a bijective 64-bit mixer, used to decorrelate derived seeds.
std::uint64_t MixSeed(std::uint64_t x);

// Seed of the stream called `stream_name` (e.g. "disturbance/0/paper_random") for a scenario seed.
std::uint64_t DeriveStreamSeed(std::uint64_t scenario_seed, std::string_view stream_name);

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : engine_(seed) {}

  void Seed(std::uint64_t seed) {
    engine_.seed(seed);
    has_spare_ = false;
  }

  std::uint64_t NextU64() { return engine_(); }

  // Uniform on [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Uniform on [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

  // Standard normal N(0, 1), Box-Muller (both outputs used).
  double Gaussian();

  double Gaussian(double mean, double stddev) { return mean + stddev * Gaussian(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace rotorlab
