#pragma once
// Linguistic labels, the triangular membership function and the uniform seven-set partition of the
// fuzzy reaching laws (spec §7.3 input sets, §7.4 sets of G).
//
// A partition is described by its index scale s (sets per unit of input): centres c_j = j/s for
// j = -3..3 (NB..PB), half-width 1/s, universe [-3/s, 3/s]. Inputs are clipped to the universe
// first, so the end triangles act as shoulders. Inside the universe
//   mu_j(x) = max(0, 1 - |x - c_j| s),   sum_j mu_j = 1,   sum_j mu_j c_j = x.
// FLC2 inputs: s = 5 (centres 0.2 j, universe +-0.6). FLC1 input G: s = 5 sqrt(2) (centres
// 0.2 j/sqrt(2), universe +-0.6/sqrt(2)). Centres are j/s rather than j*(1/s) so that 3/5 is
// exactly the double 0.6 (0.2*3 is not).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"

namespace rotorlab::fuzzy {

// The seven labels; the enumerator value is the set index j (centre j/s, output singleton j/5).
enum class Label : std::int8_t { kNB = -3, kNM = -2, kNS = -1, kZ = 0, kPS = 1, kPM = 2, kPB = 3 };

inline constexpr int kNumSets = 7;
inline constexpr int kMaxIndex = 3;  // indices run -kMaxIndex..kMaxIndex

// All labels in increasing order (NB first).
inline constexpr std::array<Label, kNumSets> kAllLabels = {
    Label::kNB, Label::kNM, Label::kNS, Label::kZ, Label::kPS, Label::kPM, Label::kPB};

constexpr int LabelIndex(Label label) {
  return static_cast<int>(label);
}

// Requires -3 <= index <= 3.
constexpr Label LabelFromIndex(int index) {
  return static_cast<Label>(index);
}

// "NB", "NM", "NS", "Z", "PS", "PM", "PB" (the spec's and the FLL files' term names).
constexpr std::string_view LabelName(Label label) {
  constexpr std::array<std::string_view, kNumSets> kNames = {"NB", "NM", "NS", "Z",
                                                             "PS", "PM", "PB"};
  return kNames[static_cast<std::size_t>(LabelIndex(label) + kMaxIndex)];
}

// Output singleton b_k = 0.2 k (spec §7.3, Fig. 6), the same for FLC1 and FLC2.
constexpr double OutputSingleton(Label label) {
  return LabelIndex(label) / 5.0;
}

// Triangle with apex 1 at `centre`, zero at centre +- half_width: max(0, 1 - |x - centre|/hw).
constexpr double TriangularMembership(double x, double centre, double half_width) {
  const double d = x < centre ? centre - x : x - centre;
  const double mu = 1.0 - d / half_width;
  return mu > 0.0 ? mu : 0.0;
}

// The two sets that can be active at an input: `lower` and lower + 1, with memberships
// mu_lower + mu_upper = 1 (all other sets have membership 0).
struct ActivePair {
  int lower;  // -3..2
  double mu_lower;
  double mu_upper;
};

class UniformPartition {
 public:
  constexpr explicit UniformPartition(double index_scale) : index_scale_(index_scale) {}

  constexpr double index_scale() const { return index_scale_; }
  // Centre of set j; j may lie outside -3..3 (used for the FLL shoulder vertices).
  constexpr double centre(int j) const { return j / index_scale_; }
  constexpr double half_width() const { return 1.0 / index_scale_; }
  constexpr double limit() const { return kMaxIndex / index_scale_; }

  constexpr double Clip(double x) const { return std::clamp(x, -limit(), limit()); }

  // Definition form (slow, clear; test oracle): the triangle of set `label` at the clipped input,
  // evaluated in index units x s, where centres are the integers j and the half-width is 1, so
  // that memberships are exactly 0 or 1 at the centres (0.6 - 0.4 is not exactly 0.2).
  constexpr double Membership(Label label, double x) const {
    const double u = std::clamp(x * index_scale_, -double{kMaxIndex}, double{kMaxIndex});
    return TriangularMembership(u, LabelIndex(label), 1.0);
  }

  // Fast form by index arithmetic: u = clip(x s, +-3), lower = floor(u) (2 at u = 3),
  // mu_upper = u - lower. Requires x not NaN.
  ActivePair Locate(double x) const {
    const double u = std::clamp(x * index_scale_, -double{kMaxIndex}, double{kMaxIndex});
    const int lower = std::min(static_cast<int>(std::floor(u)), kMaxIndex - 1);
    const double t = u - lower;
    return {lower, 1.0 - t, t};
  }

 private:
  double index_scale_;
};

// FLC2 inputs xi_sn, xi_o: centres 0.2 j, universe +-0.6 (spec §7.3).
inline constexpr UniformPartition kFlc2Partition{5.0};
static_assert(kFlc2Partition.limit() == kUniverse);
// FLC1 input G: centres 0.2 j/sqrt(2), universe +-0.6/sqrt(2) = +-0.42426 (spec §7.4).
inline constexpr UniformPartition kFlc1Partition{5.0 * std::numbers::sqrt2};

}  // namespace rotorlab::fuzzy
