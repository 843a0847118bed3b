#pragma once
// The paper's Table 2 ("required performance"), as this project reads it (spec §14–§16): each
// requirement, the criterion it is judged by and the verdict for one scenario × controller group
// of an executed experiment. Pure; the edge (io/experiment_writer.cc) only formats the table.

#include <span>
#include <string_view>

#include "rotorlab/experiment/summary.h"

namespace rotorlab {

enum class RequirementRule {
  kNoFailure,             // no diverged run
  kEveryRunZero,          // metric == 0 in every run where defined
  kEveryRunBelow,         // metric < limit in every run where defined
  kEveryRunDefinedBelow,  // defined and < limit in every run
  kMeanBelow,             // mean over the completed runs < limit
};

struct Requirement {
  std::string_view requirement;  // "Chattering below 1 %"
  std::string_view criterion;    // how it is judged, in Markdown
  std::string_view metric;       // a MetricTable() name; empty for kNoFailure
  RequirementRule rule;
  double limit;
};

enum class RequirementVerdict { kPass, kFail, kNotApplicable };

// The rows of the table, in the order summary.md prints them.
std::span<const Requirement> Table2Requirements();

// The verdict for `group` (null: the group ran no run). A diverged run has no valid value (its log
// is truncated) and fails every "every run" requirement; the means are over the completed runs.
// Not applicable where no run defines the metric.
RequirementVerdict Judge(const Requirement& requirement, const GroupSummary* group);

// "PASS", "FAIL", "n/a".
std::string_view VerdictText(RequirementVerdict verdict);

}  // namespace rotorlab
