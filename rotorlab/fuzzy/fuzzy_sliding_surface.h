#pragma once
// The two fuzzy reaching laws of the paper, as fast evaluators (spec §7.3, §7.4).
//
// Universe of discourse +-0.6, seven triangular input sets with centres 0.2 j (j = -3..3: NB, NM,
// NS, Z, PS, PM, PB) and half-width 0.2, inputs clipped to the universe first; output singletons
// b_k = 0.2 k; centre-of-gravity (weighted average) defuzzification.
//   FLC2(xi_sn, xi_o): the corrected 7x7 table (Table 4 with erratum E17), k(i, j) = clip(i + j,
//   -3, 3)
//                      with i the L_o set and j the L_sn set; product (default) or min t-norm.
//                      Only the (at most four) active rules are evaluated.
//   FLC1(G):           the single-dimension table (Table 5) on the signed distance
//                      G = (xi_sn + alpha xi_o)/sqrt(1 + alpha^2); centres 0.2 k/sqrt(2),
//                      half-width 0.2/sqrt(2), G clipped to +-0.6/sqrt(2); two active rules.

#include <array>
#include <string_view>
#include <utility>

namespace rotorlab::fuzzy {

enum class TNorm { kProduct, kMinimum };
// The names scenario files use.
inline constexpr std::array<std::pair<std::string_view, TNorm>, 2> kTNormNames{{
    {"product", TNorm::kProduct},
    {"min", TNorm::kMinimum},
}};

inline constexpr double kUniverse = 0.6;

// FLC2 output in [-0.6, 0.6].
double EvaluateFlc2(double xi_sn, double xi_o, TNorm t_norm = TNorm::kProduct);

// FLC1 output in [-0.6, 0.6] for the signed distance g.
double EvaluateFlc1(double g);

// Signed distance of (xi_sn, xi_o) from the switching line xi_sn + alpha xi_o = 0 (eq. 27).
double SignedDistance(double xi_sn, double xi_o, double alpha = 1.0);

}  // namespace rotorlab::fuzzy
