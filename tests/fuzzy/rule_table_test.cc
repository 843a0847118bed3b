// T-C3: the rule tables, cell by cell, against the spec's corrected Table 4 (§7.3) and Table 5.

#include "rotorlab/fuzzy/rule_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string_view>

namespace rotorlab::fuzzy {
namespace {

// The spec's Table 4 as printed (rows L_o = PB..NB top to bottom, columns L_sn = NB..PB), with
// the E17 correction (row NB, fifth cell NM).
constexpr std::string_view kSpecRowLabels[7] = {"PB", "PM", "PS", "Z", "NS", "NM", "NB"};
constexpr std::string_view kSpecColumnLabels[7] = {"NB", "NM", "NS", "Z", "PS", "PM", "PB"};
constexpr std::string_view kSpecTable4[7][7] = {
    {"Z", "PS", "PM", "PB", "PB", "PB", "PB"},  // PB
    {"NS", "Z", "PS", "PM", "PB", "PB", "PB"},  // PM
    {"NM", "NS", "Z", "PS", "PM", "PB", "PB"},  // PS
    {"NB", "NM", "NS", "Z", "PS", "PM", "PB"},  // Z
    {"NB", "NB", "NM", "NS", "Z", "PS", "PM"},  // NS
    {"NB", "NB", "NB", "NM", "NS", "Z", "PS"},  // NM
    {"NB", "NB", "NB", "NB", "NM", "NS", "Z"},  // NB
};

Label LabelNamed(std::string_view name) {
  for (const Label label : kAllLabels) {
    if (LabelName(label) == name) return label;
  }
  ADD_FAILURE() << "unknown label " << name;
  return Label::kZ;
}

TEST(RuleTable, Table4MatchesTheSpecCellByCell) {
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 7; ++c) {
      const Label row = LabelNamed(kSpecRowLabels[r]);
      const Label column = LabelNamed(kSpecColumnLabels[c]);
      EXPECT_EQ(LabelName(kTable4.Output(row, column)), kSpecTable4[r][c])
          << "L_o " << kSpecRowLabels[r] << ", L_sn " << kSpecColumnLabels[c];
    }
  }
}

TEST(RuleTable, Table4IsClippedSumOfIndices) {
  for (int i = -3; i <= 3; ++i) {
    for (int j = -3; j <= 3; ++j) {
      EXPECT_EQ(LabelIndex(kTable4.Output(LabelFromIndex(i), LabelFromIndex(j))),
                std::clamp(i + j, -3, 3))
          << "i " << i << ", j " << j;
    }
  }
}

TEST(RuleTable, Table4HasTheE17Correction) {
  // The paper printed NB in row NB, column PS; the Toeplitz pattern gives NM.
  EXPECT_EQ(kTable4.Output(Label::kNB, Label::kPS), Label::kNM);
  EXPECT_EQ(kTable4.printed_rows[6][4], Label::kNM);
}

TEST(RuleTable, Table4IsOddSymmetric) {
  for (int i = -3; i <= 3; ++i) {
    for (int j = -3; j <= 3; ++j) {
      EXPECT_EQ(LabelIndex(kTable4.Output(LabelFromIndex(-i), LabelFromIndex(-j))),
                -LabelIndex(kTable4.Output(LabelFromIndex(i), LabelFromIndex(j))));
    }
  }
}

TEST(RuleTable, Table5IsTheIdentity) {
  const std::string_view spec_table5[7] = {"NB", "NM", "NS", "Z", "PS", "PM", "PB"};
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(LabelName(kTable5.Output(kAllLabels[static_cast<std::size_t>(k)])), spec_table5[k]);
  }
}

}  // namespace
}  // namespace rotorlab::fuzzy
