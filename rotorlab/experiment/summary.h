#pragma once
// Per scenario x controller statistics of an executed experiment, and the paired comparison of
// each controller against the plan's baseline on the same scenario and seeds. Pure; no I/O.
//
// A diverged run counts towards the failure rate and is left out of every metric's statistics (its
// metrics describe a truncated log); a metric undefined for a run (nullopt) is left out of that
// metric's statistics and counted in `undefined`. Every metric of MetricTable() has an entry, in
// table order, even when no run defines it (stats empty).

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/experiment/findings.h"
#include "rotorlab/experiment/runner.h"
#include "rotorlab/experiment/statistics.h"
#include "rotorlab/experiment/timing.h"

namespace rotorlab {

// Which way is better for a metric of MetricTable(); nullopt for values that are references, not
// scores (control_energy_ref_J). Unknown names: nullopt.
std::optional<Better> MetricBetter(std::string_view metric);

struct MetricSummary {
  std::string_view metric;  // a MetricTable() name
  std::optional<SampleStats> stats;
  std::size_t undefined = 0;                    // runs (not diverged) where the metric is undefined
  std::optional<PairedComparison> vs_baseline;  // absent for the baseline itself or without one
};

struct GroupSummary {
  std::string scenario;
  std::string controller;
  std::size_t runs = 0;      // records present for this group
  std::size_t failures = 0;  // diverged
  double failure_rate = 0.0;
  std::vector<MetricSummary> metrics;  // MetricTable() order
  // M9, measured in the loop: mean of the runs' mean compute time, max of their p99, mean wall
  // time.
  double compute_mean_us = 0.0;
  double compute_p99_us = 0.0;
  double wall_time_mean_s = 0.0;
  // The dedicated timing pass (experiment/timing.h), when the caller ran one: the Table 6 column.
  std::optional<ReplayTiming> replay;
};

struct ExperimentSummary {
  std::optional<std::string> baseline;
  std::size_t runs_planned = 0;
  std::size_t runs_done = 0;
  std::vector<GroupSummary> groups;  // plan.groups order
  // Every study's pairwise comparisons (and a design's effects) on the headline metrics
  // (experiment/findings.h).
  std::vector<Finding> findings;
};

// `records` may be any subset of the plan's runs (an interrupted experiment); groups with no
// record still appear with runs = 0. A group's vs_baseline compares it with the group (same
// scenario, baseline controller), seed by seed. Throws std::invalid_argument for a record that is
// not a run of the plan (unknown labels or seed) or a second record of the same run.
ExperimentSummary SummarizeExperiment(const ExperimentPlan& plan,
                                      const std::vector<RunRecord>& records);

// Which runs of different groups are paired: `samples` slots per group and the slot of a record
// (nullopt: not a run of the plan). SummarizeExperiment pairs by seed (the seed's position in
// plan.seeds); a sweep's pooled view pairs by (grid point, seed) without touching the records.
struct SamplePairing {
  std::size_t samples = 0;
  std::function<std::optional<std::size_t>(const RunRecord&)> slot;
};
ExperimentSummary SummarizeExperiment(const ExperimentPlan& plan,
                                      const std::vector<RunRecord>& records,
                                      const SamplePairing& pairing);

// The experiment's timing pass (experiment/timing.h, docs/experiment-output.md "timing"), as
// `rotorlab run` and Python's run_experiment run it once every run has finished: the first seed of
// every group that finished a run, and whose scenario `measurable` accepts (every one when it is
// empty), replayed in interleaved rounds on this thread; fills those groups' `replay`. The others
// keep the in-loop measurement.
void RunTimingPass(const ExperimentPlan& plan, ExperimentSummary& summary,
                   const std::function<bool(const ScenarioParams&)>& measurable = {});

const GroupSummary* FindGroup(const ExperimentSummary& summary, std::string_view scenario,
                              std::string_view controller);
const MetricSummary* FindMetricSummary(const GroupSummary& group, std::string_view metric);

}  // namespace rotorlab
