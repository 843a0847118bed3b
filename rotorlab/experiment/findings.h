#pragma once
// What an experiment shows, computed (issue 16; docs/experiment-output.md "findings"): for every
// study, every pair of its controllers on each of its scenarios, on the headline metrics, as a
// paired difference over the seeds with its 95 % Student-t interval and a verdict that claims a
// difference only where that interval excludes 0; for a study declared as a factorial design,
// each factor's main effect and the share of the design's gain each factor explains. Pure; no I/O.
//
// Pairing. Runs of one scenario on one seed met the same disturbance and noise whatever the
// controller, so the difference a − b is taken seed by seed, over the seeds where both runs
// completed and define the metric (diverged runs are failures, not samples).
//
// Honesty rules:
//   n = 0        no entry (nothing to compare)
//   n = 1        no interval; verdict "no detectable difference" (one seed cannot show one)
//   sd = 0       every seed gave the same difference d: the interval is [d, d]. `identical` when
//                d = 0 exactly (the runs agree on every seed); otherwise `constant` (the
//                scenario is deterministic across seeds, e.g. noise-free and undisturbed), and
//                the verdict follows the sign of d: there is no sampling error to allow for.
//
// Main effect of a factor, levels i < j: on each seed the difference y(level j) − y(level i)
// averaged over every combination of the other factors' levels; then the t interval over seeds
// (a = level j, b = level i).
//
// Attribution of a gain from cell R to cell T (both controller labels of the design): with K the
// factors whose levels differ between R and T, and v(S) the value of the cell that has T's levels
// on the factors in S and R's elsewhere, each factor's contribution is its Shapley value
//   φ_i = Σ_{S ⊆ K∖{i}} |S|! (|K| − |S| − 1)! / |K|! · [v(S ∪ {i}) − v(S)],
// seed by seed, so that Σ φ_i = y(T) − y(R) exactly on every seed (the interaction is split evenly
// between the factors involved; with two factors it is also reported on its own). share_pct =
// 100 · mean φ_i / mean gain.

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/experiment/statistics.h"

namespace rotorlab {

// The metrics every study is compared on, in this order (docs/experiment-output.md): a metric
// enters a scenario's findings where at least one seed defines it for both controllers. The last
// two, settling_time_s and overshoot_pct, only on a step scenario (a hover reference): on a
// tracking scenario they measure the take-off.
std::span<const std::string_view> HeadlineMetrics();

enum class FindingKind {
  kPair,         // a, b: controller labels of the study; Δ = a − b
  kMainEffect,   // factor; a, b: its levels (a the later); Δ = y(a) − y(b) over the others
  kAttribution,  // factor; a, b: T's and R's level of it; Δ = the factor's share of the gain
  kInteraction,  // two-factor designs: a, b = T, R; Δ = v(K) − v({1}) − v({2}) + v(∅)
  kGain,         // a = T, b = R (controller labels): the gain the attribution splits
};
std::string_view FindingKindName(FindingKind kind);

enum class Verdict { kABetter, kBBetter, kNoDifference };
std::string_view VerdictName(
    Verdict verdict);  // "a better", "b better", "no detectable difference"

struct Finding {
  FindingKind kind = FindingKind::kPair;
  std::string study;
  std::string scenario;
  std::string_view metric;  // a MetricTable() name
  std::string factor;       // main effects, attributions
  std::string a;
  std::string b;
  std::size_t n = 0;
  double mean_diff = 0.0;  // a − b (attribution: the factor's contribution)
  double sd_diff = 0.0;
  std::optional<double> ci95_low;
  std::optional<double> ci95_high;
  double mean_a = 0.0;     // kPair, kGain: means of a and b over the paired seeds
  double mean_b = 0.0;     //   (main effects: of the level averages; attribution: T and R)
  double win_rate = 0.0;   // share of the seeds on which a is better (ties half)
  std::size_t wins_a = 0;  // seeds on which a is strictly better
  std::size_t wins_b = 0;  // seeds on which b is strictly better
  std::size_t ties = 0;    // seeds with a difference of exactly 0
  bool identical = false;  // every paired difference is exactly 0
  bool constant = false;   // every paired difference is the same (sd = 0), n >= 2
  Verdict verdict = Verdict::kNoDifference;
  // kAttribution: 100 · mean_diff / mean gain (nullopt when the mean gain is 0).
  std::optional<double> share_pct;
};

// The per-seed values of a group's metric: values(group, metric_row)[seed position], nullopt
// where the run is missing, diverged or leaves the metric undefined. group indexes plan.groups,
// metric_row MetricTable().
using GroupMetricValues =
    std::function<std::span<const std::optional<double>>(std::size_t group, std::size_t row)>;

// Every finding of every study, in study order; within a study, scenario by scenario: the pairs
// (in the study's controller order, a before b), then, for a design, the main effects, the gain,
// the attributions and the interaction, each metric in HeadlineMetrics() order.
// `samples`: the length of every group's value span (plan.seeds.size() when not given; a sweep's
// pooled view has grid points × seeds).
std::vector<Finding> ComputeFindings(const ExperimentPlan& plan, const GroupMetricValues& values,
                                     std::optional<std::size_t> samples = std::nullopt);

// Relative strength of a finding for ordering sentences: |mean_diff| / max(|mean_a|, |mean_b|)
// (0 when both means are 0).
double FindingStrength(const Finding& finding);

}  // namespace rotorlab
