#pragma once
// Seeded random numbers that are bit-identical across standard libraries.
//
// std::mt19937_64's output sequence is fixed by the C++ standard, but std::normal_distribution and
// std::uniform_real_distribution are implementation-defined, so we map raw 64-bit words to doubles
// ourselves and draw Gaussians with a ziggurat (Marsaglia & Tsang 2000, 256 layers, with the layer
// index and the abscissa from independent bits of one word as Doornik 2005 recommends): one engine
// word and a table lookup for 99 % of the draws, where Box-Muller (rotorlab 0.1) needed a
// logarithm, a square root and a sine or cosine per draw. Each noise source gets its own stream,
// derived from the scenario seed and the source's name, so adding a source does not shift the
// others' draws.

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

  void Seed(std::uint64_t seed) { engine_.seed(seed); }

  std::uint64_t NextU64() { return engine_(); }

  // Uniform on [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Uniform on [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

  // Standard normal N(0, 1) by the ziggurat.
  double Gaussian() {
    const ZigguratTables& z = Ziggurat();
    const std::uint64_t bits = engine_();
    const unsigned layer = static_cast<unsigned>(bits & 0xffu);
    const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;  // bits 11..63, [0, 1)
    const double x = u * z.x[layer];
    if (x < z.x[layer + 1]) [[likely]] {
      return (bits & 0x100u) != 0 ? -x : x;  // bit 8: the sign
    }
    return GaussianOutsideCore(layer, x, (bits & 0x100u) != 0);
  }

  double Gaussian(double mean, double stddev) { return mean + stddev * Gaussian(); }

  // The ziggurat's 256 layers of equal area under exp(-x^2/2): layer i spans [0, x[i]] between
  // heights f[i] = exp(-x[i]^2/2) and f[i+1]; x[0] = V / f(R) is the base layer's width (its part
  // beyond x[1] = R stands for the tail), x[256] = 0.
  struct ZigguratTables {
    double x[257];
    double f[257];
  };
  static const ZigguratTables& Ziggurat();

 private:
  // The 1 % of draws that land in a layer's wedge or in the tail.
  double GaussianOutsideCore(unsigned layer, double x, bool negative);

  std::mt19937_64 engine_;
};

}  // namespace rotorlab
