#pragma once
// The text of `rotorlab tune`'s result files (docs/tuning.md); the CLI writes it atomically. The
// numbers come from experiment/tuning.h; this file only formats them.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rotorlab/experiment/tuning.h"

namespace rotorlab::io {

// history.csv: evaluation,iteration,<param keys>,objective,best_so_far,failed,failure,
// diverged_runs,<term labels>; evaluation is 1-based; numbers in shortest round-trip form; a
// failed candidate's term fields are empty.
std::string FormatHistoryCsv(std::span<const TuningParam> params, const Objective& objective,
                             const std::vector<TuningEvaluation>& history);

// holdout.csv: quantity,before,after,change_pct, one row per HoldoutRows() entry. An undefined
// value is an empty field.
std::string FormatHoldoutCsv(const Objective& objective, const HoldoutComparison& comparison);

struct HoldoutReportInfo {
  std::string controller;  // label
  std::string method;
  std::uint64_t optimizer_seed = 0;
  std::size_t evaluations = 0;
  std::vector<std::uint64_t> tuning_seeds;
  std::vector<std::string> tuned_overrides;
};

// holdout.md: what was tuned, how, the tuned values, and the holdout.csv table for people.
std::string FormatHoldoutMarkdown(const Objective& objective, const HoldoutComparison& comparison,
                                  const HoldoutReportInfo& info);

}  // namespace rotorlab::io
