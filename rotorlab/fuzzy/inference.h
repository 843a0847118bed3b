#pragma once
// Generic Mamdani/TSK-style inference over a whole rule table (spec §7.3, §7.4): the definition,
// written for clarity, not speed. It loops over every rule (49 for Table 4, 7 for Table 5) and is
// the test oracle for the fast evaluators of fuzzy_sliding_surface.h.
//
//   w_ij = T(mu_i(xi_o), mu_j(xi_sn))            rule strength, T = product or min
//   FLC2 = sum_ij w_ij b_k(i,j) / sum_ij w_ij    centre of gravity of the singletons b_k = 0.2 k
//   FLC1 = sum_k mu_k(G) b_k / sum_k mu_k(G)
// Inputs are clipped to the universe by the partition. If no rule fires (impossible for inputs
// that are not NaN, the sets being a partition of unity) the result is NaN, as in fuzzylite.

#include <cmath>
#include <limits>

#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"
#include "rotorlab/fuzzy/membership.h"
#include "rotorlab/fuzzy/rule_table.h"

namespace rotorlab::fuzzy {

// Conjunction of two membership degrees in [0, 1].
constexpr double ApplyTNorm(TNorm t_norm, double a, double b) {
  switch (t_norm) {
    case TNorm::kProduct:
      return a * b;
    case TNorm::kMinimum:
      return a < b ? a : b;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Centre-of-gravity defuzzifier for singleton consequents (the weighted average).
class SingletonCog {
 public:
  constexpr void Add(double weight, double singleton) {
    sum_weights_ += weight;
    sum_weighted_ += weight * singleton;
  }
  constexpr double sum_weights() const { return sum_weights_; }
  // NaN when no rule fired.
  constexpr double Defuzzify() const {
    return sum_weights_ > 0.0 ? sum_weighted_ / sum_weights_
                              : std::numeric_limits<double>::quiet_NaN();
  }

 private:
  double sum_weights_ = 0.0;
  double sum_weighted_ = 0.0;
};

// Two-input inference: rows of `table` are selected by xi_o, columns by xi_sn, both on
// kFlc2Partition.
inline double InferGeneric(const RuleTable2D& table, double xi_sn, double xi_o, TNorm t_norm) {
  SingletonCog cog;
  for (const Label row : kAllLabels) {
    for (const Label column : kAllLabels) {
      const double w = ApplyTNorm(t_norm, kFlc2Partition.Membership(row, xi_o),
                                  kFlc2Partition.Membership(column, xi_sn));
      cog.Add(w, OutputSingleton(table.Output(row, column)));
    }
  }
  return cog.Defuzzify();
}

// Single-input inference on kFlc1Partition (the signed distance G).
inline double InferGeneric(const RuleTable1D& table, double g) {
  SingletonCog cog;
  for (const Label input : kAllLabels) {
    cog.Add(kFlc1Partition.Membership(input, g), OutputSingleton(table.Output(input)));
  }
  return cog.Defuzzify();
}

}  // namespace rotorlab::fuzzy
