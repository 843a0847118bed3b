// report/: reading result files, planning the figures from them, the Markdown and SVG handling and
// the page (issue 6), on hand-built results in memory (no simulation, no gnuplot). The figures'
// data must repeat the numbers of the files they come from; every controller keeps its colour.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "figure_data.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/io/trace_writer.h"
#include "rotorlab/report/figure_rules.h"
#include "rotorlab/report/figures.h"
#include "rotorlab/report/html.h"
#include "rotorlab/report/results.h"
#include "rotorlab/report/tables.h"

namespace rotorlab::report {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------- builders

// A 1-kHz log of `seconds` with smooth, distinct signals per `k` (one per controller).
SimLog MakeLog(double seconds, double k) {
  const std::size_t rows = static_cast<std::size_t>(std::lround(seconds * 1000.0)) + 1;
  SimLog log(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    log.BeginRow();
    const double t = static_cast<double>(r) / 1000.0;
    for (std::size_t c = 0; c < kLogColumnCount; ++c) log.Set(static_cast<LogColumn>(c), 0.0);
    log.Set(LogColumn::kT, t);
    log.Set(LogColumn::kX, std::sin(0.5 * t) + 0.01 * k);
    log.Set(LogColumn::kY, std::cos(0.5 * t));
    log.Set(LogColumn::kZ, 0.1 * t);
    log.Set(LogColumn::kXRef, std::sin(0.5 * t));
    log.Set(LogColumn::kYRef, std::cos(0.5 * t));
    log.Set(LogColumn::kZRef, 0.1 * t + 0.02 * k);
    log.Set(LogColumn::kZHat, 0.1 * t + 0.02 * std::sin(3.0 * t));
    log.Set(LogColumn::kGpsZ, 0.1 * std::floor(10.0 * t) / 10.0);
    log.Set(LogColumn::kDx, t > 2.0 ? 0.5 : 0.0);
    log.Set(LogColumn::kDhatX, t > 2.2 ? 0.45 : 0.0);
    log.Set(LogColumn::kU1, 27.0 + 0.1 * std::sin(40.0 * t));
    log.Set(LogColumn::kU2, r % 2 == 0 ? k : -k);
    for (const LogColumn c :
         {LogColumn::kOmega1, LogColumn::kOmega2, LogColumn::kOmega3, LogColumn::kOmega4}) {
      log.Set(c, 17.5 + 0.01 * static_cast<double>(r % 7));
    }
  }
  return log;
}

struct Group {
  std::string controller;
  bool traced = true;
};

// A results folder in memory: one study of `groups` on scenario "s1" (a helix with a disturbance
// from 2 s), 2 seeds, a metrics.csv row per run and summary statistics for a few metrics.
Results MakeResults(const std::vector<Group>& groups) {
  Results r;
  r.dir = "/nonexistent";
  r.seeds = {1, 2};
  json study = {{"name", "st"},
                {"title", "The study"},
                {"scenarios", {"s1"}},
                {"controllers", json::array()}};
  json summary_groups = json::array();
  r.metrics.source = "metrics.csv";
  r.metrics.header = {"index",      "scenario",   "controller",     "seed",           "exit_status",
                      "end_time_s", "rmse_pos_m", "chattering_pct", "settling_time_s"};
  std::size_t index = 0;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const Group& g = groups[i];
    study["controllers"].push_back(g.controller);
    json metrics = json::object();
    const double mean = 0.1 * static_cast<double>(i + 1);
    metrics["rmse_pos_m"] = {{"unit", "m"},
                             {"better", "lower"},
                             {"n", 2},
                             {"mean", mean},
                             {"ci95", {mean - 0.05, mean + 0.05}}};
    metrics["chattering_pct"] = {
        {"unit", "%"}, {"better", "lower"}, {"n", 2}, {"mean", 1.5 * mean}, {"ci95", nullptr}};
    summary_groups.push_back(
        {{"scenario", "s1"}, {"controller", g.controller}, {"metrics", metrics}});
    for (const std::uint64_t seed : r.seeds) {
      r.metrics.rows.push_back({fmt::format("{}", index++), "s1", g.controller,
                                fmt::format("{}", seed), "completed", "6", "0.1", "0.2", ""});
    }
    GroupRun run;
    run.scenario = "s1";
    run.controller = g.controller;
    run.seed = 1;
    run.dir = fmt::format("runs/s1/{}/seed-1", g.controller);
    ScenarioParams params;
    params.horizon_s = 6.0;
    params.disturbances.push_back(PaperRandomParams{.start_s = 2.0});
    params.controller = i == 1 ? DlsdfDefaults() : SmcDefaults();
    run.params = params;
    run.scenario_yaml = "name: s1\n";
    if (g.traced) {
      const SimLog log = MakeLog(6.0, static_cast<double>(i));
      run.trace = ParseCsv(io::FormatTraceCsv(log), run.dir / "trace.csv");
      run.window = ParseCsv(io::FormatTraceWindowCsv(log, io::DefaultTraceWindow(params, 6.0)),
                            run.dir / "trace_window.csv");
    } else {
      run.problems.push_back("runs/s1/x/seed-1/trace.csv is missing");
    }
    r.groups.push_back(std::move(run));
  }
  r.summary = {{"name", "exp"},
               {"description", "d"},
               {"seeds", r.seeds},
               {"studies", {study}},
               {"groups", summary_groups}};
  r.manifest = {{"experiment", "exp"}, {"status", "complete"}, {"seeds", r.seeds}};
  r.summary_md =
      "# Experiment `exp`\n\nd\n\n* Seeds: 1, 2\n\n## The study\n\nStudy `st`.\n\n### Scenario "
      "`s1`\n\n**Table 6 style** (x):\n\n| controller | runs |\n|---|---|\n| `a` | 2 |\n\n"
      "**Required performance** (Table 2 style):\n\n| requirement | criterion | `a` "
      "|\n|---|---|---|\n"
      "| Stable | no diverged run | PASS |\n\n## Appendix: every metric per scenario × "
      "controller\n\n"
      "### `s1` × `a`\n\n| metric | unit |\n|---|---|\n| `ise_x` | m^2\\*s |\n\n## "
      "Comparability\n\n"
      "* one\n  two\n";
  return r;
}

const Figure* Find(const FigurePlan& plan, const std::string& id) {
  for (const Figure& f : plan.figures) {
    if (f.id == id) return &f;
  }
  return nullptr;
}

using test_support::DataBlock;

std::vector<DataBlock> Blocks(const std::string& data) {
  return test_support::ParseDataBlocks(data);
}

// ---------------------------------------------------------------- CSV

TEST(ReportCsv, ParsesTextFieldsAndRejectsRaggedRows) {
  const CsvTable t = ParseCsv("a,b,c\n1,,nan\n-0,2.5e-3,x\n", "f.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "");
  EXPECT_EQ(t.Require("c"), 2u);
  EXPECT_FALSE(t.Find("d"));
  EXPECT_THROW(t.Require("d"), ReportInputError);
  EXPECT_FALSE(ParseNumber(t.rows[0][1]));  // undefined
  EXPECT_TRUE(std::isnan(*ParseNumber(t.rows[0][2])));
  EXPECT_EQ(*ParseNumber("2.5e-3"), 2.5e-3);
  EXPECT_FALSE(ParseNumber("x"));
  EXPECT_FALSE(ParseNumber("1.5m"));
  try {
    ParseCsv("a,b\n1,2\n3\n", "runs/t.csv");
    FAIL() << "ragged row accepted";
  } catch (const ReportInputError& e) {
    EXPECT_EQ(std::string(e.what()), "runs/t.csv:3: 1 fields, the header has 2");
  }
  EXPECT_THROW(ParseCsv("", "e.csv"), ReportInputError);
}

// ---------------------------------------------------------------- figures

TEST(PlanFigures, DrawsTheCatalogueForAStudy) {
  const FigurePlan plan = PlanFigures(MakeResults({{"a"}, {"b"}}));
  std::set<std::string> ids;
  for (const Figure& f : plan.figures) {
    ids.insert(f.id);
    EXPECT_EQ(f.section, "st/s1") << f.id;
    EXPECT_NE(f.title.find("s1"), std::string::npos) << f.id;
    EXPECT_FALSE(f.data.empty()) << f.id;
    EXPECT_FALSE(f.caption.empty()) << f.id;
  }
  // b is dlsdf (the proposed controller, with its LESO): the estimator and observer figures are
  // its run; a is smc.
  EXPECT_EQ(ids, (std::set<std::string>{"s1.st.position", "s1.st.metrics", "s1.b.estimator",
                                        "s1.b.observer", "s1.a.trajectory", "s1.a.inputs",
                                        "s1.b.trajectory", "s1.b.inputs"}));
  for (const char* id : {"s1.a.inputs", "s1.b.trajectory", "s1.b.observer"}) {
    const Figure* f = Find(plan, id);
    ASSERT_NE(f, nullptr) << id;
    EXPECT_NE(f->title.find("seed 1"), std::string::npos) << f->title;
  }
  const std::string script = FigureScript(*Find(plan, "s1.st.position"));
  EXPECT_NE(script.find("set output \"s1.st.position.png\""), std::string::npos);
  EXPECT_NE(script.find("set output \"s1.st.position.svg\""), std::string::npos);
  EXPECT_NE(script.find("pngcairo"), std::string::npos);
}

// Every data row of a trace block repeats the trace's text for that row, column by column.
TEST(PlanFigures, DataFilesRepeatTheTraceNumbers) {
  const Results results = MakeResults({{"a"}, {"b"}});
  const FigurePlan plan = PlanFigures(results);
  int checked = 0;
  for (const Figure& f : plan.figures) {
    for (const DataBlock& block : Blocks(f.data)) {
      const std::size_t colon = block.source.find(": runs/");
      if (colon == std::string::npos) continue;
      const std::string file = block.source.substr(colon + 2);
      const GroupRun* g = nullptr;
      for (const GroupRun& run : results.groups) {
        if (file.starts_with(run.dir.string() + "/")) g = &run;
      }
      ASSERT_NE(g, nullptr) << block.source;
      const CsvTable& table = file.ends_with("trace_window.csv") ? *g->window : *g->trace;
      std::map<std::string, std::size_t> row_of_t;
      for (std::size_t r = 0; r < table.rows.size(); ++r) row_of_t[table.rows[r][0]] = r;
      for (const auto& row : block.rows) {
        ASSERT_EQ(row.size(), block.columns.size()) << f.id;
        const auto it = row_of_t.find(row[0]);
        ASSERT_NE(it, row_of_t.end()) << f.id << ": t = " << row[0] << " is not in " << file;
        for (std::size_t c = 0; c < block.columns.size(); ++c) {
          if (const auto col = table.Find(block.columns[c])) {
            EXPECT_EQ(row[c], table.rows[it->second][*col]) << f.id << " " << block.columns[c];
            ++checked;
          } else {
            // The one derived column: the error norm of the same row's numbers.
            ASSERT_EQ(block.columns[c], "error_norm") << f.id;
            const auto v = [&](const char* name) {
              return *ParseNumber(table.rows[it->second][table.Require(name)]);
            };
            const double e =
                std::hypot(v("x_ref") - v("x"), v("y_ref") - v("y"), v("z_ref") - v("z"));
            EXPECT_NEAR(*ParseNumber(row[c]), e, 1e-5 * (1.0 + e)) << f.id;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(PlanFigures, BarsHoldTheSummaryStatistics) {
  const Results results = MakeResults({{"a"}, {"b"}});
  const FigurePlan plan = PlanFigures(results);
  const Figure* bars = Find(plan, "s1.st.metrics");
  ASSERT_NE(bars, nullptr);
  int checked = 0;
  for (const DataBlock& block : Blocks(bars->data)) {
    const std::string metric = block.source.substr(0, block.source.find(':'));
    for (const auto& row : block.rows) {
      const json& m = (*results.GroupSummary("s1", row[1]))["metrics"];
      if (!m.contains(metric)) {
        EXPECT_EQ(row[2], "") << metric;  // undefined: no bar, "n/a"
        continue;
      }
      EXPECT_EQ(row[2], fmt::format("{}", m[metric]["mean"].get<double>())) << metric;
      if (m[metric]["ci95"].is_null()) {
        EXPECT_EQ(row[3], "");
      } else {
        EXPECT_EQ(row[3], fmt::format("{}", m[metric]["ci95"][0].get<double>()));
        EXPECT_EQ(row[4], fmt::format("{}", m[metric]["ci95"][1].get<double>()));
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);  // two metrics of the summary x two controllers
  EXPECT_NE(bars->body.find("set label 10 \"n/a\""), std::string::npos);
}

// A metric that is zero in every run (no deviated time on S2, say) draws no visible bar: its panel
// says "0" at each controller and gets a range, not an empty one gnuplot complains about.
TEST(PlanFigures, AllZeroBarsSayZero) {
  Results results = MakeResults({{"a"}, {"b"}});
  for (json& g : results.summary["groups"]) {
    g["metrics"]["chattering_pct"]["mean"] = 0.0;
    g["metrics"]["chattering_pct"]["ci95"] = {0.0, 0.0};
  }
  const FigurePlan plan = PlanFigures(results);
  const Figure* bars = Find(plan, "s1.st.metrics");
  ASSERT_NE(bars, nullptr);
  const std::string& body = bars->body;
  const std::size_t panel = body.find("set title \"Chattering");
  ASSERT_NE(panel, std::string::npos);
  const std::size_t next = body.find("plot ", panel);
  const std::string before_plot = body.substr(0, next);
  const std::size_t labels = before_plot.rfind("unset label");
  ASSERT_NE(labels, std::string::npos);
  const std::string setup = before_plot.substr(labels);
  EXPECT_NE(setup.find("set label 10 \"0\" at 0,"), std::string::npos) << setup;
  EXPECT_NE(setup.find("set label 11 \"0\" at 1,"), std::string::npos) << setup;
  EXPECT_NE(setup.find("set yrange [0:1]"), std::string::npos) << setup;
  // A panel with numbers gets room above its tallest whisker: rmse_pos_m's interval ends at
  // 0.25, so the axis ends at the next step, 0.3.
  EXPECT_NE(body.find("set yrange [0:0.3]"), std::string::npos) << body;
}

// Whiskers only where the runs differ: chattering_pct has no interval (ci95 null), rmse_pos_m
// has one; a metric whose runs are identical (sd 0) gets none either, and the title says so.
TEST(PlanFigures, IntervalsOnlyWhereRunsDiffer) {
  Results results = MakeResults({{"a"}, {"b"}});
  const auto whiskers = [](const Figure& f) {
    int n = 0;
    for (std::size_t i = f.body.find("with vectors"); i != std::string::npos;
         i = f.body.find("with vectors", i + 1)) {
      ++n;
    }
    return n;
  };
  {
    const FigurePlan plan = PlanFigures(results);
    const Figure* bars = Find(plan, "s1.st.metrics");
    ASSERT_NE(bars, nullptr);
    EXPECT_EQ(whiskers(*bars), 1);  // rmse_pos_m only
    EXPECT_NE(bars->title.find("95 % CI where the runs differ"), std::string::npos) << bars->title;
  }
  for (json& g : results.summary["groups"]) {
    json& m = g["metrics"]["rmse_pos_m"];
    m["sd"] = 0.0;
  }
  const FigurePlan plan = PlanFigures(results);
  const Figure* bars = Find(plan, "s1.st.metrics");
  ASSERT_NE(bars, nullptr);
  EXPECT_EQ(whiskers(*bars), 0);
  EXPECT_NE(bars->title.find("identical runs"), std::string::npos) << bars->title;
}

// gnuplot 5.4 carries the multiplot fill order from one script to the next even over
// `reset session`, and the report draws many scripts in one gnuplot: each layout must say its own.
// gnuplot 5.4 carries a multiplot's fill order over `reset session`; the figures place every
// panel at explicit margins instead of relying on a layout's order, and every panel stays on the
// canvas.
TEST(PlanFigures, EveryPanelSitsAtExplicitMarginsOnTheCanvas) {
  const FigurePlan plan = PlanFigures(MakeResults({{"a"}, {"b"}}));
  int panels = 0;
  for (const Figure& f : plan.figures) {
    std::istringstream body(FigureScript(f));
    for (std::string line; std::getline(body, line);) {
      EXPECT_EQ(line.find("set multiplot layout"), std::string::npos) << f.id << ": " << line;
      for (const char* side : {"set lmargin at screen ", "set rmargin at screen ",
                               "set bmargin at screen ", "set tmargin at screen "}) {
        if (!line.starts_with(side)) continue;
        ++panels;
        const double at = std::stod(line.substr(std::string(side).size()));
        EXPECT_GT(at, 0.0) << f.id << ": " << line;
        EXPECT_LT(at, 1.0) << f.id << ": " << line;
      }
    }
  }
  EXPECT_GE(panels, 40);
}

TEST(PlanFigures, EveryControllerKeepsItsColour) {
  const Results results = MakeResults({{"a"}, {"b"}, {"c"}});
  const FigurePlan plan = PlanFigures(results);
  std::set<std::string> colours;
  for (const char* c : {"a", "b", "c"}) {
    const std::string colour = ControllerColour(results, c);
    EXPECT_TRUE(colours.insert(colour).second) << c;
    // Wherever a line is titled with the controller, it is drawn in its colour.
    for (const Figure& f : plan.figures) {
      std::stringstream body(f.body);
      std::string line;
      while (std::getline(body, line)) {
        if (line.find(fmt::format("title \"{}\"", c)) == std::string::npos) continue;
        EXPECT_NE(line.find(fmt::format("lc rgb \"{}\"", colour)), std::string::npos)
            << f.id << ": " << line;
      }
    }
  }
}

TEST(PlanFigures, AMissingTraceIsANoteNotAGap) {
  const FigurePlan plan = PlanFigures(MakeResults({{"a"}, {"b", false}}));
  EXPECT_EQ(Find(plan, "s1.b.inputs"), nullptr);
  ASSERT_NE(Find(plan, "s1.a.inputs"), nullptr);
  const Figure* position = Find(plan, "s1.st.position");
  ASSERT_NE(position, nullptr);
  EXPECT_EQ(position->body.find("title \"b\""), std::string::npos);
  bool noted = false;
  for (const std::string& n : plan.notes)
    noted = noted || n.find("trace.csv is missing") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(PlanFigures, ManyControllersShowTheErrorNormOnly) {
  std::vector<Group> groups;
  for (const char* c : {"a", "b", "c", "d", "e"}) groups.push_back({c});
  const FigurePlan plan = PlanFigures(MakeResults(groups));
  EXPECT_NE(Find(plan, "s1.st.error"), nullptr);
  EXPECT_EQ(Find(plan, "s1.st.position"), nullptr);
  EXPECT_EQ(Find(plan, "s1.a.inputs"), nullptr);
  EXPECT_NE(Find(plan, "s1.st.metrics"), nullptr);
}

// A sweep: two axes of two values each; every point's groups carry their own statistics.
Results MakeSweep() {
  Results r = MakeResults({{"a"}, {"b"}});
  json points = json::array();
  int p = 0;
  for (const char* u : {"0.2", "0.4"}) {
    for (const char* v : {"4", "8"}) {
      json groups = json::array();
      for (const char* c : {"a", "b"}) {
        const double mean = 0.1 * (p + 1) + (c[0] == 'b' ? 0.05 : 0.0);
        groups.push_back({{"scenario", "s1"},
                          {"controller", c},
                          {"runs", 2},
                          {"failures", 0},
                          {"metrics",
                           {{"rmse_pos_m",
                             {{"unit", "m"},
                              {"n", 2},
                              {"mean", mean},
                              {"sd", 0.01},
                              {"ci95", {mean - 0.02, mean + 0.02}}}}}}});
      }
      points.push_back({{"grid_point", p++}, {"values", {u, v}}, {"groups", groups}});
    }
  }
  r.summary["grid"] = {
      {"axes",
       {{{"key", "disturbances.0.sigma_mps2"}, {"values", {"0.2", "0.4"}}},
        {{"key", "estimation.observer.position_bandwidth_radps"}, {"values", {"4", "8"}}}}},
      {"points", points}};
  return r;
}

TEST(PlanFigures, SweepsDrawEachMetricAgainstEachAxisAndAHeatMap) {
  const FigurePlan plan = PlanFigures(MakeSweep());
  EXPECT_EQ(Find(plan, "s1.st.metrics"), nullptr);  // no bars pooled over the grid points
  const Figure* f = Find(plan, "sweep.disturbances.0.sigma_mps2.rmse_pos_m");
  ASSERT_NE(f, nullptr);
  EXPECT_NE(Find(plan, "sweep.estimation.observer.position_bandwidth_radps.chattering_pct"),
            nullptr);
  EXPECT_NE(Find(plan,
                 "sweep.heatmap.disturbances.0.sigma_mps2.estimation.observer.position_bandwidth_"
                 "radps.rmse_pos_m"),
            nullptr);
  // The title counts the points, controllers, seeds and runs.
  EXPECT_NE(f->title.find("4 grid points × 2 controllers × 2 seeds = 16 runs"), std::string::npos)
      << f->title;
  // One panel per value of the other axis; each block one controller's line, its points the
  // grid points' means, with the band (the runs differ).
  const std::vector<DataBlock> blocks = Blocks(f->data);
  ASSERT_EQ(blocks.size(), 4u);  // 2 panels x 2 controllers
  EXPECT_EQ(blocks[0].rows.size(), 2u);
  EXPECT_EQ(blocks[0].rows[0].at(1), "0.2");
  EXPECT_DOUBLE_EQ(std::stod(blocks[0].rows[0].at(2)), 0.1);  // point 0, controller a
  EXPECT_DOUBLE_EQ(std::stod(blocks[0].rows[1].at(2)), 0.3);  // point 2: sigma 0.4, bw 4
  EXPECT_NE(f->body.find("filledcurves"), std::string::npos);
  bool noted = false;
  for (const std::string& n : plan.notes) noted = noted || n.find("pooled") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(FigureRules, UnitsWordsRangesAndCoincidence) {
  EXPECT_EQ(PrettyUnit("m^2*s"), "m²·s");
  EXPECT_EQ(PrettyUnit("rad/s^2"), "rad/s²");
  EXPECT_EQ(PrettyUnit("N*m/s"), "N·m/s");
  EXPECT_EQ(PrettyUnit("1"), "");
  EXPECT_EQ(AxisLabel("ISE", "m^2*s"), "ISE [m²·s]");
  EXPECT_EQ(DescribeMetric("ise_pos_after_disturbance").axis, "ISE");
  EXPECT_EQ(DescribeMetric("tv_U1").title, "Tv U1");  // spelt out, never the identifier
  const auto r = PaddedRange({-0.0025, 0.0025}, kMinPositionSpanM);
  EXPECT_NEAR(r.second - r.first, kMinPositionSpanM, 1e-12);
  EXPECT_DOUBLE_EQ(BarTop(9.0), 10.0);
  EXPECT_GT(BarTop(0.25), 0.25 * 1.05);
  const std::vector<double> a = {0.0, 0.5, 1.0}, b = {0.0, 0.501, 1.0}, c = {0.0, 0.6, 1.0};
  EXPECT_TRUE(Coincide(a, b, 1.0));
  EXPECT_FALSE(Coincide(a, c, 1.0));
  EXPECT_FALSE(IntervalIfRunsDiffer(0.0, 1.0, 1.0).any());
  EXPECT_FALSE(IntervalIfRunsDiffer(0.0, 0.9, 1.1).any());  // sd 0: identical runs
  EXPECT_TRUE(IntervalIfRunsDiffer(0.1, 0.9, 1.1).any());
  EXPECT_GT(TextWidthPx("0.0025", 13.5), TextWidthPx("0.1", 13.5));
}

// A coinciding pair is drawn wide under thin, and both legends show.
TEST(PlanFigures, CoincidingRunsStayVisible) {
  Results results = MakeResults({{"a"}, {"b"}});
  results.groups[1].trace = results.groups[0].trace;  // b flew exactly as a
  const FigurePlan plan = PlanFigures(results);
  const Figure* f = Find(plan, "s1.st.position");
  ASSERT_NE(f, nullptr);
  EXPECT_NE(f->body.find("lw 5 title \"a\""), std::string::npos);
  EXPECT_NE(f->body.find("title \"b (on a)\""), std::string::npos);
  EXPECT_NE(f->caption.find("a and b coincide"), std::string::npos) << f->caption;
}

TEST(ReportTables, BooktabsWithHalfWidthsAndUnits) {
  EXPECT_EQ(RoundWithInterval(0.14547, 0.02207),
            (std::pair<std::string, std::string>{"0.145", "0.022"}));
  EXPECT_EQ(RoundWithInterval(7.2722, 0.1342),
            (std::pair<std::string, std::string>{"7.27", "0.13"}));
  EXPECT_EQ(RoundWithInterval(3.14159, std::nullopt).first, "3.14");
  const std::vector<TableFile> tables = FormatTables(MakeResults({{"a"}, {"b_c"}}));
  ASSERT_EQ(tables.size(), 1u);
  EXPECT_EQ(tables[0].stem, "st.s1");
  const std::string& tex = tables[0].tex;
  for (const char* part : {"\\toprule", "\\midrule", "\\bottomrule", "\\texttt{b\\_c}", "RMSE (m)",
                           "$0.100 \\pm 0.050$"}) {
    EXPECT_NE(tex.find(part), std::string::npos) << part << "\n" << tex;
  }
  EXPECT_NE(tables[0].csv.find("rmse_pos_m mean [m],rmse_pos_m ci95 half-width [m]"),
            std::string::npos);
  // A sweep's rows are its grid points x controllers.
  const std::vector<TableFile> sweep = FormatTables(MakeSweep());
  ASSERT_EQ(sweep.size(), 1u);
  EXPECT_EQ(std::count(sweep[0].csv.begin(), sweep[0].csv.end(), '\n'), 1 + 4 * 2);
}

// ---------------------------------------------------------------- Markdown, SVG, page

TEST(ReportHtml, MarkdownTablesCodeAndLists) {
  const std::string html = MarkdownToHtml(
      "# T\n\nA `x<y` and **bold** text\ngoes on.\n\n| a | b |\n|---|---|\n| `p\\|q` | PASS |\n\n"
      "* one\n  more\n* two\n");
  EXPECT_NE(html.find("<h1>T</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<p>A <code>x&lt;y</code> and <strong>bold</strong> text goes on.</p>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<th>a</th><th>b</th>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td><code>p|q</code></td><td class=\"pass\">PASS</td>"), std::string::npos)
      << html;
  EXPECT_NE(html.find("<li>one more</li>\n<li>two</li>"), std::string::npos) << html;
}

TEST(ReportHtml, InlineSvgPrefixesIdsAndReferences) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<svg viewBox=\"0 0 10 10\">\n<title>Gnuplot</title>\n<defs><path "
      "id='gpPt1' d='M0,0'/><clipPath id=\"gpclip1\"/></defs>\n<use xlink:href='#gpPt1' "
      "stroke='#1f77b4'/><g clip-path=\"url(#gpclip1)\"/></svg>\n";
  const std::string out = InlineSvg(svg, "f3-", "A & B");
  EXPECT_EQ(out.find("<?xml"), std::string::npos);
  EXPECT_TRUE(out.starts_with("<svg role=\"img\""));
  EXPECT_NE(out.find("id='f3-gpPt1'"), std::string::npos) << out;
  EXPECT_NE(out.find("href='#f3-gpPt1'"), std::string::npos) << out;
  EXPECT_NE(out.find("id=\"f3-gpclip1\""), std::string::npos) << out;
  EXPECT_NE(out.find("url(#f3-gpclip1)"), std::string::npos) << out;
  EXPECT_NE(out.find("stroke='#1f77b4'"), std::string::npos) << out;  // a colour is no reference
  EXPECT_NE(out.find("<title>A &amp; B</title>"), std::string::npos) << out;
}

// Every id="..." of a page, each once.
void ExpectUniqueIds(const std::string& html, const std::string& page) {
  std::map<std::string, int> ids;
  for (std::size_t i = html.find(" id=\""); i != std::string::npos;
       i = html.find(" id=\"", i + 1)) {
    const std::size_t a = i + 5;
    ++ids[html.substr(a, html.find('"', a) - a)];
  }
  for (const auto& [id, n] : ids) EXPECT_EQ(n, 1) << page << ": id " << id;
}

void ExpectSelfContained(const std::string& html, const std::string& page) {
  EXPECT_EQ(html.find("<script"), std::string::npos) << page;
  EXPECT_EQ(html.find("<link"), std::string::npos) << page;
  EXPECT_EQ(html.find("src="), std::string::npos) << page;
  EXPECT_EQ(html.find("url(http"), std::string::npos) << page;
  EXPECT_EQ(html.find("@import"), std::string::npos) << page;
  EXPECT_EQ(html.find("http://"), std::string::npos) << page;
  EXPECT_EQ(html.find("https://"), std::string::npos) << page;
}

TEST(ReportHtml, PagesHoldEveryTableAndFigureAndFetchNothing) {
  const Results results = MakeResults({{"a"}, {"b"}});
  const FigurePlan plan = PlanFigures(results);
  std::vector<std::string> svgs;
  for (std::size_t i = 0; i < plan.figures.size(); ++i) {
    // gnuplot's own ids repeat within a file and across files.
    svgs.push_back(
        InlineSvg("<svg viewBox=\"0 0 1 1\"><title>Gnuplot</title><g "
                  "id=\"gnuplot_plot_1a\"></g><g id=\"gnuplot_plot_1a\"></g></svg>",
                  fmt::format("f{}-", i), plan.figures[i].id));
  }
  const std::vector<ReportPage> pages = FormatReportPages(results, plan, svgs, {"view.html"});
  ASSERT_EQ(pages.size(), 2u);
  EXPECT_EQ(pages[0].file, "report.html");
  EXPECT_EQ(pages[1].file, "report-st.html");
  const std::string& html = pages[0].html;
  const std::string& study = pages[1].html;
  for (const char* id :
       {"id=\"table6-st-s1\"", "id=\"table2-st-s1\"", "id=\"stats-s1.a\"", "id=\"study-st\"",
        "id=\"study-st-s1\"", "id=\"parameters\"", "id=\"manifest\"", "id=\"manifest-table\"",
        "id=\"figures\"", "id=\"appendix\"", "id=\"controller-colours\"", "id=\"intro-st\"",
        "id=\"figure-map\""}) {
    EXPECT_NE(html.find(id), std::string::npos) << id;
  }
  // The study page: its tables, its introduction and every figure inline, inside its scenario.
  for (const char* id : {"id=\"table6-st-s1\"", "id=\"table2-st-s1\"", "id=\"study-st-s1\"",
                         "id=\"intro-st\"", "id=\"contents\""}) {
    EXPECT_NE(study.find(id), std::string::npos) << id;
  }
  for (const Figure& f : plan.figures) {
    const std::size_t at = study.find(fmt::format("<figure class=\"fig\" id=\"fig-{}\">", f.id));
    ASSERT_NE(at, std::string::npos) << f.id;
    EXPECT_GT(at, study.find("id=\"study-st-s1\"")) << f.id;
    EXPECT_LT(at, study.find("<svg", at)) << f.id;
    // One click from report.html's contents, one from the study page's.
    const std::string link = fmt::format("href=\"report-st.html#fig-{}\"", f.id);
    EXPECT_LT(html.find(link), html.find("</nav>")) << f.id;
    EXPECT_LT(study.find(fmt::format("href=\"#fig-{}\"", f.id)), study.find("</nav>")) << f.id;
    EXPECT_EQ(html.find(fmt::format("<figure class=\"fig\" id=\"fig-{}\">", f.id)),
              std::string::npos);
  }
  // The scenario links its viewer; every section links back to the contents.
  EXPECT_NE(html.find("href=\"view.html#scenario=s1\""), std::string::npos);
  EXPECT_NE(study.find("href=\"view.html#scenario=s1\""), std::string::npos);
  for (const auto& [page, text] : {std::pair{"report.html", html}, std::pair{"study", study}}) {
    ExpectUniqueIds(text, page);
    ExpectSelfContained(text, page);
    std::size_t sections = 0, backs = 0;
    for (std::size_t i = text.find("</section>"); i != std::string::npos;
         i = text.find("</section>", i + 1)) {
      ++sections;
      const std::size_t back = text.rfind("href=\"#contents\"", i);
      const std::size_t open = text.rfind("<section", i);
      backs += back != std::string::npos && back > open ? 1 : 0;
    }
    EXPECT_GE(sections, 2u) << page;
    EXPECT_GE(backs + 1, sections) << page;  // the study page's outer wrapper has none of its own
  }
  EXPECT_NE(html.find("<td class=\"pass\">PASS</td>"), std::string::npos);
  EXPECT_NE(html.find("<li>one two</li>"), std::string::npos);  // Comparability, continued line
}

TEST(ReportHtml, RepeatedSvgIdsBecomeUnique) {
  const std::string svg =
      "<svg><g id='gnuplot_plot_1a'><path d='M0'/></g><g id='gnuplot_plot_1a'/>"
      "<g id=\"x\"/><use xlink:href='#gnuplot_plot_1a'/></svg>";
  const std::string out = UniqueSvgIds(svg);
  EXPECT_NE(out.find("id='gnuplot_plot_1a'"), std::string::npos);
  EXPECT_NE(out.find("id='gnuplot_plot_1a-2'"), std::string::npos);
  EXPECT_NE(out.find("id=\"x\""), std::string::npos);
  EXPECT_NE(out.find("href='#gnuplot_plot_1a'"), std::string::npos);
  const std::string inlined = InlineSvg(svg, "f3-", "t");
  EXPECT_NE(inlined.find("id='f3-gnuplot_plot_1a-2'"), std::string::npos);
  EXPECT_NE(inlined.find("href='#f3-gnuplot_plot_1a'"), std::string::npos);
}

}  // namespace
}  // namespace rotorlab::report
