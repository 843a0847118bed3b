#include "rotorlab/fuzzy/fll_export.h"

#include <fmt/format.h>

#include <cctype>
#include <stdexcept>
#include <string_view>

#include "rotorlab/fuzzy/input_scaling.h"
#include "rotorlab/fuzzy/membership.h"
#include "rotorlab/fuzzy/rule_table.h"

namespace rotorlab::fuzzy {
namespace {

// Shortest text that reads back as the same double (fmt's default for "{}").
std::string Num(double x) {
  return fmt::format("{}", x);
}

void AppendLine(std::string& out, std::string_view line) {
  out.append(line);
  out.push_back('\n');
}

void AppendInput(std::string& out, std::string_view name, const UniformPartition& partition) {
  AppendLine(out, fmt::format("InputVariable: {}", name));
  AppendLine(out, "  enabled: true");
  AppendLine(out, fmt::format("  range: {} {}", Num(-partition.limit()), Num(partition.limit())));
  // Clips inputs to the range, which turns the end triangles into shoulders.
  AppendLine(out, "  lock-range: true");
  for (const Label label : kAllLabels) {
    const int j = LabelIndex(label);
    AppendLine(out, fmt::format("  term: {} Triangle {} {} {}", LabelName(label),
                                Num(partition.centre(j - 1)), Num(partition.centre(j)),
                                Num(partition.centre(j + 1))));
  }
}

void AppendOutput(std::string& out) {
  AppendLine(out, "OutputVariable: u");
  AppendLine(out, "  enabled: true");
  AppendLine(out, fmt::format("  range: {} {}", Num(-kUniverse), Num(kUniverse)));
  AppendLine(out, "  lock-range: false");
  // No aggregation: every fired rule enters the weighted average on its own, as in our
  // sum over rules (with aggregation, rules sharing a consequent would be merged first).
  AppendLine(out, "  aggregation: none");
  AppendLine(out, "  defuzzifier: WeightedAverage TakagiSugeno");
  AppendLine(out, "  default: nan");
  AppendLine(out, "  lock-previous: false");
  for (const Label label : kAllLabels) {
    AppendLine(
        out, fmt::format("  term: {} Constant {}", LabelName(label), Num(OutputSingleton(label))));
  }
}

void AppendRuleBlockHeader(std::string& out, std::string_view name, TNorm t_norm) {
  AppendLine(out, fmt::format("RuleBlock: {}", name));
  AppendLine(out, "  enabled: true");
  AppendLine(out, fmt::format("  conjunction: {}",
                              t_norm == TNorm::kMinimum ? "Minimum" : "AlgebraicProduct"));
  AppendLine(out, "  disjunction: none");
  AppendLine(out, "  implication: none");
  AppendLine(out, "  activation: General");
}

void AppendChannelComment(std::string& out, const FllChannelInfo& channel) {
  if (channel.name.empty()) throw std::invalid_argument("FLL export: empty channel name");
  for (const char c : channel.name) {
    if (std::iscntrl(static_cast<unsigned char>(c))) {
      throw std::invalid_argument("FLL export: channel name must be one line of printable text");
    }
  }
  const ScalingGains gains = CalcScalingGains(channel.lambda, channel.phi_s, channel.beta_r);
  AppendLine(out, fmt::format("# channel {}: lambda={}, phi_s={}, beta_r={}, g_sn={}, g_o={}",
                              channel.name, Num(channel.lambda), Num(channel.phi_s),
                              Num(channel.beta_r), Num(gains.g_sn), Num(gains.g_o)));
}

}  // namespace

std::string ExportFll(FllEngineKind kind, TNorm t_norm,
                      const std::optional<FllChannelInfo>& channel) {
  std::string out;
  const bool fsmc = kind == FllEngineKind::kFsmc;
  AppendLine(
      out, fsmc
               ? "# rotorlab FSMC reaching law: corrected Table 4 (docs/model.md §7.3, erratum E17)"
               : "# rotorlab SDF-SMC reaching law: Table 5 on the signed distance G "
                 "(docs/model.md §7.4)");
  if (channel) AppendChannelComment(out, *channel);
  AppendLine(out,
             "# Lsn = clip(g_sn L_sn, +-0.6) (= 0.6 s/phi_s unclipped), Lo = clip(g_o L_o, +-0.6)");
  AppendLine(
      out,
      "# g_sn = 0.6 sqrt(1 + lambda^2)/phi_s, g_o = (beta_r/lambda) g_sn (docs/model.md §7.2)");
  if (!fsmc) AppendLine(out, "# G = (Lsn + Lo)/sqrt(2) (alpha = 1, eq. 27)");
  AppendLine(out, "# reaching term Psi = u/0.6; the law uses k * Psi");

  AppendLine(out, fmt::format("Engine: {}", fsmc ? "rotorlab_fsmc" : "rotorlab_dlsdf"));
  AppendLine(out, fsmc ? "description: FSMC reaching law FLC2(Lsn, Lo), corrected Table 4"
                       : "description: SDF-SMC reaching law FLC1(G), Table 5");
  if (fsmc) {
    AppendInput(out, "Lsn", kFlc2Partition);
    AppendInput(out, "Lo", kFlc2Partition);
  } else {
    AppendInput(out, "G", kFlc1Partition);
  }
  AppendOutput(out);
  if (fsmc) {
    AppendRuleBlockHeader(out, "table4", t_norm);
    // Rows in the order the spec prints them (Lo = PB first), columns Lsn = NB..PB.
    for (auto row = kAllLabels.rbegin(); row != kAllLabels.rend(); ++row) {
      for (const Label column : kAllLabels) {
        AppendLine(out,
                   fmt::format("  rule: if Lo is {} and Lsn is {} then u is {}", LabelName(*row),
                               LabelName(column), LabelName(kTable4.Output(*row, column))));
      }
    }
  } else {
    AppendRuleBlockHeader(out, "table5", t_norm);
    for (const Label input : kAllLabels) {
      AppendLine(out, fmt::format("  rule: if G is {} then u is {}", LabelName(input),
                                  LabelName(kTable5.Output(input))));
    }
  }
  return out;
}

const char* FllEngineKindName(FllEngineKind kind) {
  return kind == FllEngineKind::kFsmc ? "fsmc" : "dlsdf";
}

std::optional<FllEngineKind> ParseFllEngineKind(const std::string& name) {
  if (name == "fsmc") return FllEngineKind::kFsmc;
  if (name == "dlsdf") return FllEngineKind::kDlsdf;
  return std::nullopt;
}

const char* TNormName(TNorm t_norm) {
  return t_norm == TNorm::kMinimum ? "min" : "product";
}

std::optional<TNorm> ParseTNorm(const std::string& name) {
  if (name == "product") return TNorm::kProduct;
  if (name == "min") return TNorm::kMinimum;
  return std::nullopt;
}

}  // namespace rotorlab::fuzzy
