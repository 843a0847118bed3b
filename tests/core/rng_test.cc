#include "rotorlab/core/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace rotorlab {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.NextU64(), b.NextU64());
}

TEST(Rng, Mt19937_64IsTheStandardEngine) {
  // The C++ standard fixes the 10000th output of a default-seeded mt19937_64.
  Rng rng(5489u);
  std::uint64_t v = 0;
  for (int i = 0; i < 10000; ++i) v = rng.NextU64();
  EXPECT_EQ(v, 9981545732273789042ULL);
}

TEST(Rng, UniformInUnitInterval) {
  Rng rng(1);
  double mean = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    mean += u;
  }
  EXPECT_NEAR(mean / n, 0.5, 0.005);
}

TEST(Rng, GaussianMoments) {
  Rng rng(7);
  const int n = 400000;
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  for (int i = 0; i < n; ++i) {
    const double g = rng.Gaussian();
    s1 += g;
    s2 += g * g;
    s3 += g * g * g;
    s4 += g * g * g * g;
  }
  const double mean = s1 / n, var = s2 / n - mean * mean;
  // Standard errors: mean 1/sqrt(n) = 0.0016, var sqrt(2/n) = 0.0022; use ~4 sigma.
  EXPECT_NEAR(mean, 0.0, 0.007);
  EXPECT_NEAR(var, 1.0, 0.01);
  EXPECT_NEAR(s3 / n, 0.0, 0.03);
  EXPECT_NEAR(s4 / n, 3.0, 0.06);
}

TEST(Rng, StreamsDifferByNameAndSeed) {
  EXPECT_NE(DeriveStreamSeed(1, "a"), DeriveStreamSeed(1, "b"));
  EXPECT_NE(DeriveStreamSeed(1, "a"), DeriveStreamSeed(2, "a"));
  EXPECT_EQ(DeriveStreamSeed(3, "gps"), DeriveStreamSeed(3, "gps"));
}

TEST(Rng, ReseedRestartsSequence) {
  Rng rng(9);
  const double g0 = rng.Gaussian();
  const double u1 = rng.Uniform();
  rng.Gaussian();
  rng.Seed(9);
  EXPECT_EQ(rng.Gaussian(), g0);
  EXPECT_EQ(rng.Uniform(), u1);
}

// The ziggurat's layers all have the area of the base layer plus tail, V, and the top one closes
// the table: its area comes out equal to V without being forced to.
TEST(Rng, ZigguratLayersHaveEqualAreas) {
  const Rng::ZigguratTables& z = Rng::Ziggurat();
  const double r = z.x[1];
  const double v = r * z.f[1] + std::sqrt(0.5 * std::acos(-1.0)) * std::erfc(r / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(z.x[0] * z.f[1], v);
  for (int i = 1; i < 256; ++i) {
    EXPECT_LT(z.x[i + 1], z.x[i]) << i;
    EXPECT_NEAR(z.x[i] * (z.f[i + 1] - z.f[i]), v, 1e-15) << "layer " << i;
    EXPECT_EQ(z.f[i], std::exp(-0.5 * z.x[i] * z.x[i]));
  }
  EXPECT_EQ(z.x[256], 0.0);
  EXPECT_EQ(z.f[256], 1.0);
}

// Kolmogorov-Smirnov against the normal CDF: D below its 1 % critical value 1.63 / sqrt(n).
TEST(Rng, GaussianPassesKolmogorovSmirnov) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    const int n = 100000;
    std::vector<double> g(n);
    for (double& v : g) v = rng.Gaussian();
    std::sort(g.begin(), g.end());
    double d = 0.0;
    for (int i = 0; i < n; ++i) {
      const double cdf = 0.5 * std::erfc(-g[i] / std::sqrt(2.0));
      d = std::max({d, cdf - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - cdf});
    }
    EXPECT_LT(d, 1.63 / std::sqrt(static_cast<double>(n))) << "seed " << seed;
  }
}

// Counts in bins reaching into the tail beyond R = 3.654 (drawn by its own method) against the
// normal probabilities: chi-square below its 0.1 % critical value for 11 degrees of freedom.
TEST(Rng, GaussianBinsAndTailMatchTheNormal) {
  const std::vector<double> edges = {
      0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 3.3, 3.6541528853610088, 4.0};
  std::vector<double> counts(edges.size(), 0.0);  // the last bin: beyond 4
  Rng rng(11);
  const int n = 4000000;
  double mean_beyond_r = 0.0, beyond_r = 0.0;
  for (int i = 0; i < n; ++i) {
    const double a = std::abs(rng.Gaussian());
    std::size_t b = 0;
    while (b + 1 < edges.size() && a >= edges[b + 1]) ++b;
    counts[b] += 1.0;
    if (a >= edges[10]) {
      mean_beyond_r += a;
      beyond_r += 1.0;
    }
  }
  const auto tail = [](double x) { return std::erfc(x / std::sqrt(2.0)); };  // P(|z| >= x)
  double chi2 = 0.0;
  for (std::size_t b = 0; b < edges.size(); ++b) {
    const double p = tail(edges[b]) - (b + 1 < edges.size() ? tail(edges[b + 1]) : 0.0);
    const double expected = p * n;
    chi2 += (counts[b] - expected) * (counts[b] - expected) / expected;
  }
  EXPECT_LT(chi2, 31.26) << "chi-square over " << edges.size() << " bins";
  // E[|z| | |z| >= R] = phi(R) / (P(|z| >= R) / 2); about 1030 draws, sd of |z| there ~0.25.
  const double r = edges[10];
  const double expected_mean =
      std::exp(-0.5 * r * r) / std::sqrt(2.0 * std::acos(-1.0)) / (0.5 * tail(r));
  EXPECT_NEAR(mean_beyond_r / beyond_r, expected_mean, 0.04);
}

// The generator's stream, pinned: a change to the Gaussian (or the engine) changes every seeded
// result, so it must be a deliberate one that updates these values.
TEST(Rng, GaussianStreamIsPinned) {
  Rng rng(42);
  const double expected[] = {0x1.63484f0f978bdp-1,  0x1.9e550f30fc664p-1,  -0x1.16a15bb1ac6b4p+1,
                             -0x1.09870054b4c3ap-2, -0x1.aae069a82ce82p+0, -0x1.2d077f20b8424p-3};
  for (double e : expected) EXPECT_EQ(rng.Gaussian(), e);
}

}  // namespace
}  // namespace rotorlab
