// io/experiment_writer: metrics.csv, the per-run result JSON, summary.json and summary.md, on
// hand-built records and summaries (no simulation), and docs/experiment-output.md in step with the
// JSON keys.

#include "rotorlab/io/experiment_writer.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/findings_writer.h"
#include "rotorlab/io/run_record_reader.h"
#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab::io {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------- builders

std::size_t Row(std::string_view metric) {
  const auto table = MetricTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].name == metric) return i;
  }
  ADD_FAILURE() << "no metric " << metric;
  return 0;
}

RunRecord MakeRecord(std::size_t index, std::string scenario, std::string controller,
                     std::uint64_t seed) {
  RunRecord r;
  r.index = index;
  r.scenario = std::move(scenario);
  r.controller = std::move(controller);
  r.seed = seed;
  r.exit = SimExit::kCompleted;
  r.reason = DivergenceReason::kNone;
  r.end_time_s = 100.0;
  for (const MetricInfo& info : MetricTable()) r.metrics.push_back({info.name, std::nullopt});
  return r;
}

void Set(RunRecord& r, std::string_view metric, double value) {
  r.metrics[Row(metric)].value = value;
}

std::string Join(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) out += (i > 0 ? "," : "") + fields[i];
  return out;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string ThrowMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no std::runtime_error)";
}

GroupSummary MakeGroup(std::string scenario, std::string controller, std::size_t runs,
                       std::size_t failures = 0) {
  GroupSummary g;
  g.scenario = std::move(scenario);
  g.controller = std::move(controller);
  g.runs = runs;
  g.failures = failures;
  g.failure_rate = runs > 0 ? static_cast<double>(failures) / static_cast<double>(runs) : 0.0;
  g.compute_mean_us = 1.234;
  g.compute_p99_us = 5.6;
  g.wall_time_mean_s = 2.5;
  for (const MetricInfo& info : MetricTable()) g.metrics.push_back({info.name, {}, 0, {}});
  return g;
}

// n samples with the given mean and 95 % interval; max doubles as worst (lower is better).
SampleStats Stats(std::size_t n, double mean, double low, double high, double max) {
  SampleStats s;
  s.n = n;
  s.mean = mean;
  s.sd = 0.01;
  s.ci95_low = low;
  s.ci95_high = high;
  s.median = mean;
  s.min = low;
  s.max = max;
  s.worst = max;
  s.cvar90 = max;
  return s;
}

MetricSummary& M(GroupSummary& g, std::string_view metric) {
  return g.metrics[Row(metric)];
}

// The S1-like experiment of spec §16.2: three seeds, SMC as the baseline, plus a controller that
// diverges once. Numbers are chosen for the decisions, not taken from a run.
struct Fixture {
  ExperimentPlan plan;
  ExperimentSummary summary;
};

Fixture MakeFixture() {
  Fixture f;
  f.plan.name = "paper-s1";
  f.plan.description = "S1 with the three paper presets.";
  f.plan.seeds = {1, 2, 3};
  f.plan.baseline = "C-SMC";
  f.plan.config_hash = "abc123";
  const std::vector<std::string> controllers = {"C-SMC", "C-FSMC", "C-DLSDF", "C-X"};
  for (const auto& c : controllers) f.plan.groups.push_back({"S1", c});
  f.plan.studies.push_back({"paper-comparison",
                            "Paper comparison on S1",
                            {"S1"},
                            controllers,
                            {0, 1, 2, 3},
                            {},
                            {},
                            {}});

  f.summary.baseline = "C-SMC";
  f.summary.runs_planned = 12;
  f.summary.runs_done = 12;

  GroupSummary smc = MakeGroup("S1", "C-SMC", 3);
  M(smc, "deviation_count").stats = Stats(3, 1, 1, 1, 1);
  M(smc, "remains_deviated").stats = Stats(3, 0, 0, 0, 0);
  M(smc, "chattering_tracking_pct").stats = Stats(3, 7.4, 7.2, 7.6, 7.6);
  M(smc, "steady_state_error_m").stats = Stats(3, 0.115, 0.105, 0.125, 0.12);
  M(smc, "settling_time_s").undefined = 3;  // with noise: never settles
  M(smc, "overshoot_pct").stats = Stats(3, 2, 1, 3, 3);
  M(smc, "pe_delay_s").stats = Stats(3, 0.05, 0.04, 0.06, 0.06);
  M(smc, "control_energy_excess_tracking_pct").stats = Stats(3, 8.6, 8.2, 9.0, 9.0);

  GroupSummary fsmc = MakeGroup("S1", "C-FSMC", 3);
  M(fsmc, "deviation_count").stats = Stats(3, 1, 1, 1, 1);
  M(fsmc, "remains_deviated").stats = Stats(3, 1, 1, 1, 1);
  M(fsmc, "chattering_tracking_pct").stats = Stats(3, 0.49, 0.47, 0.51, 0.51);
  M(fsmc, "steady_state_error_m").stats = Stats(3, 0.287, 0.277, 0.297, 0.3);
  M(fsmc, "settling_time_s").stats = Stats(2, 5, 4, 6, 6);  // settles in 2 of 3 runs
  M(fsmc, "settling_time_s").undefined = 1;
  M(fsmc, "overshoot_pct").stats = Stats(3, 12, 11, 13, 13);
  M(fsmc, "pe_delay_s").stats = Stats(3, 0.05, 0.04, 0.06, 0.06);
  M(fsmc, "control_energy_excess_tracking_pct").stats = Stats(3, 7.3, 7.1, 7.5, 7.5);
  M(fsmc, "steady_state_error_m").vs_baseline = PairedComparison{3, 0.172, 0.01, 0.15, 0.19, 0.0};
  M(fsmc, "chattering_tracking_pct").vs_baseline =
      PairedComparison{3, -6.91, 0.1, -7.2, -6.62, 1.0};

  GroupSummary dlsdf = MakeGroup("S1", "C-DLSDF", 3);
  M(dlsdf, "deviation_count").stats = Stats(3, 0, 0, 0, 0);
  M(dlsdf, "remains_deviated").stats = Stats(3, 0, 0, 0, 0);
  M(dlsdf, "chattering_tracking_pct").stats = Stats(3, 0.65, 0.6, 0.7, 0.7);
  M(dlsdf, "steady_state_error_m").stats = Stats(3, 0.062, 0.052, 0.072, 0.07);
  M(dlsdf, "settling_time_s").stats = Stats(3, 4, 3.5, 4.5, 4.5);
  // overshoot_pct undefined in every run (initial errors below the threshold): n/a.
  M(dlsdf, "overshoot_pct").undefined = 3;
  M(dlsdf, "pe_delay_s").stats = Stats(3, 0.05, 0.04, 0.06, 0.06);
  M(dlsdf, "control_energy_excess_tracking_pct").stats = Stats(3, 7.4, 7.0, 7.8, 7.8);
  M(dlsdf, "steady_state_error_m").vs_baseline =
      PairedComparison{3, -0.053, 0.003, -0.06, -0.046, 1.0};
  M(dlsdf, "chattering_tracking_pct").vs_baseline =
      PairedComparison{3, -6.75, 0.1, -7.0, -6.5, 1.0};

  // One of three runs diverged: the two completed runs look perfect.
  GroupSummary x = MakeGroup("S1", "C-X", 3, 1);
  M(x, "deviation_count").stats = Stats(2, 0, 0, 0, 0);
  M(x, "remains_deviated").stats = Stats(2, 0, 0, 0, 0);
  M(x, "chattering_tracking_pct").stats = Stats(2, 0.5, 0.4, 0.6, 0.6);
  M(x, "steady_state_error_m").stats = Stats(2, 0.05, 0.04, 0.06, 0.06);
  M(x, "settling_time_s").stats = Stats(2, 3, 2, 4, 4);
  M(x, "overshoot_pct").stats = Stats(2, 1, 0, 2, 2);
  M(x, "pe_delay_s").stats = Stats(2, 0.05, 0.04, 0.06, 0.06);
  M(x, "control_energy_excess_tracking_pct").stats = Stats(2, 5, 4, 6, 6);
  // Only one seed pairs (the diverged run's seed is skipped): no interval.
  M(x, "steady_state_error_m").vs_baseline = PairedComparison{1, -0.065, 0.0, {}, {}, 1.0};

  f.summary.groups = {smc, fsmc, dlsdf, x};
  return f;
}

// ---------------------------------------------------------------- metrics.csv

TEST(MetricsCsv, HeaderIsTheFixedColumnsThenEveryMetricInTableOrder) {
  const std::string csv = FormatMetricsCsv({});
  std::string expected = "index,scenario,controller,seed,exit_status,divergence_reason,end_time_s";
  for (const MetricInfo& info : MetricTable()) expected += fmt::format(",{}", info.name);
  EXPECT_EQ(csv, expected + "\n");
  // The first and last metric columns as docs/metrics.md lists them, so a reordered table shows.
  EXPECT_EQ(csv.rfind("index,scenario,controller,seed,exit_status,divergence_reason,end_time_s,"
                      "ise_x,ise_y,ise_z,ise_psi,ise_pos,",
                      0),
            0u);
  EXPECT_NE(csv.find(",saturation_fraction,max_tilt_rad,ise_pos_tracking,"), std::string::npos);
  EXPECT_NE(csv.find(",control_energy_excess_tracking_pct\n"), std::string::npos);
}

TEST(MetricsCsv, RowsInIndexOrderWithShortestNumbersAndEmptyUndefined) {
  RunRecord ok = MakeRecord(1, "S1", "C-DLSDF", 2);
  Set(ok, "ise_x", 0.1);
  Set(ok, "chattering_pct", 1e-300);
  Set(ok, "steady_state_error_m", 0.062);
  Set(ok, "deviation_count", 0.0);
  Set(ok, "sse_bias_x_m", -0.0);
  Set(ok, "max_tilt_rad", 1.0 / 3.0);
  ok.timing = {5000, 1.5, 3.25};  // never in the file
  ok.wall_time_s = 9.75;

  RunRecord diverged = MakeRecord(0, "S1-strong", "C-SMC", 18446744073709551615u);
  diverged.exit = SimExit::kDiverged;
  diverged.reason = DivergenceReason::kTilt;
  diverged.end_time_s = 12.345;
  Set(diverged, "ise_x", 25000000000.0);
  Set(diverged, "max_tilt_rad", 1.5);

  const std::size_t metrics = MetricTable().size();
  std::vector<std::string> row0 = {"0",        "S1-strong",     "C-SMC", "18446744073709551615",
                                   "diverged", "tilt_exceeded", "12.345"};
  row0.resize(7 + metrics);
  row0[7 + Row("ise_x")] = "25000000000";
  row0[7 + Row("max_tilt_rad")] = "1.5";
  std::vector<std::string> row1 = {"1", "S1", "C-DLSDF", "2", "completed", "none", "100"};
  row1.resize(7 + metrics);
  row1[7 + Row("ise_x")] = "0.1";
  row1[7 + Row("chattering_pct")] = "1e-300";
  row1[7 + Row("steady_state_error_m")] = "0.062";
  row1[7 + Row("deviation_count")] = "0";
  row1[7 + Row("sse_bias_x_m")] = "-0";
  row1[7 + Row("max_tilt_rad")] = "0.3333333333333333";

  // Records arrive in completion order (here 1 before 0); the file is in index order.
  const std::vector<std::string> lines = Lines(FormatMetricsCsv({ok, diverged}));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1], Join(row0));
  EXPECT_EQ(lines[2], Join(row1));
  // The timing differs between executions and must not reach the file.
  RunRecord other_timing = ok;
  other_timing.timing = {10, 99.0, 999.0};
  other_timing.wall_time_s = 0.5;
  EXPECT_EQ(FormatMetricsCsv({diverged, ok}), FormatMetricsCsv({other_timing, diverged}));
}

TEST(MetricsCsv, RejectsDuplicateIndicesAndRecordsWithoutAMetric) {
  const RunRecord a = MakeRecord(3, "S1", "C-SMC", 1);
  EXPECT_THROW(FormatMetricsCsv({a, a}), std::invalid_argument);
  RunRecord short_record = MakeRecord(4, "S1", "C-SMC", 2);
  short_record.metrics.pop_back();
  EXPECT_THROW(FormatMetricsCsv({short_record}), std::invalid_argument);
}

// ---------------------------------------------------------------- result JSON

std::uint64_t Bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

TEST(RunRecordJson, RoundTripIsExactThroughTheFileText) {
  RunRecord r = MakeRecord(17, "S3 payload", "C-DLSDF-adapt", 18446744073709551615u);
  r.exit = SimExit::kDiverged;
  r.reason = DivergenceReason::kNonFinite;
  r.end_time_s = 0.1;
  const std::vector<double> awkward = {0.1,
                                       1e-300,
                                       5e-324,
                                       -0.0,
                                       1.0 / 3.0,
                                       std::numeric_limits<double>::max(),
                                       -std::numeric_limits<double>::min(),
                                       9007199254740993.0,
                                       3.0,
                                       0.0};
  for (std::size_t i = 0; i < awkward.size(); ++i) r.metrics[i * 3].value = awkward[i];
  r.timing = {123456789012, 0.30000000000000004, 1e-7};
  r.wall_time_s = 2.2250738585072014e-308;

  const RunRecord back = RunRecordFromJson(json::parse(FormatJson(RunRecordToJson(r))));
  EXPECT_EQ(back.index, r.index);
  EXPECT_EQ(back.scenario, r.scenario);
  EXPECT_EQ(back.controller, r.controller);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.exit, r.exit);
  EXPECT_EQ(back.reason, r.reason);
  EXPECT_EQ(Bits(back.end_time_s), Bits(r.end_time_s));
  ASSERT_EQ(back.metrics.size(), r.metrics.size());
  for (std::size_t i = 0; i < r.metrics.size(); ++i) {
    EXPECT_EQ(back.metrics[i].name, r.metrics[i].name);
    // The name must point into MetricTable() (NamedMetric's contract), not into the parsed JSON.
    EXPECT_EQ(back.metrics[i].name.data(), MetricTable()[i].name.data());
    ASSERT_EQ(back.metrics[i].value.has_value(), r.metrics[i].value.has_value()) << i;
    if (r.metrics[i].value) {
      EXPECT_EQ(Bits(*back.metrics[i].value), Bits(*r.metrics[i].value)) << r.metrics[i].name;
    }
  }
  EXPECT_TRUE(std::signbit(*back.metrics[9].value));  // -0.0 kept its sign
  EXPECT_EQ(back.timing.calls, r.timing.calls);
  EXPECT_EQ(Bits(back.timing.mean_us), Bits(r.timing.mean_us));
  EXPECT_EQ(Bits(back.timing.p99_us), Bits(r.timing.p99_us));
  EXPECT_EQ(Bits(back.wall_time_s), Bits(r.wall_time_s));
}

TEST(RunRecordJson, LayoutAndNullForUndefined) {
  RunRecord r = MakeRecord(2, "S1", "C-SMC", 3);
  Set(r, "ise_x", 0.5);
  r.timing = {10, 1.5, 2.5};
  r.wall_time_s = 4.0;
  const json j = RunRecordToJson(r);
  EXPECT_EQ(j["metrics"].size(), MetricTable().size());
  EXPECT_EQ(j["metrics"]["ise_x"].dump(), "0.5");
  EXPECT_TRUE(j["metrics"]["ise_y"].is_null());
  json rest = j;
  rest.erase("metrics");
  EXPECT_EQ(rest.dump(),
            R"({"controller":"C-SMC","controller_compute_time":{"calls":10,"mean_us":1.5,)"
            R"("p99_us":2.5},"divergence_reason":"none","end_time_s":100.0,)"
            R"("exit_status":"completed","index":2,"scenario":"S1","seed":3,"wall_time_s":4.0})");
  // A caller may add its own keys (a config hash) without breaking the reader.
  json extended = j;
  extended["config_hash"] = "abc";
  EXPECT_EQ(RunRecordFromJson(extended).seed, 3u);
}

TEST(RunRecordJson, MalformedInputThrowsNamingTheProblem) {
  const json good = RunRecordToJson(MakeRecord(0, "S1", "C-SMC", 1));
  ASSERT_NO_THROW(RunRecordFromJson(good));
  const auto with = [&](const std::function<void(json&)>& edit) {
    json j = good;
    edit(j);
    return ThrowMessage([&] { RunRecordFromJson(j); });
  };
  const auto expect_message = [](const std::string& message, const std::string& part) {
    EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
  };
  expect_message(ThrowMessage([] { RunRecordFromJson(json::array()); }), "JSON object");
  expect_message(with([](json& j) { j.erase("seed"); }), "missing field 'seed'");
  expect_message(with([](json& j) { j["seed"] = -1; }), "'seed' must be a non-negative integer");
  expect_message(with([](json& j) { j["seed"] = 1.5; }), "'seed' must be a non-negative integer");
  expect_message(with([](json& j) { j["index"] = "0"; }), "'index'");
  expect_message(with([](json& j) { j["scenario"] = 1; }), "'scenario' must be a string");
  expect_message(with([](json& j) { j["end_time_s"] = "100"; }), "'end_time_s' must be a number");
  expect_message(with([](json& j) { j["exit_status"] = "crashed"; }),
                 "unknown exit_status 'crashed'");
  expect_message(with([](json& j) { j["divergence_reason"] = "tilt"; }),
                 "unknown divergence_reason 'tilt'");
  expect_message(with([](json& j) { j["metrics"] = json::array(); }),
                 "'metrics' must be an object");
  expect_message(with([](json& j) { j["metrics"]["itse_pos"] = 1.0; }),
                 "unknown metric 'itse_pos'");
  expect_message(with([](json& j) { j["metrics"].erase("max_tilt_rad"); }),
                 "missing metric 'max_tilt_rad'");
  expect_message(with([](json& j) { j["metrics"]["ise_x"] = "0.1"; }),
                 "'metrics.ise_x' must be a number");
  expect_message(with([](json& j) { j["metrics"]["ise_x"] = std::nan(""); }),
                 "'metrics.ise_x' must be finite");
  expect_message(with([](json& j) { j["controller_compute_time"].erase("p99_us"); }),
                 "missing field 'controller_compute_time.p99_us'");
  expect_message(with([](json& j) { j["controller_compute_time"] = 3; }),
                 "'controller_compute_time' must be an object");
  expect_message(with([](json& j) { j.erase("wall_time_s"); }), "missing field 'wall_time_s'");
  // A truncated file does not even parse; the caller reports that (ReadJsonFile).
}

// ---------------------------------------------------------------- summary.json

std::set<std::string> Keys(const json& object) {
  std::set<std::string> out;
  for (const auto& item : object.items()) out.insert(item.key());
  return out;
}

TEST(SummaryJson, KeysAndValuesOfAHandBuiltSummary) {
  Fixture f = MakeFixture();
  f.summary.groups.push_back(MakeGroup("S2", "C-SMC", 0));  // not run yet
  f.summary.runs_done = 9;
  const json j = SummaryToJson(f.plan, f.summary);

  EXPECT_EQ(Keys(j), (std::set<std::string>{"name", "description", "config_hash", "seeds",
                                            "baseline", "runs_planned", "runs_done", "complete",
                                            "studies", "groups", "findings",
                                            "switching_gain_warnings", "differences_from_paper"}));
  EXPECT_EQ(j["name"], "paper-s1");
  EXPECT_EQ(j["seeds"].dump(), "[1,2,3]");
  EXPECT_EQ(j["baseline"], "C-SMC");
  EXPECT_EQ(j["runs_planned"], 12);
  EXPECT_EQ(j["runs_done"], 9);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["studies"].dump(),
            R"([{"comparability":{},"controllers":["C-SMC","C-FSMC","C-DLSDF","C-X"],)"
            R"("design":null,"name":"paper-comparison","scenarios":["S1"],)"
            R"("title":"Paper comparison on S1","tuning":null}])");

  ASSERT_EQ(j["groups"].size(), 5u);
  const json& x = j["groups"][3];
  EXPECT_EQ(Keys(x), (std::set<std::string>{"scenario", "controller", "runs", "failures",
                                            "failure_rate", "timing", "metrics"}));
  EXPECT_EQ(x["controller"], "C-X");
  EXPECT_EQ(x["failures"], 1);
  EXPECT_EQ(x["failure_rate"].get<double>(), 1.0 / 3.0);
  // Without a timing pass: the in-loop numbers, no median.
  EXPECT_EQ(x["timing"].dump(),
            R"({"controller_compute_mean_us":1.234,"controller_compute_median_us":null,)"
            R"("controller_compute_p99_us":5.6,"controller_compute_repetition_median_us":null,)"
            R"("in_loop_mean_us":1.234,"in_loop_p99_us":5.6,"method":"in-loop",)"
            R"("repetitions":null,"timed_calls_per_repetition":null,"timer_overhead_us":null,)"
            R"("wall_time_mean_s":2.5})");
  EXPECT_EQ(x["metrics"].size(), MetricTable().size());
  EXPECT_EQ(x["metrics"]["steady_state_error_m"].dump(),
            R"({"better":"lower","ci95":[0.04,0.06],"cvar90":0.06,"max":0.06,"mean":0.05,)"
            R"("median":0.05,"min":0.04,"n":2,"sd":0.01,"undefined":0,"unit":"m",)"
            R"("vs_baseline":{"ci95":null,"mean_diff":-0.065,"n":1,"sd_diff":0.0,"win_rate":1.0},)"
            R"("worst":0.06})");
  // Undefined everywhere: no statistics, the count of undefined runs; the baseline has no
  // comparison; a value that is not a score has no direction.
  EXPECT_EQ(j["groups"][0]["metrics"]["settling_time_s"].dump(),
            R"({"better":"lower","ci95":null,"cvar90":null,"max":null,"mean":null,)"
            R"("median":null,"min":null,"n":0,"sd":null,"undefined":3,"unit":"s",)"
            R"("vs_baseline":null,"worst":null})");
  EXPECT_TRUE(j["groups"][0]["metrics"]["chattering_pct"]["vs_baseline"].is_null());
  EXPECT_TRUE(j["groups"][0]["metrics"]["control_energy_ref_J"]["better"].is_null());
  // A group without a run has no measured timing and no failure rate.
  const json& empty = j["groups"][4];
  EXPECT_EQ(empty["runs"], 0);
  EXPECT_TRUE(empty["failure_rate"].is_null());
  EXPECT_TRUE(empty["timing"]["controller_compute_mean_us"].is_null());
  EXPECT_TRUE(empty["timing"]["wall_time_mean_s"].is_null());
}

TEST(SummaryJson, NoBaselineIsNull) {
  Fixture f = MakeFixture();
  f.plan.baseline.reset();
  f.summary.baseline.reset();
  const json j = SummaryToJson(f.plan, f.summary);
  EXPECT_TRUE(j["baseline"].is_null());
  EXPECT_EQ(j["complete"], true);
}

// ---------------------------------------------------------------- summary.md

bool HasLine(const std::string& text, const std::string& line) {
  for (const std::string& l : Lines(text)) {
    if (l == line) return true;
  }
  return false;
}

TEST(SummaryMarkdown, Table6RowsPerController) {
  const Fixture f = MakeFixture();
  const std::string md = FormatSummaryMarkdown(f.plan, f.summary);
  EXPECT_TRUE(HasLine(md, "## Paper comparison on S1")) << md;
  EXPECT_TRUE(HasLine(md, "### Scenario `S1`"));
  EXPECT_TRUE(
      HasLine(md, "**Table 6 style** (the paper's summary table, with this project's metrics):"));
  EXPECT_TRUE(HasLine(md,
                      "| controller | runs | failure rate | execution time (µs per call) | "
                      "chattering (%) | control input energy (%) | tracking RMSE (m) | "
                      "steady-state error (m) |"));
  EXPECT_TRUE(HasLine(md,
                      "| `C-SMC` | 3 | 0 % (0/3) | 1.23 (in-loop mean; p99 5.60) | 7.40 ± 0.20 | "
                      "8.60 ± 0.40 | n/a | 0.115 ± 0.010 |"))
      << md;
  EXPECT_TRUE(
      HasLine(md,
              "| `C-DLSDF` | 3 | 0 % (0/3) | 1.23 (in-loop mean; p99 5.60) | 0.650 ± 0.050 | "
              "7.40 ± 0.40 | n/a | 0.062 ± 0.010 |"));
  EXPECT_TRUE(HasLine(md,
                      "| `C-X` | 3 | 33.3 % (1/3) | 1.23 (in-loop mean; p99 5.60) | 0.50 ± 0.10 | "
                      "5.0 ± 1.0 | n/a | 0.050 ± 0.010 |"));
  EXPECT_NE(md.find("depends on the machine"), std::string::npos);
  // The summaries cite docs/model.md, never the specification (issue 16).
  EXPECT_EQ(md.find("spec §"), std::string::npos);
  EXPECT_EQ(md.find("spec's"), std::string::npos);
  EXPECT_NE(md.find("docs/model.md §14"), std::string::npos);
}

TEST(SummaryMarkdown, Table2DecisionsPerController) {
  const Fixture f = MakeFixture();
  const std::string md = FormatSummaryMarkdown(f.plan, f.summary);
  // Columns: C-SMC, C-FSMC, C-DLSDF, C-X (one diverged run of three).
  const std::vector<std::string> expected = {
      "| requirement | criterion | `C-SMC` | `C-FSMC` | `C-DLSDF` | `C-X` |",
      "|---|---|---|---|---|---|",
      "| Stable | no diverged run | PASS | PASS | PASS | FAIL |",
      "| No deviation after the disturbance | `deviation_count` = 0 in every run | FAIL | FAIL | "
      "PASS | FAIL |",
      "| Returns after a deviation | `remains_deviated` = 0 in every run | PASS | FAIL | PASS | "
      "FAIL |",
      "| Chattering below 1 % | mean `chattering_tracking_pct` < 1 | FAIL | PASS | PASS | PASS |",
      "| Steady-state error below 0.1 m | mean `steady_state_error_m` < 0.1 | FAIL | FAIL | PASS | "
      "PASS |",
      "| Settling within 10 s | `settling_time_s` defined and < 10 in every run (n/a when never "
      "defined) | n/a | FAIL | PASS | FAIL |",
      "| Overshoot below 10 % | `overshoot_pct` < 10 in every run where defined | PASS | FAIL | "
      "n/a | FAIL |",
      "| Estimation delay below 0.1 s | `pe_delay_s` < 0.1 in every run where defined | PASS | "
      "PASS | PASS | FAIL |",
      "| Control energy within 10 % of the ideal | mean `control_energy_excess_tracking_pct` < 10 "
      "| "
      "PASS | PASS | PASS | PASS |",
  };
  const std::vector<std::string> lines = Lines(md);
  auto start = std::find(lines.begin(), lines.end(), expected[0]);
  ASSERT_NE(start, lines.end()) << md;
  ASSERT_GE(static_cast<std::size_t>(lines.end() - start), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(start[i], expected[i]);
  EXPECT_NE(md.find("this project's reading of the paper's Table 2"), std::string::npos);
}

TEST(SummaryMarkdown, PairedDifferencesAgainstTheBaseline) {
  const Fixture f = MakeFixture();
  const std::string md = FormatSummaryMarkdown(f.plan, f.summary);
  EXPECT_TRUE(HasLine(md,
                      "* `C-DLSDF`: Δ SSE = -0.0530 m [-0.0600, -0.0460], win rate 100 % (n = 3); "
                      "Δ chattering = -6.75 pp [-7.00, -6.50], win rate 100 % (n = 3)"))
      << md;
  EXPECT_TRUE(HasLine(md,
                      "* `C-FSMC`: Δ SSE = 0.172 m [0.150, 0.190], win rate 0 % (n = 3); "
                      "Δ chattering = -6.91 pp [-7.20, -6.62], win rate 100 % (n = 3)"));
  EXPECT_TRUE(HasLine(md,
                      "* `C-X`: Δ SSE = -0.0650 m (no CI), win rate 100 % (n = 1); "
                      "Δ chattering: no paired runs"));
  // The baseline is not compared with itself.
  EXPECT_EQ(md.find("* `C-SMC`:"), std::string::npos);
}

TEST(SummaryMarkdown, HeaderCompleteAndIncomplete) {
  Fixture f = MakeFixture();
  std::string md = FormatSummaryMarkdown(f.plan, f.summary);
  EXPECT_EQ(md.rfind("# Experiment `paper-s1`\n\nS1 with the three paper presets.\n\n", 0), 0u);
  EXPECT_TRUE(HasLine(md, "* Seeds: 1–3 (3 per scenario × controller)"));
  EXPECT_TRUE(HasLine(md, "* Runs: 12 of 12 done"));
  EXPECT_TRUE(HasLine(md,
                      "* Baseline: `C-SMC` (paired differences are candidate − baseline on the "
                      "same scenario and seeds)"));
  EXPECT_EQ(md.find("Incomplete"), std::string::npos);

  f.summary.runs_done = 10;
  f.summary.groups[3].runs = 1;
  md = FormatSummaryMarkdown(f.plan, f.summary);
  EXPECT_TRUE(HasLine(md, "* Runs: 10 of 12 done"));
  EXPECT_NE(md.find("**Incomplete experiment: only 10 of 12 planned runs are done (2 missing).**"),
            std::string::npos);
  EXPECT_NE(md.find("| `C-X` | 1 of 3 | "), std::string::npos);

  f.plan.seeds = {1, 2, 3, 7, 9, 10};
  f.summary.baseline.reset();
  md = FormatSummaryMarkdown(f.plan, f.summary);
  EXPECT_TRUE(HasLine(md, "* Seeds: 1–3, 7, 9, 10 (6 per scenario × controller)"));
  EXPECT_TRUE(HasLine(md, "* Baseline: none (no paired differences)"));
  EXPECT_EQ(md.find("Paired differences"), std::string::npos);
}

TEST(SummaryMarkdown, AppendixListsEveryMetricPerGroup) {
  Fixture f = MakeFixture();
  MetricSummary& ise = M(f.summary.groups[0], "ise_x");
  ise.stats = SampleStats{1,          12345678.0, 0.0,        {},         {},
                          12345678.0, 12345678.0, 12345678.0, 12345678.0, 12345678.0};
  // A mean that rounds to zero is unsigned; 9.996 at three digits is 10.0, not 10.00.
  M(f.summary.groups[1], "sse_bias_x_m").stats = Stats(3, -1e-5, -0.01001, 0.00999, 0.00999);
  M(f.summary.groups[1], "tv_U1").stats = Stats(1, 9.996, 9.996, 9.996, 9.996);
  M(f.summary.groups[1], "tv_U1").stats->ci95_low.reset();
  M(f.summary.groups[1], "tv_U1").stats->ci95_high.reset();
  f.summary.groups.push_back(MakeGroup("S2", "C-SMC", 0));
  const std::string md = FormatSummaryMarkdown(f.plan, f.summary);
  EXPECT_TRUE(HasLine(md, "## Appendix: every metric per scenario × controller"));
  EXPECT_TRUE(HasLine(md,
                      "| `sse_bias_x_m` | m | 3 | 0.000 ± 0.010 | -1.00e-05 | 0.00999 | "
                      "0.00999 | 0 | — |"));
  EXPECT_TRUE(HasLine(md, "| `tv_U1` | N/s | 1 | 10.0 | 10.0 | 10.0 | 10.0 | 0 | — |"));
  EXPECT_TRUE(HasLine(md, "### `S1` × `C-SMC`"));
  EXPECT_TRUE(HasLine(md,
                      "| metric | unit | n | mean ± CI | median | worst | CVaR 0.9 | undefined | "
                      "Δ vs baseline (win rate) |"));
  // n = 1: the plain value, in scientific notation at this magnitude; '*' escaped in the unit.
  EXPECT_TRUE(HasLine(md,
                      "| `ise_x` | m^2\\*s | 1 | 1.23e+07 | 1.23e+07 | 1.23e+07 | 1.23e+07 | "
                      "0 | — |"))
      << md;
  EXPECT_TRUE(HasLine(md, "| `settling_time_s` | s | 0 | n/a | — | — | — | 3 | — |"));
  EXPECT_TRUE(
      HasLine(md,
              "| `steady_state_error_m` | m | 3 | 0.062 ± 0.010 | 0.0620 | 0.0700 | 0.0700 | 0 "
              "| -0.0530 [-0.0600, -0.0460] (100 %) |"));
  // Every metric once per group that ran (4 groups), none for the group without a run.
  for (const MetricInfo& info : MetricTable()) {
    const std::string cell = fmt::format("| `{}` |", info.name);
    std::size_t count = 0;
    for (std::size_t at = md.find(cell); at != std::string::npos; at = md.find(cell, at + 1)) {
      ++count;
    }
    EXPECT_EQ(count, 4u) << info.name;
  }
  EXPECT_TRUE(HasLine(md, "### `S2` × `C-SMC`"));
  EXPECT_TRUE(HasLine(md, "No finished run (0 of 3)."));
}

TEST(SummaryMarkdown, ComparabilitySection) {
  Fixture f = MakeFixture();
  std::string md = FormatSummaryMarkdown(f.plan, f.summary);
  const std::size_t section = md.find("\n## Comparability\n");
  ASSERT_NE(section, std::string::npos);
  const std::string tail = md.substr(section);
  EXPECT_NE(tail.find("The paper's Table 6 numbers cannot be compared"), std::string::npos);
  EXPECT_NE(tail.find("chattering, control input energy or the steady-state error"),
            std::string::npos);
  EXPECT_NE(tail.find("same sensors, position estimator and motor lag"), std::string::npos);
  EXPECT_NE(tail.find("truth states and no motor lag"), std::string::npos);
  EXPECT_NE(tail.find("(59, 63, 66 s)"), std::string::npos);
  EXPECT_NE(tail.find("No run of this experiment has `paper_mode` set."), std::string::npos);

  RunSpec run;
  run.scenario = "S1";
  run.controller = "C-SMC-paper";
  run.params.paper_mode = true;
  f.plan.runs = {run, run};
  md = FormatSummaryMarkdown(f.plan, f.summary);
  EXPECT_NE(md.find("Runs with `paper_mode` set: `S1` × `C-SMC-paper`."), std::string::npos);
}

TEST(SummaryMarkdown, LabelsWithPipesDoNotBreakTables) {
  Fixture f = MakeFixture();
  f.plan.studies[0].controllers[0] = "a|b";
  f.summary.groups[0].controller = "a|b";
  const std::string md = FormatSummaryMarkdown(f.plan, f.summary);
  EXPECT_NE(md.find("| `a\\|b` | 3 | 0 % (0/3) |"), std::string::npos);
}

// ---------------------------------------------------------------- docs

void CollectKeys(const json& value, std::set<std::string>& keys) {
  if (value.is_object()) {
    for (const auto& item : value.items()) {
      keys.insert(item.key());
      // Metric names are documented in docs/metrics.md; document the shape, not each name.
      if (item.key() != "metrics") CollectKeys(item.value(), keys);
      if (item.key() == "metrics" && item.value().is_object() && !item.value().empty()) {
        const json& first = item.value().begin().value();
        if (first.is_object()) CollectKeys(first, keys);
      }
    }
  } else if (value.is_array()) {
    for (const json& v : value) CollectKeys(v, keys);
  }
}

TEST(ExperimentOutputDoc, NamesEveryJsonKeyAndCsvColumn) {
  std::ifstream in("docs/experiment-output.md");  // tests run from the repository root
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  ASSERT_FALSE(doc.empty()) << "docs/experiment-output.md not found";
  const Fixture f = MakeFixture();
  std::set<std::string> keys;
  CollectKeys(SummaryToJson(f.plan, f.summary), keys);
  CollectKeys(RunRecordToJson(MakeRecord(0, "S1", "C-SMC", 1)), keys);
  for (const char* column : {"index", "scenario", "controller", "seed", "exit_status",
                             "divergence_reason", "end_time_s"}) {
    keys.insert(column);
  }
  for (const std::string& key : keys) {
    EXPECT_NE(doc.find(fmt::format("`{}`", key)), std::string::npos)
        << "docs/experiment-output.md does not name `" << key << "`";
  }
  EXPECT_NE(doc.find("## manifest.json"), std::string::npos);
  for (const char* requirement :
       {"Stable", "No deviation after the disturbance", "Returns after a deviation",
        "Chattering below 1 %", "Steady-state error below 0.1 m", "Settling within 10 s",
        "Overshoot below 10 %", "Estimation delay below 0.1 s",
        "Control energy within 10 % of the ideal"}) {
    EXPECT_NE(doc.find(requirement), std::string::npos) << requirement;
  }
}

}  // namespace
}  // namespace rotorlab::io

// ---------------------------------------------------------------- findings text (issue 16)

namespace rotorlab::io {
namespace {

Finding PairFinding(std::string_view metric, std::string a, std::string b, double mean_diff,
                    double low, double high, double mean_a, double mean_b, Verdict v) {
  Finding f;
  f.study = "s";
  f.scenario = "S1";
  f.metric = metric;
  f.a = std::move(a);
  f.b = std::move(b);
  f.n = 10;
  f.mean_diff = mean_diff;
  f.ci95_low = low;
  f.ci95_high = high;
  f.mean_a = mean_a;
  f.mean_b = mean_b;
  f.verdict = v;
  f.wins_a = v == Verdict::kABetter ? 10 : 0;
  f.wins_b = v == Verdict::kBBetter ? 10 : 0;
  return f;
}

json FindingsSummary(const std::vector<Finding>& findings) {
  json summary = json::object();
  summary["studies"] = json::array(
      {{{"name", "s"},
        {"scenarios", {"S1"}},
        {"controllers", {"smc", "fsmc", "dlsdf"}},
        {"design", nullptr},
        {"tuning", nullptr},
        {"comparability",
         {{"effective.observer", {{"smc", "none"}, {"fsmc", "none"}, {"dlsdf", "eso"}}},
          {"controller.name", {{"smc", "smc"}, {"fsmc", "fsmc"}, {"dlsdf", "dlsdf"}}}}}}});
  summary["findings"] = FindingsToJson(findings);
  summary["switching_gain_warnings"] = json::array();
  return summary;
}

TEST(FindingsMarkdown, StrongestFirstFlippedToTheBetterSideAndHonestAboutNoise) {
  std::vector<Finding> f = {
      // smc − dlsdf: dlsdf much better on chattering, smc slightly better on overshoot-free SSE.
      PairFinding("chattering_tracking_pct", "smc", "dlsdf", 6.4, 6.2, 6.5, 7.0, 0.6,
                  Verdict::kBBetter),
      PairFinding("steady_state_error_m", "smc", "dlsdf", -0.01, -0.015, -0.005, 0.05, 0.06,
                  Verdict::kABetter),
      // fsmc − dlsdf: round-off apart.
      PairFinding("steady_state_error_m", "fsmc", "dlsdf", -1e-16, -7e-16, 5e-16, 0.0457, 0.0457,
                  Verdict::kNoDifference),
  };
  Finding same =
      PairFinding("deviated_time_s", "fsmc", "dlsdf", 0, 0, 0, 0, 0, Verdict::kNoDifference);
  same.identical = true;
  f.push_back(same);
  Finding one = PairFinding("rmse_pos_tracking_m", "smc", "fsmc", 0.1, 0, 0, 0.2, 0.1,
                            Verdict::kNoDifference);
  one.n = 1;
  one.ci95_low.reset();
  one.ci95_high.reset();
  f.push_back(one);
  const std::string md = FormatStudyPreambleMarkdown(FindingsSummary(f), "s");
  // The pair's subject is the side that is better on its strongest difference, Δ read that way.
  EXPECT_NE(md.find("* `dlsdf` has lower chattering (Δ -6.40 pp [-6.50, -6.20], -91 %; lower on "
                    "10/10 seeds) than `smc`"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("but higher steady-state error (Δ +0.0100 m [0.0050, 0.0150]"),
            std::string::npos)
      << md;
  // Indistinguishable: at the values' precision, with "identical" said as such.
  EXPECT_NE(md.find("`fsmc` and `dlsdf` are indistinguishable on every headline metric (n = 10): "
                    "steady-state error (Δ 0.0000 m [0.0000, 0.0000]); identical on every seed "
                    "in time deviated."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("`smc` and `fsmc` have one common seed only, so nothing is claimed: tracking "
                    "RMSE (Δ +0.100 m, one seed only: no interval)."),
            std::string::npos)
      << md;
  // The comparability table shows the observer the presets give.
  EXPECT_NE(md.find("| `effective.observer` | none | none | eso |"), std::string::npos) << md;
  EXPECT_TRUE(FormatStudyPreambleMarkdown(FindingsSummary(f), "no-such-study").empty());
}

// A tuned study written without its search (Python's run_experiment) says so instead of claiming
// tuned gains; once tuned it gives the table.
TEST(FindingsMarkdown, TuningSaysWhetherTheSearchRan) {
  json summary = FindingsSummary({});
  json tuning = {{"objective", "mean(rmse_pos_tracking_m)"},
                 {"method", "pio"},
                 {"budget", 40},
                 {"optimizer_seed", 1},
                 {"seeds", {101, 102}},
                 {"done", false},
                 {"folder", "tuned/"},
                 {"controllers",
                  {{"smc",
                    {{"params", {"controller.x.k=0.1:3"}},
                     {"start", {0.5}},
                     {"tuned", json::object()},
                     {"objective_start", nullptr},
                     {"objective_best", nullptr},
                     {"evaluations", 0}}}}}};
  summary["studies"][0]["tuning"] = tuning;
  const std::string untuned = FormatStudyPreambleMarkdown(summary, "s");
  EXPECT_NE(untuned.find("**Tuning not run**"), std::string::npos) << untuned;
  EXPECT_NE(untuned.find("every label flies the experiment's own gains"), std::string::npos);
  EXPECT_EQ(untuned.find("each controller tuned with"), std::string::npos) << untuned;
  tuning["done"] = true;
  tuning["controllers"]["smc"]["tuned"] = {{"controller.x.k", 0.25}};
  tuning["controllers"]["smc"]["objective_start"] = 2.0;
  tuning["controllers"]["smc"]["objective_best"] = 1.5;
  tuning["controllers"]["smc"]["evaluations"] = 38;
  summary["studies"][0]["tuning"] = tuning;
  const std::string tuned = FormatStudyPreambleMarkdown(summary, "s");
  EXPECT_NE(tuned.find("**Tuning**: each controller tuned with `pio`"), std::string::npos) << tuned;
  EXPECT_NE(tuned.find("| `smc` | `controller.x.k` = 0.25 | 2.000 → 1.500 | 38 |"),
            std::string::npos)
      << tuned;
}

}  // namespace
}  // namespace rotorlab::io
