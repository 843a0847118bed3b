// T-C2: closed-form properties of the fast evaluators FLC2 and FLC1 (spec §7.3, §7.4), and their
// agreement with the generic 49-rule / 7-rule inference on the rule tables as data.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rotorlab/core/rng.h"
#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"
#include "rotorlab/fuzzy/inference.h"

namespace rotorlab::fuzzy {
namespace {

constexpr TNorm kBothTNorms[] = {TNorm::kProduct, TNorm::kMinimum};

// Grid -limit..limit with `n` steps on each side of 0 (so 0 and the set centres are on it when
// n is a multiple of 3).
std::vector<double> Grid(double limit, int n) {
  std::vector<double> g;
  for (int k = -n; k <= n; ++k) g.push_back(limit * k / n);
  return g;
}

// Step 0.005 over the +-0.6 square.
const std::vector<double>& SquareGrid() {
  static const std::vector<double> g = Grid(0.6, 120);
  return g;
}

double Flc1OfPair(double xi_sn, double xi_o) {
  return EvaluateFlc1(SignedDistance(xi_sn, xi_o));
}

TEST(Flc2, FastEqualsGenericInferenceOnGridAndRandomPoints) {
  const std::vector<double> grid = Grid(0.7, 140);  // step 0.005, 0.1 beyond the universe
  for (const TNorm t : kBothTNorms) {
    double max_err = 0.0;
    for (const double a : grid) {
      for (const double b : grid) {
        max_err =
            std::max(max_err, std::abs(EvaluateFlc2(a, b, t) - InferGeneric(kTable4, a, b, t)));
      }
    }
    Rng rng(20240603);
    for (int n = 0; n < 20000; ++n) {
      const double a = rng.Uniform(-0.7, 0.7);
      const double b = rng.Uniform(-0.7, 0.7);
      max_err = std::max(max_err, std::abs(EvaluateFlc2(a, b, t) - InferGeneric(kTable4, a, b, t)));
    }
    EXPECT_LE(max_err, 1e-14) << "t-norm " << static_cast<int>(t);
  }
}

TEST(Flc1, FastEqualsGenericInference) {
  double max_err = 0.0;
  for (const double g : Grid(0.6, 2400)) {
    max_err = std::max(max_err, std::abs(EvaluateFlc1(g) - InferGeneric(kTable5, g)));
  }
  Rng rng(7);
  for (int n = 0; n < 20000; ++n) {
    const double g = rng.Uniform(-0.6, 0.6);
    max_err = std::max(max_err, std::abs(EvaluateFlc1(g) - InferGeneric(kTable5, g)));
  }
  EXPECT_LE(max_err, 1e-14);
}

TEST(Flc2, OddSymmetry) {
  for (const TNorm t : kBothTNorms) {
    for (const double a : SquareGrid()) {
      for (const double b : SquareGrid()) {
        ASSERT_NEAR(EvaluateFlc2(-a, -b, t), -EvaluateFlc2(a, b, t), 1e-15) << a << " " << b;
      }
    }
  }
}

TEST(Flc2, NonDecreasingInEachInput) {
  const std::vector<double>& g = SquareGrid();
  for (const TNorm t : kBothTNorms) {
    for (const double fixed : g) {
      for (std::size_t k = 1; k < g.size(); ++k) {
        // Rounding alone may move a saturated (constant) output by an ulp.
        ASSERT_GE(EvaluateFlc2(g[k], fixed, t), EvaluateFlc2(g[k - 1], fixed, t) - 1e-15)
            << "xi_sn " << g[k] << ", xi_o " << fixed;
        ASSERT_GE(EvaluateFlc2(fixed, g[k], t), EvaluateFlc2(fixed, g[k - 1], t) - 1e-15)
            << "xi_sn " << fixed << ", xi_o " << g[k];
      }
    }
  }
}

TEST(Flc2, RangeAndCorners) {
  for (const TNorm t : kBothTNorms) {
    for (const double a : SquareGrid()) {
      for (const double b : SquareGrid()) {
        const double u = EvaluateFlc2(a, b, t);
        ASSERT_GE(u, -0.6);
        ASSERT_LE(u, 0.6);
      }
    }
    EXPECT_EQ(EvaluateFlc2(0.6, 0.6, t), 0.6);
    EXPECT_EQ(EvaluateFlc2(-0.6, -0.6, t), -0.6);
    EXPECT_NEAR(EvaluateFlc2(0.6, -0.6, t), 0.0, 1e-15);
    EXPECT_NEAR(EvaluateFlc2(-0.6, 0.6, t), 0.0, 1e-15);
    EXPECT_EQ(EvaluateFlc2(0.0, 0.0, t), 0.0);
  }
}

TEST(Flc2, ProductInferenceIsTheSumWhereNoActiveCellIsClipped) {
  int checked = 0;
  const auto check = [&](double a, double b) {
    if (std::abs(a + b) > 0.2) return;
    ++checked;
    ASSERT_NEAR(EvaluateFlc2(a, b, TNorm::kProduct), a + b, 1e-15) << a << " " << b;
  };
  for (const double a : SquareGrid()) {
    for (const double b : SquareGrid()) check(a, b);
  }
  Rng rng(11);
  for (int n = 0; n < 100000; ++n) check(rng.Uniform(-0.6, 0.6), rng.Uniform(-0.6, 0.6));
  EXPECT_GT(checked, 40000);  // about 30% of the square
}

TEST(Flc2, DefaultTNormIsProduct) {
  EXPECT_EQ(EvaluateFlc2(0.13, -0.37), EvaluateFlc2(0.13, -0.37, TNorm::kProduct));
  // Four rules with unequal strengths: product gives the sum -0.24, min the weighted average
  // (0.35 (-2) + 0.65 (-1) + 0.15 (-1) + 0.15 (0))/(1.3 * 5) = -1.5/6.5.
  EXPECT_NEAR(EvaluateFlc2(0.13, -0.37, TNorm::kProduct), -0.24, 1e-15);
  EXPECT_NEAR(EvaluateFlc2(0.13, -0.37, TNorm::kMinimum), -1.5 / 6.5, 1e-15);
}

TEST(Flc2, InputsOutsideTheUniverseAreClipped) {
  Rng rng(3);
  for (const TNorm t : kBothTNorms) {
    for (int n = 0; n < 10000; ++n) {
      const double a = rng.Uniform(-3.0, 3.0);
      const double b = rng.Uniform(-3.0, 3.0);
      ASSERT_EQ(EvaluateFlc2(a, b, t),
                EvaluateFlc2(std::clamp(a, -0.6, 0.6), std::clamp(b, -0.6, 0.6), t));
    }
    constexpr double kInf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(EvaluateFlc2(kInf, kInf, t), 0.6);
    EXPECT_EQ(EvaluateFlc2(-kInf, 0.0, t), -0.6);
    EXPECT_TRUE(std::isnan(EvaluateFlc2(std::nan(""), 0.0, t)));
    EXPECT_TRUE(std::isnan(EvaluateFlc2(0.0, std::nan(""), t)));
  }
}

TEST(Flc1, IsClippedLinearInterpolation) {
  for (const double g : Grid(0.9, 3000)) {
    ASSERT_NEAR(EvaluateFlc1(g), std::clamp(std::sqrt(2.0) * g, -0.6, 0.6), 1e-15) << g;
  }
  EXPECT_EQ(EvaluateFlc1(1e9), 0.6);
  EXPECT_EQ(EvaluateFlc1(-1e9), -0.6);
  EXPECT_EQ(EvaluateFlc1(0.0), 0.0);
  EXPECT_TRUE(std::isnan(EvaluateFlc1(std::nan(""))));
}

TEST(SignedDistance, IsTheDistanceToTheSwitchingLine) {
  EXPECT_NEAR(SignedDistance(0.3, 0.1), 0.4 / std::sqrt(2.0), 1e-16);
  EXPECT_NEAR(SignedDistance(0.3, 0.1, 2.0), 0.5 / std::sqrt(5.0), 1e-16);
  EXPECT_EQ(SignedDistance(0.25, -0.25), 0.0);
  // Moving along the unit normal (1, alpha)/sqrt(1 + alpha^2) by d changes G by d.
  const double alpha = 0.7;
  const double d = 0.123;
  const double norm = std::sqrt(1.0 + alpha * alpha);
  EXPECT_NEAR(SignedDistance(0.1 + d / norm, -0.2 + d * alpha / norm, alpha) -
                  SignedDistance(0.1, -0.2, alpha),
              d, 1e-15);
}

TEST(Flc1VsFlc2, EqualWhereTheSumIsSmall) {
  for (const double a : SquareGrid()) {
    for (const double b : SquareGrid()) {
      if (std::abs(a + b) > 0.2) continue;
      ASSERT_NEAR(Flc1OfPair(a, b), EvaluateFlc2(a, b, TNorm::kProduct), 1e-15) << a << " " << b;
    }
  }
}

TEST(Flc1VsFlc2, MaxDifferenceIsFiveHundredthsAtTheSaturationCorners) {
  for (const TNorm t : kBothTNorms) {
    double max_diff = 0.0;
    for (const double a : SquareGrid()) {
      for (const double b : SquareGrid()) {
        max_diff = std::max(max_diff, std::abs(EvaluateFlc2(a, b, t) - Flc1OfPair(a, b)));
      }
    }
    EXPECT_NEAR(max_diff, 0.05, 1e-9) << "t-norm " << static_cast<int>(t);
    EXPECT_NEAR(std::abs(EvaluateFlc2(-0.3, -0.3, t) - Flc1OfPair(-0.3, -0.3)), 0.05, 1e-9);
    EXPECT_NEAR(EvaluateFlc2(-0.3, -0.3, t), -0.55, 1e-15);
    EXPECT_NEAR(EvaluateFlc2(0.3, 0.3, t), 0.55, 1e-15);
  }
}

}  // namespace
}  // namespace rotorlab::fuzzy
