// The result files of a sweep (issue 7): metrics.csv with the grid columns (and otherwise the rows
// of `rotorlab run`), plan.json read back, summary.json's grid section, summary.md's tables, and
// docs/experiment-output.md and docs/sweeps.md in step with them. Hand-built plans and records.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotorlab/experiment/sweep.h"
#include "rotorlab/io/experiment_writer.h"
#include "rotorlab/io/run_record_reader.h"
#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab::io {
namespace {

using nlohmann::json;

ExperimentPlan MakePlan(const std::string& hash, bool paper_mode) {
  ExperimentPlan plan;
  plan.name = "unit";
  plan.description = "two controllers on a helix";
  plan.seeds = {3, 4};
  plan.baseline = "pid";
  plan.groups = {{"helix", "smc"}, {"helix", "pid"}};
  ExperimentStudy study;
  study.name = "unit";
  study.title = "The unit study";
  study.scenarios = {"helix"};
  study.controllers = {"smc", "pid"};
  study.groups = {0, 1};
  plan.studies = {study};
  plan.config_hash = hash;
  for (const RunGroup& g : plan.groups) {
    for (const std::uint64_t seed : plan.seeds) {
      ScenarioParams params;
      params.paper_mode = paper_mode && g.controller == "smc";
      AddRun(plan, g.scenario, g.controller, params, seed);
    }
  }
  return plan;
}

// Grid a = 1, 2 x b = x: two points; point 1 runs smc in paper mode.
SweepPlan MakeSweep() {
  return CombineGridPoints({MakePlan("h0", false), MakePlan("h1", true)},
                           ParseGrid(std::vector<std::string>{"a=1,2", "b.c=x"}));
}

RunRecord MakeRecord(const SweepPlan& s, std::size_t index) {
  const RunSpec& run = s.plan.runs[index];
  RunRecord r;
  r.index = index;
  r.scenario = run.scenario;
  r.controller = run.controller;
  r.seed = run.seed();
  r.exit = SimExit::kCompleted;
  r.end_time_s = 10.0;
  std::size_t row = 0;
  for (const MetricInfo& info : MetricTable()) {
    r.metrics.push_back({info.name, row++ % 3 == 0
                                        ? std::nullopt
                                        : std::optional<double>(0.1 * static_cast<double>(index) +
                                                                static_cast<double>(row))});
  }
  r.timing.mean_us = 1.0;
  r.wall_time_s = 0.5;
  return r;
}

std::vector<RunRecord> AllRecords(const SweepPlan& s) {
  std::vector<RunRecord> out;
  // Out of order: the file must follow the index.
  for (std::size_t i = s.plan.runs.size(); i-- > 0;) out.push_back(MakeRecord(s, i));
  return out;
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(SweepMetricsCsv, GridColumnsAfterSeedAndOtherwiseTheRunRows) {
  const SweepPlan s = MakeSweep();
  const std::vector<RunRecord> records = AllRecords(s);
  const std::vector<std::string> sweep = SplitLines(FormatSweepMetricsCsv(s, records));
  const std::vector<std::string> run = SplitLines(FormatMetricsCsv(records));
  ASSERT_EQ(sweep.size(), 9u);
  ASSERT_EQ(run.size(), sweep.size());
  EXPECT_EQ(sweep[0].rfind("index,scenario,controller,seed,grid_point,a,b.c,exit_status,", 0), 0u);
  EXPECT_EQ(sweep[1].rfind("0,helix,smc,3,0,1,x,completed,none,10,", 0), 0u);
  EXPECT_EQ(sweep[5].rfind("4,helix,smc,3,1,2,x,completed,", 0), 0u);
  EXPECT_EQ(sweep[8].rfind("7,helix,pid,4,1,2,x,", 0), 0u);
  // Taking the three grid fields out leaves exactly the row `rotorlab run` writes.
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    std::string line = sweep[i];
    std::size_t at = 0;
    for (int comma = 0; comma < 4; ++comma) at = line.find(',', at) + 1;
    std::size_t end = at;
    for (int comma = 0; comma < 3; ++comma) end = line.find(',', end) + 1;
    line.erase(at, end - at);
    EXPECT_EQ(line, run[i]) << i;
  }
  RunRecord stranger = MakeRecord(s, 0);
  stranger.index = 8;
  EXPECT_THROW(FormatSweepMetricsCsv(s, {stranger}), std::invalid_argument);
}

TEST(SweepPlanJson, ReadsBackWhatMergeNeeds) {
  const SweepPlan s = MakeSweep();
  const json text = SweepPlanToJson(s);
  const SweepPlan back = SweepPlanFromJson(json::parse(text.dump()));
  EXPECT_EQ(SweepPlanToJson(back), text);
  EXPECT_EQ(back.plan.name, "unit");
  EXPECT_EQ(back.plan.description, s.plan.description);
  EXPECT_EQ(back.plan.config_hash, s.plan.config_hash);
  EXPECT_EQ(back.plan.seeds, s.plan.seeds);
  EXPECT_EQ(back.plan.baseline, "pid");
  EXPECT_EQ(back.point_hashes, (std::vector<std::string>{"h0", "h1"}));
  ASSERT_EQ(back.grid.size(), 2u);
  EXPECT_EQ(back.grid[1].key, "b.c");
  EXPECT_EQ(back.plan.studies[0].title, "The unit study");
  EXPECT_EQ(back.plan.studies[0].groups, (std::vector<std::size_t>{0, 1}));
  ASSERT_EQ(back.plan.runs.size(), s.plan.runs.size());
  for (std::size_t i = 0; i < s.plan.runs.size(); ++i) {
    const RunSpec& a = s.plan.runs[i];
    const RunSpec& b = back.plan.runs[i];
    EXPECT_EQ(b.index, i);
    EXPECT_EQ(b.scenario, a.scenario);
    EXPECT_EQ(b.controller, a.controller);
    EXPECT_EQ(b.seed(), a.seed());
    EXPECT_EQ(b.grid_point, a.grid_point);
    EXPECT_EQ(b.params.paper_mode, a.params.paper_mode) << i;
  }
  // The rebuilt plan writes the same files.
  const std::vector<RunRecord> records = AllRecords(s);
  EXPECT_EQ(FormatSweepMetricsCsv(back, records), FormatSweepMetricsCsv(s, records));
  EXPECT_EQ(FormatSweepSummaryMarkdown(back, SummarizeSweep(back, records)),
            FormatSweepSummaryMarkdown(s, SummarizeSweep(s, records)));
}

TEST(SweepPlanJson, MalformedFilesNameTheField) {
  const json good = SweepPlanToJson(MakeSweep());
  const auto error = [](const json& j) -> std::string {
    try {
      SweepPlanFromJson(j);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error(good), "");
  json j = good;
  j.erase("seeds");
  EXPECT_EQ(error(j), "sweep plan: missing field 'seeds'");
  j = good;
  j["format"] = "rotorlab-sweep-plan-0";
  EXPECT_NE(error(j).find("unknown format"), std::string::npos);
  j = good;
  j["points"].erase(1);
  EXPECT_EQ(error(j), "sweep plan: 1 points for a grid of 2");
  j = good;
  j["studies"][0]["groups"] = {0, 5};
  EXPECT_NE(error(j).find("'groups' must hold indices below 2"), std::string::npos);
  j = good;
  j["name"] = 3;
  EXPECT_EQ(error(j), "sweep plan: field 'name' must be a string");
  EXPECT_NE(error(json::array()), "");
}

TEST(SweepSummaryJson, PooledGroupsAndOneSectionPerPoint) {
  const SweepPlan s = MakeSweep();
  const std::vector<RunRecord> records = AllRecords(s);
  const SweepSummary summary = SummarizeSweep(s, records);
  const json j = SweepSummaryToJson(s, summary);
  // Everything a run's summary.json has, for the pooled runs.
  const json pooled = SummaryToJson(s.plan, summary.pooled);
  for (const auto& item : pooled.items()) EXPECT_EQ(j[item.key()], item.value()) << item.key();
  EXPECT_EQ(j["runs_planned"], 8);
  EXPECT_EQ(j["seeds"], json({3, 4}));  // the real seeds, not the pooled pairs
  ASSERT_EQ(j["grid"]["axes"].size(), 2u);
  EXPECT_EQ(j["grid"]["axes"][0]["key"], "a");
  EXPECT_EQ(j["grid"]["axes"][0]["values"], json({"1", "2"}));
  ASSERT_EQ(j["grid"]["points"].size(), 2u);
  for (std::size_t p = 0; p < 2; ++p) {
    const json& point = j["grid"]["points"][p];
    EXPECT_EQ(point["grid_point"], p);
    EXPECT_EQ(point["values"], json({p == 0 ? "1" : "2", "x"}));
    EXPECT_EQ(point["config_hash"], p == 0 ? "h0" : "h1");
    EXPECT_EQ(point["runs_planned"], 4);
    EXPECT_EQ(point["runs_done"], 4);
    EXPECT_EQ(point["groups"], SummaryToJson(s.plan, summary.points[p])["groups"]);
  }
  EXPECT_EQ(j["groups"][0]["runs"], 4);  // pooled: both points
}

TEST(SweepSummaryMarkdown, GridTablePerPointTablesAndPooled) {
  const SweepPlan s = MakeSweep();
  const std::string md = FormatSweepSummaryMarkdown(s, SummarizeSweep(s, AllRecords(s)));
  for (const char* text :
       {"# Sweep `unit`", "* Grid: `a` ∈ {`1`, `2`} × `b.c` ∈ {`x`} (2 points",
        "* Seeds: 3, 4 (2 per grid point × scenario × controller)", "* Runs: 8 of 8 done",
        "## Grid points", "| 1 | `2` | `x` | `h1` |", "## Scenario `helix` per grid point",
        "| grid point | `a` | `b.c` | controller | runs |", "| 0 | `1` | `x` | `pid` | 2 |",
        "| 1 | `2` | `x` | `smc` | 2 |", "Δ SSE vs `pid`", "## All grid points pooled",
        "| `helix` | `smc` | 4 |", "## Comparability",
        "Runs with `paper_mode` set: `helix` × `smc`."}) {
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
  }
  EXPECT_EQ(md.find("Incomplete sweep"), std::string::npos);
  const std::string partial = FormatSweepSummaryMarkdown(s, SummarizeSweep(s, {MakeRecord(s, 1)}));
  EXPECT_NE(partial.find("**Incomplete sweep: only 1 of 8 planned runs are done (7 missing).**"),
            std::string::npos);
  EXPECT_NE(partial.find("| 1 | `2` | `x` | `smc` | 0 of 2 | — |"), std::string::npos) << partial;
}

// ---------------------------------------------------------------- docs

std::string ReadDoc(const std::string& path) {
  std::ifstream in(path);  // tests run from the repository root
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void CollectKeys(const json& value, std::set<std::string>& keys) {
  if (value.is_object()) {
    for (const auto& item : value.items()) {
      keys.insert(item.key());
      // Metric names are documented in docs/metrics.md; the shape is documented for run.
      if (item.key() != "metrics" && item.key() != "groups") CollectKeys(item.value(), keys);
    }
  } else if (value.is_array()) {
    for (const json& v : value) CollectKeys(v, keys);
  }
}

TEST(SweepOutputDoc, NamesEveryNewKeyAndColumn) {
  const std::string doc = ReadDoc("docs/experiment-output.md");
  ASSERT_FALSE(doc.empty()) << "docs/experiment-output.md not found";
  const SweepPlan s = MakeSweep();
  std::set<std::string> keys = {"grid_point", "plan.json",  "command",   "grid_points",
                                "shard",      "shard_runs", "mpi_ranks", "merged_from"};
  CollectKeys(SweepSummaryToJson(s, SummarizeSweep(s, AllRecords(s))), keys);
  CollectKeys(SweepPlanToJson(s), keys);
  for (const std::string& key : keys) {
    EXPECT_NE(doc.find(fmt::format("`{}`", key)), std::string::npos)
        << "docs/experiment-output.md does not name `" << key << "`";
  }
}

TEST(SweepOutputDoc, SweepsPageCoversTheCommands) {
  const std::string doc = ReadDoc("docs/sweeps.md");
  ASSERT_FALSE(doc.empty()) << "docs/sweeps.md not found";
  for (const char* text :
       {"rotorlab sweep", "--seeds", "--grid", "--jobs", "--logs", "--resume", "--overwrite",
        "--shard", "--mpi", "rotorlab merge", "mpirun", "--allow-run-as-root", "--oversubscribe",
        "SLURM_ARRAY_TASK_ID", "grid_point", "plan.json", "manifest.json"}) {
    EXPECT_NE(doc.find(text), std::string::npos) << "docs/sweeps.md does not mention " << text;
  }
}

}  // namespace
}  // namespace rotorlab::io
