#include "rotorlab/core/rng.h"

#include <cmath>

namespace rotorlab {

std::uint64_t MixSeed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t DeriveStreamSeed(std::uint64_t scenario_seed, std::string_view stream_name) {
  // FNV-1a over the name, then mixed with the seed: different names give unrelated streams.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : stream_name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return MixSeed(MixSeed(scenario_seed) ^ h);
}

namespace {

// Start of the tail for 256 layers (Marsaglia & Tsang 2000). The common area V follows from it, so
// the table below closes on itself: the top layer's area equals V to rounding (tested).
constexpr double kZigguratR = 3.6541528853610088;

Rng::ZigguratTables MakeZigguratTables() {
  const auto f = [](double x) { return std::exp(-0.5 * x * x); };
  const double r = kZigguratR;
  const double v =
      r * f(r) + std::sqrt(0.5 * 3.14159265358979323846) * std::erfc(r / std::sqrt(2.0));
  Rng::ZigguratTables z{};
  z.x[0] = v / f(r);
  z.x[1] = r;
  for (int i = 1; i < 255; ++i) z.x[i + 1] = std::sqrt(-2.0 * std::log(v / z.x[i] + f(z.x[i])));
  z.x[256] = 0.0;
  for (int i = 0; i <= 256; ++i) z.f[i] = f(z.x[i]);
  return z;
}

}  // namespace

const Rng::ZigguratTables& Rng::Ziggurat() {
  static const ZigguratTables tables = MakeZigguratTables();
  return tables;
}

double Rng::GaussianOutsideCore(unsigned layer, double x, bool negative) {
  const ZigguratTables& z = Ziggurat();
  for (;;) {
    if (layer == 0) {
      // The tail beyond R (Marsaglia 1964): exponential proposals, accepted with exp(-t^2/2).
      // 1 - Uniform() lies in (0, 1], so the logarithms are finite.
      double t = 0.0, y = 0.0;
      do {
        t = -std::log(1.0 - Uniform()) / kZigguratR;
        y = -std::log(1.0 - Uniform());
      } while (2.0 * y < t * t);
      return negative ? -(kZigguratR + t) : kZigguratR + t;
    }
    // The wedge of layer i: a uniform height in [f[i], f[i+1]] under the curve at x.
    if (z.f[layer] + (z.f[layer + 1] - z.f[layer]) * Uniform() < std::exp(-0.5 * x * x)) {
      return negative ? -x : x;
    }
    // Rejected: a fresh draw, as Gaussian() would make it.
    const std::uint64_t bits = engine_();
    layer = static_cast<unsigned>(bits & 0xffu);
    negative = (bits & 0x100u) != 0;
    x = static_cast<double>(bits >> 11) * 0x1.0p-53 * z.x[layer];
    if (x < z.x[layer + 1]) return negative ? -x : x;
  }
}

}  // namespace rotorlab
