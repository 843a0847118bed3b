#pragma once
// What summary.json and summary.md say the experiment shows (issue 16; docs/experiment-output.md
// "findings", "comparability", "Differences from the paper"): the findings entries, each study's
// design and comparability, the switching-gain warnings, the departures from the paper, and the
// Markdown generated from them. The Markdown is generated from summary.json (not from the C++
// structures), so that summary.md and the report (rotorlab/report, which reads summary.json) say
// exactly the same thing. Pure formatting, no I/O.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/experiment/findings.h"

namespace rotorlab::io {

// summary.json "findings": one object per finding (study, scenario, metric, kind, factor, a, b,
// mean_diff, ci95, n, verdict, and the extras the sentences use).
nlohmann::json FindingsToJson(const std::vector<Finding>& findings);

// A study's "design" (null without one) and "comparability" (dotted key -> {label -> value}, the
// value typed: a number, true/false, null, else the text; a label without the key left out).
nlohmann::json DesignToJson(const ExperimentStudy& study);
nlohmann::json ComparabilityToJson(const ExperimentStudy& study);

// A tuned study's "tuning" (null without one): the spec, and per tuned label its params, the
// tuned values (key -> number), the objective at the start and at the best point on the training
// seeds, and the evaluations.
nlohmann::json TuningToJson(const ExperimentStudy& study);

// summary.json "switching_gain_warnings": every group whose sliding-mode switching gain is below
// the disturbance bound of its scenario (sim/gain_check.h), one entry per channel.
nlohmann::json GainWarningsToJson(const ExperimentPlan& plan);

// summary.json "differences_from_paper": every setting where the runs depart from the paper's
// description, with where the choice comes from, the value used and the studies of this
// experiment that measure its effect (those whose comparability varies it).
nlohmann::json DifferencesFromPaperToJson(const ExperimentPlan& plan);

// ---- Markdown, from summary.json ----

// The block under a study's title: the Findings paragraph of each scenario (strongest first), a
// design's effects and attribution table, what differs between the controllers (the
// comparability table) and the switching-gain warnings of its groups. Empty for an unknown study.
std::string FormatStudyPreambleMarkdown(const nlohmann::json& summary, std::string_view study);

// Every finding of every study as tables (the appendix section "All pairwise findings").
std::string FormatFindingsAppendixMarkdown(const nlohmann::json& summary);

// The "Differences from the paper" list (without its heading).
std::string FormatDifferencesMarkdown(const nlohmann::json& summary);

// The markers summary.md puts around the blocks above, so that the report can put its own
// rendering of the same JSON in their place (rotorlab/report/findings_html.h).
inline constexpr std::string_view kPreambleBegin = "<!-- rotorlab:study-preamble ";  // + name -->
inline constexpr std::string_view kDifferencesBegin = "<!-- rotorlab:differences -->";
inline constexpr std::string_view kBlockEnd = "<!-- rotorlab:end -->";

}  // namespace rotorlab::io
