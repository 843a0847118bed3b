#pragma once
// The rule bases of the fuzzy reaching laws as data (spec §7.3 corrected Table 4, §7.4 Table 5).
//
// Table 4 (FSMC): rows are the L_o set i, columns the L_sn set j, the cell is the output label
// k(i, j) = clip(i + j, -3, 3). The paper's row NB has NB in its fifth cell; erratum E17 restores
// the Toeplitz pattern with NM there. Table 5 (SDF-SMC): IF G is G_k THEN u is B_k.
// Test T-C3 checks every cell against the spec's printed table and the formula.

#include <array>
#include <cstddef>

#include "rotorlab/fuzzy/membership.h"

namespace rotorlab::fuzzy {

struct RuleTable2D {
  // Rows in the order the spec prints them, top to bottom: L_o = PB, PM, PS, Z, NS, NM, NB.
  // Columns left to right: L_sn = NB, NM, NS, Z, PS, PM, PB.
  std::array<std::array<Label, kNumSets>, kNumSets> printed_rows;

  // Consequent of "if L_o is row and L_sn is column".
  constexpr Label Output(Label row, Label column) const {
    return printed_rows[static_cast<std::size_t>(kMaxIndex - LabelIndex(row))]
                       [static_cast<std::size_t>(LabelIndex(column) + kMaxIndex)];
  }
};

struct RuleTable1D {
  // Consequent of "if G is G_k", for k = NB..PB in that order.
  std::array<Label, kNumSets> outputs;

  constexpr Label Output(Label input) const {
    return outputs[static_cast<std::size_t>(LabelIndex(input) + kMaxIndex)];
  }
};

// clang-format off
inline constexpr RuleTable2D kTable4 = [] {
  using enum Label;
  return RuleTable2D{{{
      // L_sn:  NB   NM   NS   Z    PS   PM   PB      L_o
      {{        kZ,  kPS, kPM, kPB, kPB, kPB, kPB }},  // PB
      {{        kNS, kZ,  kPS, kPM, kPB, kPB, kPB }},  // PM
      {{        kNM, kNS, kZ,  kPS, kPM, kPB, kPB }},  // PS
      {{        kNB, kNM, kNS, kZ,  kPS, kPM, kPB }},  // Z
      {{        kNB, kNB, kNM, kNS, kZ,  kPS, kPM }},  // NS
      {{        kNB, kNB, kNB, kNM, kNS, kZ,  kPS }},  // NM
      {{        kNB, kNB, kNB, kNB, kNM, kNS, kZ  }},  // NB (fifth cell NM: erratum E17)
  }}};
}();

inline constexpr RuleTable1D kTable5 = [] {
  using enum Label;
  return RuleTable1D{{ kNB, kNM, kNS, kZ, kPS, kPM, kPB }};
}();
// clang-format on

}  // namespace rotorlab::fuzzy
