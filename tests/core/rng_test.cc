#include "rotorlab/core/rng.h"

#include <cmath>
#include <gtest/gtest.h>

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
    s1 += g; s2 += g * g; s3 += g * g * g; s4 += g * g * g * g;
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

TEST(Rng, ReseedRestartsSequenceAndDropsSpare) {
  Rng rng(9);
  const double g0 = rng.Gaussian();
  rng.Gaussian();
  rng.Gaussian();  // leaves a spare
  rng.Seed(9);
  EXPECT_EQ(rng.Gaussian(), g0);
}

}  // namespace
}  // namespace rotorlab
