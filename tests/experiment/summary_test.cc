// The experiment summary: per scenario x controller statistics over seeds and the paired
// comparison with the baseline, on a hand-built plan and hand-made run records.

#include "rotorlab/experiment/summary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab {
namespace {

// The metrics that are documented as references or signed values rather than scores.
const std::set<std::string_view> kUndirected = {
    "control_energy_ref_J", "sse_bias_x_m",      "sse_bias_y_m",  "sse_bias_z_m",
    "sse_bias_psi_rad",     "first_deviation_s", "first_return_s"};

TEST(MetricBetter, EveryTableMetricIsDecided) {
  for (const MetricInfo& info : MetricTable()) {
    const std::optional<Better> b = MetricBetter(info.name);
    if (kUndirected.contains(info.name)) {
      EXPECT_FALSE(b) << info.name;
    } else {
      // Nothing in the table is a score where higher is better, so every decision is kLower.
      ASSERT_TRUE(b) << info.name << " has no direction and is not in the undirected list";
      EXPECT_EQ(*b, Better::kLower) << info.name;
    }
  }
}

TEST(MetricBetter, UndirectedListNamesTableMetrics) {
  for (const std::string_view name : kUndirected) {
    const auto& table = MetricTable();
    EXPECT_TRUE(std::any_of(table.begin(), table.end(), [&](const MetricInfo& i) {
      return i.name == name;
    })) << name;
  }
}

TEST(MetricBetter, ExamplesAndUnknownNames) {
  EXPECT_EQ(MetricBetter("ise_pos"), Better::kLower);
  EXPECT_EQ(MetricBetter("chattering_pct"), Better::kLower);
  EXPECT_EQ(MetricBetter("remains_deviated"), Better::kLower);
  EXPECT_EQ(MetricBetter("control_energy_excess_pct"), Better::kLower);
  EXPECT_FALSE(MetricBetter("control_energy_ref_J"));
  EXPECT_FALSE(MetricBetter("no_such_metric"));
  EXPECT_FALSE(MetricBetter(""));
}

// 2 scenarios x 2 controllers, 3 seeds, baseline "pid", one study over all four groups.
ExperimentPlan MakePlan() {
  ExperimentPlan plan;
  plan.name = "unit";
  plan.seeds = {1, 2, 3};
  plan.baseline = "pid";
  plan.groups = {{"helix", "smc"}, {"helix", "pid"}, {"hover", "smc"}, {"hover", "pid"}};
  ExperimentStudy study;
  study.name = "comparison";
  study.scenarios = {"helix", "hover"};
  study.controllers = {"smc", "pid"};
  study.groups = {0, 1, 2, 3};
  plan.studies = {study};
  for (const RunGroup& g : plan.groups) {
    for (const std::uint64_t seed : plan.seeds) {
      ScenarioParams params;
      AddRun(plan, g.scenario, g.controller, params, seed);
    }
  }
  return plan;
}

struct Timing {
  double mean_us = 0.0;
  double p99_us = 0.0;
  double wall_s = 0.0;
};

// A record with every MetricTable() row, nullopt except `values`.
RunRecord MakeRecord(const std::string& scenario, const std::string& controller, std::uint64_t seed,
                     const std::map<std::string_view, double>& values, bool diverged = false,
                     Timing timing = {}) {
  RunRecord r;
  r.scenario = scenario;
  r.controller = controller;
  r.seed = seed;
  r.exit = diverged ? SimExit::kDiverged : SimExit::kCompleted;
  r.reason = diverged ? DivergenceReason::kTilt : DivergenceReason::kNone;
  for (const MetricInfo& info : MetricTable()) {
    const auto it = values.find(info.name);
    r.metrics.push_back(
        {info.name, it == values.end() ? std::nullopt : std::optional<double>(it->second)});
  }
  r.timing.mean_us = timing.mean_us;
  r.timing.p99_us = timing.p99_us;
  r.wall_time_s = timing.wall_s;
  return r;
}

// Deliberately out of plan order (and hover/smc seed 2 missing), so that results can only be
// right when records are matched by scenario, controller and seed.
std::vector<RunRecord> MakeRecords() {
  return {
      MakeRecord("hover", "smc", 3, {{"ise_pos", 0.5}}),
      MakeRecord("helix", "pid", 2, {{"ise_pos", 6.0}, {"control_energy_ref_J", 110.0}}, false,
                 {5.0, 9.0, 4.0}),
      MakeRecord("helix", "smc", 3, {{"ise_pos", 5.0}}, false, {30.0, 60.0, 3.0}),
      MakeRecord("hover", "pid", 2, {{"ise_pos", 2.0}}),
      MakeRecord("helix", "smc", 1, {{"ise_pos", 3.0}, {"settling_time_s", 1.5}}, false,
                 {10.0, 50.0, 1.0}),
      MakeRecord("hover", "pid", 3, {{"ise_pos", 3.0}}),
      MakeRecord("helix", "pid", 3,
                 {{"ise_pos", 8.0}, {"settling_time_s", 3.0}, {"control_energy_ref_J", 120.0}},
                 false, {7.0, 11.0, 6.0}),
      // Diverged: its (large) values must not enter any statistic or pair.
      MakeRecord("helix", "smc", 2, {{"ise_pos", 99.0}, {"settling_time_s", 0.1}}, true,
                 {20.0, 80.0, 2.0}),
      MakeRecord("hover", "smc", 1, {{"ise_pos", 2.0}}),
      MakeRecord("helix", "pid", 1,
                 {{"ise_pos", 4.0}, {"settling_time_s", 2.0}, {"control_energy_ref_J", 100.0}},
                 false, {3.0, 7.0, 2.0}),
      MakeRecord("hover", "pid", 1, {{"ise_pos", 1.0}}),
  };
}

const MetricSummary& Metric(const ExperimentSummary& s, std::string_view scenario,
                            std::string_view controller, std::string_view metric) {
  const GroupSummary* g = FindGroup(s, scenario, controller);
  if (g == nullptr) throw std::logic_error("no group");
  const MetricSummary* m = FindMetricSummary(*g, metric);
  if (m == nullptr) throw std::logic_error("no metric");
  return *m;
}

TEST(SummarizeExperiment, CountsRunsAndKeepsPlanOrder) {
  const ExperimentSummary s = SummarizeExperiment(MakePlan(), MakeRecords());
  ASSERT_TRUE(s.baseline);
  EXPECT_EQ(*s.baseline, "pid");
  EXPECT_EQ(s.runs_planned, 12u);
  EXPECT_EQ(s.runs_done, 11u);
  ASSERT_EQ(s.groups.size(), 4u);
  EXPECT_EQ(s.groups[0].scenario, "helix");
  EXPECT_EQ(s.groups[0].controller, "smc");
  EXPECT_EQ(s.groups[1].controller, "pid");
  EXPECT_EQ(s.groups[2].scenario, "hover");
  EXPECT_EQ(s.groups[2].controller, "smc");
  EXPECT_EQ(s.groups[3].controller, "pid");

  EXPECT_EQ(s.groups[0].runs, 3u);
  EXPECT_EQ(s.groups[0].failures, 1u);
  EXPECT_DOUBLE_EQ(s.groups[0].failure_rate, 1.0 / 3.0);
  EXPECT_EQ(s.groups[1].runs, 3u);
  EXPECT_EQ(s.groups[1].failures, 0u);
  EXPECT_EQ(s.groups[1].failure_rate, 0.0);
  EXPECT_EQ(s.groups[2].runs, 2u);  // seed 2 not run yet
  EXPECT_EQ(s.groups[2].failures, 0u);
}

TEST(SummarizeExperiment, EveryTableMetricInEachGroupInTableOrder) {
  const ExperimentSummary s = SummarizeExperiment(MakePlan(), MakeRecords());
  const auto table = MetricTable();
  for (const GroupSummary& g : s.groups) {
    ASSERT_EQ(g.metrics.size(), table.size());
    for (std::size_t i = 0; i < table.size(); ++i) {
      EXPECT_EQ(g.metrics[i].metric, table[i].name) << g.scenario << "/" << g.controller;
    }
  }
}

TEST(SummarizeExperiment, GroupStatisticsLeaveOutDivergedRuns) {
  const ExperimentSummary s = SummarizeExperiment(MakePlan(), MakeRecords());

  // helix/pid ise_pos {4, 6, 8}: mean 6, sd 2, worst (lower is better) 8.
  const MetricSummary& pid = Metric(s, "helix", "pid", "ise_pos");
  ASSERT_TRUE(pid.stats);
  EXPECT_EQ(pid.stats->n, 3u);
  EXPECT_DOUBLE_EQ(pid.stats->mean, 6.0);
  EXPECT_DOUBLE_EQ(pid.stats->sd, 2.0);
  EXPECT_EQ(pid.stats->median, 6.0);
  EXPECT_EQ(pid.stats->worst, 8.0);
  EXPECT_EQ(pid.undefined, 0u);

  // helix/smc ise_pos: seed 2 diverged, so {3, 5}: mean 4, sd sqrt(2), max 5 (not 99).
  const MetricSummary& smc = Metric(s, "helix", "smc", "ise_pos");
  ASSERT_TRUE(smc.stats);
  EXPECT_EQ(smc.stats->n, 2u);
  EXPECT_DOUBLE_EQ(smc.stats->mean, 4.0);
  EXPECT_DOUBLE_EQ(smc.stats->sd, std::sqrt(2.0));
  EXPECT_EQ(smc.stats->max, 5.0);
  EXPECT_EQ(smc.undefined, 0u);  // the diverged run is a failure, not undefined

  // An undirected metric still gets plain statistics: {100, 110, 120}.
  const MetricSummary& ref = Metric(s, "helix", "pid", "control_energy_ref_J");
  ASSERT_TRUE(ref.stats);
  EXPECT_DOUBLE_EQ(ref.stats->mean, 110.0);
}

TEST(SummarizeExperiment, UndefinedValuesAreCountedNotSampled) {
  const ExperimentSummary s = SummarizeExperiment(MakePlan(), MakeRecords());

  // helix/pid settling_time_s: 2.0, undefined (seed 2), 3.0.
  const MetricSummary& pid = Metric(s, "helix", "pid", "settling_time_s");
  ASSERT_TRUE(pid.stats);
  EXPECT_EQ(pid.stats->n, 2u);
  EXPECT_DOUBLE_EQ(pid.stats->mean, 2.5);
  EXPECT_EQ(pid.undefined, 1u);

  // helix/smc settling_time_s: 1.5, diverged (not counted), undefined (seed 3).
  const MetricSummary& smc = Metric(s, "helix", "smc", "settling_time_s");
  ASSERT_TRUE(smc.stats);
  EXPECT_EQ(smc.stats->n, 1u);
  EXPECT_EQ(smc.stats->mean, 1.5);
  EXPECT_EQ(smc.undefined, 1u);

  // A metric no run defines: no statistics, every non-diverged record counted as undefined.
  const MetricSummary& none = Metric(s, "helix", "smc", "ise_x");
  EXPECT_FALSE(none.stats);
  EXPECT_EQ(none.undefined, 2u);
  EXPECT_FALSE(none.vs_baseline);  // no complete pair
  EXPECT_EQ(Metric(s, "hover", "smc", "ise_x").undefined, 2u);
}

TEST(SummarizeExperiment, PairsWithTheBaselineSeedBySeed) {
  const ExperimentSummary s = SummarizeExperiment(MakePlan(), MakeRecords());

  // helix: smc {3, diverged, 5} vs pid {4, 6, 8}: pairs on seeds 1 and 3, diffs -1 and -3.
  const MetricSummary& helix = Metric(s, "helix", "smc", "ise_pos");
  ASSERT_TRUE(helix.vs_baseline);
  EXPECT_EQ(helix.vs_baseline->n, 2u);
  EXPECT_DOUBLE_EQ(helix.vs_baseline->mean_diff, -2.0);
  EXPECT_DOUBLE_EQ(helix.vs_baseline->sd_diff, std::sqrt(2.0));
  EXPECT_EQ(helix.vs_baseline->win_rate, 1.0);

  // hover: smc {2, missing, 0.5} vs pid {1, 2, 3}: diffs +1 (seed 1) and -2.5 (seed 3). Pairing
  // by position in `records` or in the defined values would give other numbers.
  const MetricSummary& hover = Metric(s, "hover", "smc", "ise_pos");
  ASSERT_TRUE(hover.vs_baseline);
  EXPECT_EQ(hover.vs_baseline->n, 2u);
  EXPECT_DOUBLE_EQ(hover.vs_baseline->mean_diff, -0.75);
  EXPECT_DOUBLE_EQ(hover.vs_baseline->sd_diff, 3.5 / std::sqrt(2.0));
  EXPECT_EQ(hover.vs_baseline->win_rate, 0.5);

  // settling_time_s on helix: only seed 1 is complete on both sides (1.5 vs 2.0).
  const MetricSummary& settle = Metric(s, "helix", "smc", "settling_time_s");
  ASSERT_TRUE(settle.vs_baseline);
  EXPECT_EQ(settle.vs_baseline->n, 1u);
  EXPECT_DOUBLE_EQ(settle.vs_baseline->mean_diff, -0.5);

  // The baseline itself is never compared.
  for (const MetricSummary& m : FindGroup(s, "helix", "pid")->metrics) {
    EXPECT_FALSE(m.vs_baseline) << m.metric;
  }
  for (const MetricSummary& m : FindGroup(s, "hover", "pid")->metrics) {
    EXPECT_FALSE(m.vs_baseline) << m.metric;
  }
}

TEST(SummarizeExperiment, RecordOrderDoesNotMatter) {
  std::vector<RunRecord> records = MakeRecords();
  const ExperimentSummary a = SummarizeExperiment(MakePlan(), records);
  std::reverse(records.begin(), records.end());
  const ExperimentSummary b = SummarizeExperiment(MakePlan(), records);
  for (const char* scenario : {"helix", "hover"}) {
    const MetricSummary& ma = Metric(a, scenario, "smc", "ise_pos");
    const MetricSummary& mb = Metric(b, scenario, "smc", "ise_pos");
    ASSERT_TRUE(ma.vs_baseline && mb.vs_baseline);
    EXPECT_EQ(ma.vs_baseline->mean_diff, mb.vs_baseline->mean_diff) << scenario;
    EXPECT_EQ(ma.vs_baseline->sd_diff, mb.vs_baseline->sd_diff) << scenario;
    EXPECT_EQ(ma.stats->mean, mb.stats->mean) << scenario;
  }
}

TEST(SummarizeExperiment, TimingAggregatesOverTheRunsThatRan) {
  const ExperimentSummary s = SummarizeExperiment(MakePlan(), MakeRecords());
  // helix/smc, the diverged run included: mean of {10, 20, 30}, max of {50, 80, 60}, mean of
  // {1, 2, 3}.
  const GroupSummary* smc = FindGroup(s, "helix", "smc");
  ASSERT_NE(smc, nullptr);
  EXPECT_DOUBLE_EQ(smc->compute_mean_us, 20.0);
  EXPECT_EQ(smc->compute_p99_us, 80.0);
  EXPECT_DOUBLE_EQ(smc->wall_time_mean_s, 2.0);
  // helix/pid: mean of {3, 5, 7}, max of {7, 9, 11}, mean of {2, 4, 6}.
  const GroupSummary* pid = FindGroup(s, "helix", "pid");
  ASSERT_NE(pid, nullptr);
  EXPECT_DOUBLE_EQ(pid->compute_mean_us, 5.0);
  EXPECT_EQ(pid->compute_p99_us, 11.0);
  EXPECT_DOUBLE_EQ(pid->wall_time_mean_s, 4.0);
}

TEST(SummarizeExperiment, NoRecordsYetGivesEmptyGroups) {
  const ExperimentSummary s = SummarizeExperiment(MakePlan(), {});
  EXPECT_EQ(s.runs_planned, 12u);
  EXPECT_EQ(s.runs_done, 0u);
  ASSERT_EQ(s.groups.size(), 4u);
  for (const GroupSummary& g : s.groups) {
    EXPECT_EQ(g.runs, 0u);
    EXPECT_EQ(g.failures, 0u);
    EXPECT_EQ(g.failure_rate, 0.0);
    EXPECT_EQ(g.compute_mean_us, 0.0);
    EXPECT_EQ(g.wall_time_mean_s, 0.0);
    ASSERT_EQ(g.metrics.size(), MetricTable().size());
    for (const MetricSummary& m : g.metrics) {
      EXPECT_FALSE(m.stats);
      EXPECT_EQ(m.undefined, 0u);
      EXPECT_FALSE(m.vs_baseline);
    }
  }
}

TEST(SummarizeExperiment, NoComparisonWhereTheBaselineDidNotRunOnTheScenario) {
  ExperimentPlan plan = MakePlan();
  plan.groups.pop_back();  // hover/pid
  plan.runs.resize(9);
  plan.studies[0].groups = {0, 1, 2};
  std::vector<RunRecord> records = MakeRecords();
  std::erase_if(records,
                [](const RunRecord& r) { return r.scenario == "hover" && r.controller == "pid"; });
  const ExperimentSummary s = SummarizeExperiment(plan, records);
  EXPECT_TRUE(Metric(s, "helix", "smc", "ise_pos").vs_baseline);
  const MetricSummary& hover = Metric(s, "hover", "smc", "ise_pos");
  ASSERT_TRUE(hover.stats);
  EXPECT_FALSE(hover.vs_baseline);
}

TEST(SummarizeExperiment, NoComparisonWithoutABaseline) {
  ExperimentPlan plan = MakePlan();
  plan.baseline.reset();
  const ExperimentSummary s = SummarizeExperiment(plan, MakeRecords());
  EXPECT_FALSE(s.baseline);
  for (const GroupSummary& g : s.groups) {
    for (const MetricSummary& m : g.metrics) EXPECT_FALSE(m.vs_baseline) << m.metric;
  }
  EXPECT_TRUE(Metric(s, "helix", "smc", "ise_pos").stats);
}

TEST(SummarizeExperiment, RejectsRecordsOutsideThePlanAndDuplicates) {
  std::vector<RunRecord> records = MakeRecords();
  records.push_back(MakeRecord("helix", "smc", 7, {}));  // unknown seed
  EXPECT_THROW(SummarizeExperiment(MakePlan(), records), std::invalid_argument);
  records.back() = MakeRecord("circle", "smc", 1, {});  // unknown scenario
  EXPECT_THROW(SummarizeExperiment(MakePlan(), records), std::invalid_argument);
  records.back() = MakeRecord("helix", "pid", 3, {});  // a second helix/pid seed 3
  EXPECT_THROW(SummarizeExperiment(MakePlan(), records), std::invalid_argument);
}

TEST(FindGroupAndMetric, UnknownNamesGiveNull) {
  const ExperimentSummary s = SummarizeExperiment(MakePlan(), MakeRecords());
  EXPECT_EQ(FindGroup(s, "helix", "lqr"), nullptr);
  EXPECT_EQ(FindGroup(s, "circle", "pid"), nullptr);
  const GroupSummary* g = FindGroup(s, "hover", "smc");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g, &s.groups[2]);
  EXPECT_EQ(FindMetricSummary(*g, "no_such_metric"), nullptr);
  const MetricSummary* m = FindMetricSummary(*g, "ise_pos");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->metric, "ise_pos");
}

}  // namespace
}  // namespace rotorlab
