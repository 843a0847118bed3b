#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotorlab/fuzzy/membership.h"
#include "rotorlab/fuzzy/rule_table.h"

namespace rotorlab::fuzzy {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Output set index of the Table 4 rule "if L_o is set i and L_sn is set j", i, j in -3..3, as a
// table of doubles built from kTable4 at compile time: the evaluator then reads four numbers
// instead of mapping labels and converting integers (a third of FLC2's time).
struct Table4Indices {
  double k[7][7];
};
constexpr Table4Indices kTable4Indices = [] {
  Table4Indices t{};
  for (int i = -kMaxIndex; i <= kMaxIndex; ++i) {
    for (int j = -kMaxIndex; j <= kMaxIndex; ++j) {
      t.k[i + kMaxIndex][j + kMaxIndex] =
          LabelIndex(kTable4.Output(LabelFromIndex(i), LabelFromIndex(j)));
    }
  }
  return t;
}();

double Table4Index(int i, int j) {
  return kTable4Indices.k[i + kMaxIndex][j + kMaxIndex];
}

}  // namespace

double EvaluateFlc2(double xi_sn, double xi_o, TNorm t_norm) {
  if (std::isnan(xi_sn) || std::isnan(xi_o)) return kNaN;
  const ActivePair sn = kFlc2Partition.Locate(xi_sn);
  const ActivePair o = kFlc2Partition.Locate(xi_o);
  // Only the four cells (o.lower + a, sn.lower + b), a, b in {0, 1}, can fire. Rule outputs stay
  // in index units and are divided by 5 once, so that e.g. the PB singleton is exactly
  // 3/5 = 0.6 (0.2 * 3 is not).
  const double k00 = Table4Index(o.lower, sn.lower);
  const double k01 = Table4Index(o.lower, sn.lower + 1);
  const double k10 = Table4Index(o.lower + 1, sn.lower);
  const double k11 = Table4Index(o.lower + 1, sn.lower + 1);
  double w00, w01, w10, w11;
  if (t_norm == TNorm::kMinimum) {
    w00 = std::min(o.mu_lower, sn.mu_lower);
    w01 = std::min(o.mu_lower, sn.mu_upper);
    w10 = std::min(o.mu_upper, sn.mu_lower);
    w11 = std::min(o.mu_upper, sn.mu_upper);
  } else {
    w00 = o.mu_lower * sn.mu_lower;
    w01 = o.mu_lower * sn.mu_upper;
    w10 = o.mu_upper * sn.mu_lower;
    w11 = o.mu_upper * sn.mu_upper;
  }
  const double weighted = (w00 * k00 + w11 * k11) + (w01 * k01 + w10 * k10);
  const double weights = (w00 + w11) + (w01 + w10);
  // Rounding can leave the hull of the singletons by an ulp; the range +-0.6 is a contract.
  return std::clamp(weighted / (5.0 * weights), -kUniverse, kUniverse);
}

double EvaluateFlc1(double g) {
  if (std::isnan(g)) return kNaN;
  const ActivePair a = kFlc1Partition.Locate(g);
  // Two active rules; with Table 5 (k -> k) this is a linear interpolation between singletons.
  const double k0 = LabelIndex(kTable5.Output(LabelFromIndex(a.lower)));
  const double k1 = LabelIndex(kTable5.Output(LabelFromIndex(a.lower + 1)));
  return std::clamp((a.mu_lower * k0 + a.mu_upper * k1) / (5.0 * (a.mu_lower + a.mu_upper)),
                    -kUniverse, kUniverse);
}

double SignedDistance(double xi_sn, double xi_o, double alpha) {
  return (xi_sn + alpha * xi_o) / std::sqrt(1.0 + alpha * alpha);
}

}  // namespace rotorlab::fuzzy
