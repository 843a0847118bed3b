#include "rotorlab/experiment/requirements.h"

#include <array>

namespace rotorlab {
namespace {

using Rule = RequirementRule;

constexpr std::array kRequirements = {
    Requirement{"Stable", "no diverged run", "", Rule::kNoFailure, 0.0},
    Requirement{"No deviation after the disturbance", "`deviation_count` = 0 in every run",
                "deviation_count", Rule::kEveryRunZero, 0.0},
    Requirement{"Returns after a deviation", "`remains_deviated` = 0 in every run",
                "remains_deviated", Rule::kEveryRunZero, 0.0},
    Requirement{"Chattering below 1 %", "mean `chattering_tracking_pct` < 1",
                "chattering_tracking_pct", Rule::kMeanBelow, 1.0},
    Requirement{"Steady-state error below 0.1 m", "mean `steady_state_error_m` < 0.1",
                "steady_state_error_m", Rule::kMeanBelow, 0.1},
    Requirement{"Settling within 10 s",
                "`settling_time_s` defined and < 10 in every run (n/a when never defined)",
                "settling_time_s", Rule::kEveryRunDefinedBelow, 10.0},
    Requirement{"Overshoot below 10 %", "`overshoot_pct` < 10 in every run where defined",
                "overshoot_pct", Rule::kEveryRunBelow, 10.0},
    Requirement{"Estimation delay below 0.1 s", "`pe_delay_s` < 0.1 in every run where defined",
                "pe_delay_s", Rule::kEveryRunBelow, 0.1},
    Requirement{"Control energy within 10 % of the ideal",
                "mean `control_energy_excess_tracking_pct` < 10",
                "control_energy_excess_tracking_pct", Rule::kMeanBelow, 10.0},
};

}  // namespace

std::span<const Requirement> Table2Requirements() {
  return kRequirements;
}

RequirementVerdict Judge(const Requirement& req, const GroupSummary* g) {
  using V = RequirementVerdict;
  if (g == nullptr || g->runs == 0) return V::kNotApplicable;
  if (req.rule == Rule::kNoFailure) return g->failures == 0 ? V::kPass : V::kFail;
  const bool every_run = req.rule != Rule::kMeanBelow;
  if (every_run && g->failures > 0) return V::kFail;
  const MetricSummary* ms = FindMetricSummary(*g, req.metric);
  if (ms == nullptr || !ms->stats) return V::kNotApplicable;
  const SampleStats& s = *ms->stats;
  const auto pass_if = [](bool ok) { return ok ? V::kPass : V::kFail; };
  switch (req.rule) {
    case Rule::kNoFailure:
      break;
    case Rule::kEveryRunZero:
      return pass_if(s.max <= 0.0);
    case Rule::kEveryRunBelow:
      return pass_if(s.max < req.limit);
    case Rule::kEveryRunDefinedBelow:
      return pass_if(ms->undefined == 0 && s.max < req.limit);
    case Rule::kMeanBelow:
      return pass_if(s.mean < req.limit);
  }
  return V::kNotApplicable;
}

std::string_view VerdictText(RequirementVerdict verdict) {
  switch (verdict) {
    case RequirementVerdict::kPass:
      return "PASS";
    case RequirementVerdict::kFail:
      return "FAIL";
    case RequirementVerdict::kNotApplicable:
      break;
  }
  return "n/a";
}

}  // namespace rotorlab
