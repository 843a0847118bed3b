// FLL export (fuzzylite 6 text): structure, rules, channel comments and errors. The numerical
// agreement with fuzzylite itself is in fuzzylite_agreement_test.cc.

#include "rotorlab/fuzzy/fll_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotorlab/fuzzy/input_scaling.h"

namespace rotorlab::fuzzy {
namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

int CountPrefix(const std::vector<std::string>& lines, const std::string& prefix) {
  int n = 0;
  for (const auto& l : lines) n += l.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

bool HasLine(const std::vector<std::string>& lines, const std::string& line) {
  for (const auto& l : lines) {
    if (l == line) return true;
  }
  return false;
}

TEST(FllExport, FsmcEngineStructure) {
  const auto lines = Lines(ExportFll(FllEngineKind::kFsmc, TNorm::kProduct));
  EXPECT_TRUE(HasLine(lines, "Engine: rotorlab_fsmc"));
  EXPECT_TRUE(HasLine(lines, "InputVariable: Lsn"));
  EXPECT_TRUE(HasLine(lines, "InputVariable: Lo"));
  EXPECT_TRUE(HasLine(lines, "OutputVariable: u"));
  EXPECT_EQ(CountPrefix(lines, "  range: -0.6 0.6"), 3);
  EXPECT_EQ(CountPrefix(lines, "  lock-range: true"), 2);
  EXPECT_EQ(CountPrefix(lines, "  term: "), 21);
  EXPECT_TRUE(HasLine(lines, "  term: NB Triangle -0.8 -0.6 -0.4"));
  EXPECT_TRUE(HasLine(lines, "  term: Z Triangle -0.2 0 0.2"));
  EXPECT_TRUE(HasLine(lines, "  term: PB Triangle 0.4 0.6 0.8"));
  EXPECT_TRUE(HasLine(lines, "  term: PB Constant 0.6"));
  EXPECT_TRUE(HasLine(lines, "  term: NS Constant -0.2"));
  EXPECT_TRUE(HasLine(lines, "  defuzzifier: WeightedAverage TakagiSugeno"));
  EXPECT_TRUE(HasLine(lines, "  aggregation: none"));
  EXPECT_TRUE(HasLine(lines, "  conjunction: AlgebraicProduct"));
  EXPECT_TRUE(HasLine(lines, "  activation: General"));
  EXPECT_EQ(CountPrefix(lines, "  rule: "), 49);
  EXPECT_TRUE(HasLine(lines, "  rule: if Lo is PB and Lsn is NB then u is Z"));
  EXPECT_TRUE(HasLine(lines, "  rule: if Lo is NB and Lsn is PS then u is NM"));  // E17
  EXPECT_TRUE(HasLine(lines, "  rule: if Lo is Z and Lsn is Z then u is Z"));
  EXPECT_EQ(CountPrefix(lines, "# channel"), 0);
}

TEST(FllExport, MinimumTNorm) {
  const auto lines = Lines(ExportFll(FllEngineKind::kFsmc, TNorm::kMinimum));
  EXPECT_TRUE(HasLine(lines, "  conjunction: Minimum"));
  EXPECT_EQ(CountPrefix(lines, "  conjunction: AlgebraicProduct"), 0);
}

TEST(FllExport, DlsdfEngineStructure) {
  const auto lines = Lines(ExportFll(FllEngineKind::kDlsdf));
  EXPECT_TRUE(HasLine(lines, "Engine: rotorlab_dlsdf"));
  EXPECT_TRUE(HasLine(lines, "InputVariable: G"));
  EXPECT_EQ(CountPrefix(lines, "InputVariable: "), 1);
  EXPECT_EQ(CountPrefix(lines, "  term: "), 14);
  EXPECT_EQ(CountPrefix(lines, "  rule: "), 7);
  EXPECT_TRUE(HasLine(lines, "  rule: if G is NB then u is NB"));
  EXPECT_TRUE(HasLine(lines, "  rule: if G is PM then u is PM"));
  // The range is +-0.6/sqrt(2), written so that it reads back as the same double.
  bool found = false;
  for (const auto& l : lines) {
    double lo = 0.0, hi = 0.0;
    if (std::sscanf(l.c_str(), "  range: %lf %lf", &lo, &hi) == 2 && lo != -0.6) {
      found = true;
      EXPECT_EQ(hi, 3.0 / (5.0 * std::sqrt(2.0)));
      EXPECT_EQ(lo, -hi);
    }
  }
  EXPECT_TRUE(found);
}

TEST(FllExport, ChannelCommentHasTheScalingGains) {
  const FllChannelInfo x{"x", 0.8, 0.3, 0.2};
  const std::string text = ExportFll(FllEngineKind::kFsmc, TNorm::kProduct, x);
  const auto lines = Lines(text);
  ASSERT_EQ(CountPrefix(lines, "# channel x: lambda=0.8, phi_s=0.3, beta_r=0.2, g_sn="), 1);
  double g_sn = 0.0, g_o = 0.0;
  for (const auto& l : lines) {
    if (l.rfind("# channel", 0) == 0) {
      const auto p = l.find("g_sn=");
      ASSERT_EQ(std::sscanf(l.c_str() + p, "g_sn=%lf, g_o=%lf", &g_sn, &g_o), 2);
    }
  }
  // Spec §7.2: g_sn = 0.6 sqrt(1 + lambda^2)/phi_s, g_o = (beta_r/lambda) g_sn.
  EXPECT_DOUBLE_EQ(g_sn, 0.6 * std::sqrt(1.64) / 0.3);
  EXPECT_DOUBLE_EQ(g_o, 0.25 * 0.6 * std::sqrt(1.64) / 0.3);
  // The rule base does not depend on the channel.
  const std::string plain = ExportFll(FllEngineKind::kFsmc, TNorm::kProduct);
  EXPECT_EQ(text.substr(text.find("Engine:")), plain.substr(plain.find("Engine:")));
}

TEST(FllExport, InvalidChannelThrows) {
  EXPECT_THROW(ExportFll(FllEngineKind::kFsmc, TNorm::kProduct, FllChannelInfo{"", 1, 1, 0.2}),
               std::invalid_argument);
  EXPECT_THROW(ExportFll(FllEngineKind::kFsmc, TNorm::kProduct,
                         FllChannelInfo{"x\nEngine: evil", 1, 1, 0.2}),
               std::invalid_argument);
  EXPECT_THROW(ExportFll(FllEngineKind::kDlsdf, TNorm::kProduct, FllChannelInfo{"x", 0, 1, 0.2}),
               std::invalid_argument);
  EXPECT_THROW(ExportFll(FllEngineKind::kDlsdf, TNorm::kProduct, FllChannelInfo{"x", 1, -1, 0.2}),
               std::invalid_argument);
  EXPECT_THROW(
      ExportFll(FllEngineKind::kDlsdf, TNorm::kProduct, FllChannelInfo{"x", 1, 1, std::nan("")}),
      std::invalid_argument);
}

TEST(ScalingGains, SpecFormulaAndDefaultChannels) {
  // phi/theta defaults (spec §7.5): lambda 10, phi_s 0.3, beta_r 0.2.
  const ScalingGains g = CalcScalingGains(10.0, 0.3, 0.2);
  EXPECT_DOUBLE_EQ(g.g_sn, 0.6 * std::sqrt(101.0) / 0.3);
  EXPECT_DOUBLE_EQ(g.g_o, 0.02 * g.g_sn);
  // Unclipped xi_sn = g_sn L_sn = 0.6 s/phi_s with L_sn = s/sqrt(1 + lambda^2).
  const double s = 0.05;
  EXPECT_NEAR(g.g_sn * s / std::sqrt(101.0), 0.6 * s / 0.3, 1e-15);
  EXPECT_EQ(CalcScalingGains(1.0, 0.3, 0.0).g_o, 0.0);
  EXPECT_THROW(CalcScalingGains(-1.0, 0.3, 0.2), std::invalid_argument);
  EXPECT_THROW(CalcScalingGains(1.0, 0.0, 0.2), std::invalid_argument);
  EXPECT_THROW(CalcScalingGains(1.0, 0.3, -0.1), std::invalid_argument);
  EXPECT_THROW(CalcScalingGains(std::numeric_limits<double>::infinity(), 0.3, 0.2),
               std::invalid_argument);
}

TEST(FllExport, Names) {
  EXPECT_EQ(ParseFllEngineKind(FllEngineKindName(FllEngineKind::kFsmc)), FllEngineKind::kFsmc);
  EXPECT_EQ(ParseFllEngineKind(FllEngineKindName(FllEngineKind::kDlsdf)), FllEngineKind::kDlsdf);
  EXPECT_FALSE(ParseFllEngineKind("sdf").has_value());
  EXPECT_EQ(ParseTNorm(TNormName(TNorm::kProduct)), TNorm::kProduct);
  EXPECT_EQ(ParseTNorm(TNormName(TNorm::kMinimum)), TNorm::kMinimum);
  EXPECT_FALSE(ParseTNorm("max").has_value());
}

}  // namespace
}  // namespace rotorlab::fuzzy
