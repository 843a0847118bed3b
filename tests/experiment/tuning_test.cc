// Gain tuning (experiment/tuning.h): the objective expression (values against hand computation,
// every kind of error with its column), the --param form, scoring a candidate's runs (failures
// and their penalty), a short real search that is the same on 1 thread or 3, and docs/tuning.md
// naming every method and function.

#include "rotorlab/experiment/tuning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "rotorlab/io/tuning_writer.h"
#include "rotorlab/metrics/run_metrics.h"
#include "rotorlab/optim/minimizer_registry.h"
#include "rotorlab/optim/pigeon_inspired.h"

namespace rotorlab {
namespace {

RunRecord Record(std::uint64_t seed, const std::map<std::string_view, double>& values,
                 bool diverged = false) {
  RunRecord r;
  r.scenario = "s";
  r.controller = "c";
  r.seed = seed;
  r.exit = diverged ? SimExit::kDiverged : SimExit::kCompleted;
  for (const MetricInfo& info : MetricTable()) {
    const auto it = values.find(info.name);
    r.metrics.push_back({info.name, it == values.end() ? std::nullopt : std::optional(it->second)});
  }
  return r;
}

double Value(const std::string& text, const std::vector<double>& terms) {
  return Objective::Parse(text).Evaluate(terms);
}

TEST(Objective, ArithmeticFollowsTheUsualPrecedence) {
  EXPECT_EQ(Value("1 + 2*3 - 4/2", {}), 5.0);
  EXPECT_EQ(Value("(1 + 2)*3", {}), 9.0);
  EXPECT_EQ(Value("-(2)*-3", {}), 6.0);
  EXPECT_EQ(Value("2 - 3 - 4", {}), -5.0);  // left-associative
  EXPECT_EQ(Value("8 / 4 / 2", {}), 1.0);
  EXPECT_EQ(Value("2.5e-1 + .5 + 1E1", {}), 10.75);
  EXPECT_EQ(Value("+3", {}), 3.0);
}

TEST(Objective, TermsAreStatisticsOfMetricsInOrderOfFirstUse) {
  const Objective o = Objective::Parse("mean(ise_pos) + 0.5*cvar(chattering) + ise_pos");
  ASSERT_EQ(o.terms().size(), 2u);  // a bare metric is mean(metric): the same term
  EXPECT_EQ(o.terms()[0].Label(), "mean(ise_pos)");
  EXPECT_EQ(o.terms()[1].Label(), "cvar(chattering_pct)");  // the unit suffix may be left out
  EXPECT_EQ(o.Evaluate(std::vector<double>{2.0, 10.0}), 2.0 + 5.0 + 2.0);
  EXPECT_EQ(o.text(), "mean(ise_pos) + 0.5*cvar(chattering) + ise_pos");

  const Objective all = Objective::Parse(
      "mean(ise_x)+median(ise_x)+sd(ise_x)+min(ise_x)+max(ise_x)+cvar(ise_x)+worst(ise_x)+"
      "best(ise_x) + settling_time + max(control_energy_ref_J)");
  ASSERT_EQ(all.terms().size(), 10u);
  EXPECT_EQ(all.terms()[8].metric, "settling_time_s");
  EXPECT_EQ(all.terms()[9].statistic, SeedStatistic::kMax);
}

TEST(Objective, ErrorsNameTheColumnAndTheReason) {
  struct Case {
    const char* text;
    std::size_t column;
    const char* reason;
  };
  const Case cases[] = {
      {"", 1, "empty objective"},
      {"   ", 1, "empty objective"},
      {"mean(ise_poss)", 6, "unknown metric 'ise_poss'; similar metrics: ise_x, ise_y"},
      {"mean(foo)", 6, "unknown metric 'foo' (the metrics are listed in docs/metrics.md)"},
      {"avg(ise_pos)", 1,
       "unknown function 'avg'; valid functions: mean, median, sd, min, max, "
       "cvar, worst, best"},
      {"mean(ise_pos) +", 16, "unexpected end of expression"},
      {"2*(mean(ise_pos)", 17, "expected ')' to close the '(' at column 3"},
      {"mean(ise_pos", 13, "expected ')' after the metric of mean(...)"},
      {"mean()", 6, "expected a metric name in mean(...), got ')'"},
      {"mean", 1, "'mean' is a function: write mean(METRIC)"},
      {"3x", 2, "unexpected 'x' after the number 3"},
      {"ise_pos ise_x", 9, "unexpected 'ise_x' after a complete expression"},
      {"ise_pos % 2", 9, "unexpected '%' after a complete expression"},
      {"2 * * 3", 5, "expected a number, a metric or a function, got '*'"},
      {"1e999", 1, "'1e999' is not a finite number"},
      {"mean(steady_state_error)", 6,
       "metric 'steady_state_error' is ambiguous: steady_state_error_m, steady_state_error_pct"},
      {"worst(control_energy_ref_J)", 7, "'control_energy_ref_J' is neither better low nor high"},
  };
  for (const Case& c : cases) {
    try {
      Objective::Parse(c.text);
      ADD_FAILURE() << "no error for '" << c.text << "'";
    } catch (const ObjectiveError& e) {
      EXPECT_EQ(e.column(), c.column) << c.text;
      EXPECT_EQ(e.reason().rfind(c.reason, 0), 0u) << c.text << " -> " << e.reason();
      EXPECT_EQ(std::string(e.what()).rfind("column " + std::to_string(c.column) + ": ", 0), 0u);
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
}

TEST(Objective, StatisticsAreThoseOfStatisticsH) {
  const std::vector<double> v = {4.0, 1.0, 3.0, 2.0};
  EXPECT_EQ(ComputeStatistic(SeedStatistic::kMean, "ise_pos", v), 2.5);
  EXPECT_EQ(ComputeStatistic(SeedStatistic::kMedian, "ise_pos", v), 2.5);
  EXPECT_NEAR(ComputeStatistic(SeedStatistic::kSd, "ise_pos", v), std::sqrt(5.0 / 3.0), 1e-15);
  EXPECT_EQ(ComputeStatistic(SeedStatistic::kMin, "ise_pos", v), 1.0);
  EXPECT_EQ(ComputeStatistic(SeedStatistic::kMax, "ise_pos", v), 4.0);
  EXPECT_EQ(ComputeStatistic(SeedStatistic::kWorst, "ise_pos", v), 4.0);  // lower is better
  EXPECT_EQ(ComputeStatistic(SeedStatistic::kBest, "ise_pos", v), 1.0);
  EXPECT_EQ(ComputeStatistic(SeedStatistic::kCvar90, "ise_pos", v), 4.0);  // ceil(0.4) = 1 value
  std::vector<double> twenty;
  for (int i = 1; i <= 20; ++i) twenty.push_back(i);
  EXPECT_EQ(ComputeStatistic(SeedStatistic::kCvar90, "ise_pos", twenty), 19.5);  // worst 2
}

TEST(TuningParam, ParsesKeyAndRange) {
  const TuningParam p = ParseTuningParam("controller.x.lambda=0.2:4");
  EXPECT_EQ(p.key, "controller.x.lambda");
  EXPECT_EQ(p.lower, 0.2);
  EXPECT_EQ(p.upper, 4.0);
  const TuningParam q = ParseTuningParam("disturbances[0].start_s=-1e-3:+2");
  EXPECT_EQ(q.key, "disturbances[0].start_s");
  EXPECT_EQ(q.lower, -1e-3);
  EXPECT_EQ(q.upper, 2.0);
  for (const char* bad : {"controller.x.lambda", "=0:1", "k=1", "k=a:1", "k=0:b", "k=1:1", "k=2:1",
                          "k=0:inf", "k=nan:1", "k=:1", "a b=0:1", "k=0:1:2"}) {
    EXPECT_THROW(ParseTuningParam(bad), std::invalid_argument) << bad;
  }
  const std::vector<TuningParam> params = {p, q};
  const BoxBounds box = TuningBounds(params);
  EXPECT_EQ(box.lower, (std::vector<double>{0.2, -1e-3}));
  EXPECT_EQ(box.upper, (std::vector<double>{4.0, 2.0}));
  // Shortest round trip: parsing the text gives back the same double.
  const std::vector<double> x = {0.1, 1.0 / 3.0};
  const std::vector<std::string> o = CandidateOverrides(params, x);
  EXPECT_EQ(o[0], "controller.x.lambda=0.1");
  EXPECT_EQ(std::stod(o[1].substr(o[1].find('=') + 1)), 1.0 / 3.0);
}

TEST(ScoreRuns, ComputesTheExpressionOverEveryRun) {
  const Objective o = Objective::Parse("mean(ise_pos) + 2*worst(chattering_pct)");
  const std::vector<RunRecord> runs = {Record(1, {{"ise_pos", 1.0}, {"chattering_pct", 3.0}}),
                                       Record(2, {{"ise_pos", 2.0}, {"chattering_pct", 5.0}}),
                                       Record(3, {{"ise_pos", 6.0}, {"chattering_pct", 4.0}})};
  const CandidateScore s = ScoreRuns(o, runs);
  EXPECT_FALSE(s.failed);
  EXPECT_EQ(s.objective, 3.0 + 2.0 * 5.0);
  EXPECT_EQ(s.terms, (std::vector<double>{3.0, 5.0}));
  EXPECT_EQ(s.runs, 3u);
  EXPECT_EQ(s.diverged, 0u);
}

TEST(ScoreRuns, ADivergedRunOrAnUndefinedMetricFailsTheCandidate) {
  const Objective o = Objective::Parse("mean(ise_pos)");
  const CandidateScore diverged = ScoreRuns(
      o, std::vector<RunRecord>{Record(1, {{"ise_pos", 1.0}}), Record(2, {{"ise_pos", 0.1}}, true),
                                Record(3, {{"ise_pos", 1.0}})});
  EXPECT_TRUE(diverged.failed);
  EXPECT_EQ(diverged.failure, "diverged");
  EXPECT_EQ(diverged.diverged, 1u);
  EXPECT_EQ(diverged.objective, kFailurePenalty * (1.0 + 1.0 / 3.0));
  EXPECT_TRUE(diverged.terms.empty());

  const CandidateScore undefined = ScoreRuns(
      o, std::vector<RunRecord>{Record(1, {{"ise_pos", 1.0}}), Record(2, {}), Record(3, {})});
  EXPECT_EQ(undefined.failure, "undefined:ise_pos");
  EXPECT_EQ(undefined.objective, kFailurePenalty * (1.0 + 2.0 / 3.0));
  EXPECT_LT(diverged.objective, undefined.objective);  // fewer failed runs rank better

  const CandidateScore division = ScoreRuns(Objective::Parse("1 / (mean(ise_pos) - 1)"),
                                            std::vector<RunRecord>{Record(1, {{"ise_pos", 1.0}})});
  EXPECT_EQ(division.failure, "not_finite");
  EXPECT_EQ(division.objective, 2.0 * kFailurePenalty);

  EXPECT_EQ(RejectedScore().objective, 2.0 * kFailurePenalty);
  EXPECT_EQ(RejectedScore().failure, "rejected");
}

// A real search on a short run: the tuned "parameter" is the start's x (override initial.x=V),
// which the resolver applies to a 0.6-s hover scenario with sensor noise, so seeds differ.
TuningSetup HoverSetup(int jobs, int& resolved) {
  TuningSetup setup;
  setup.controller = "pd";
  setup.scenarios = {"hover"};
  setup.jobs = jobs;
  setup.resolve = [&resolved](const std::vector<std::string>& overrides) {
    ++resolved;
    ResolvedCandidate out;
    ScenarioParams s;
    s.horizon_s = 0.6;
    s.rates.log_hz = 100.0;
    s.trajectory = HoverParams{};
    for (const std::string& o : overrides) {
      const double v = std::stod(o.substr(o.find('=') + 1));
      if (v > 1.8) {
        out.rejected = "--set: initial.x: too far";
        return out;
      }
      s.initial.position_m.x() = v;
    }
    out.scenarios.push_back(s);
    return out;
  };
  return setup;
}

TEST(Tune, TheSearchIsTheSameOnOneThreadOrThreeAndBeatsItsStart) {
  const Objective objective = Objective::Parse("mean(ise_pos)");
  const std::vector<TuningParam> params = {{"initial.x", -1.0, 2.0}};
  const std::vector<std::uint64_t> seeds = {1, 2};
  const PigeonInspiredOptimizer pio;
  MinimizeOptions options;
  options.budget = 12;
  options.seed = 5;
  options.start = std::vector<double>{-1.0};

  int resolved1 = 0, resolved3 = 0;
  std::size_t batches = 0;
  const TuningResult a = Tune(HoverSetup(1, resolved1), objective, params, seeds, pio, options,
                              [&](const std::vector<TuningEvaluation>&) { ++batches; });
  const TuningResult b = Tune(HoverSetup(3, resolved3), objective, params, seeds, pio, options);
  ASSERT_EQ(a.history.size(), b.history.size());
  EXPECT_EQ(a.history.size(), a.search.evaluations);
  EXPECT_EQ(batches,
            1 + pio.Schedule(12).map_compass_generations + pio.Schedule(12).landmark_sizes.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].x, b.history[i].x) << i;
    EXPECT_EQ(a.history[i].score.objective, b.history[i].score.objective) << i;
    EXPECT_EQ(a.history[i].iteration, a.search.history[i].iteration) << i;
  }
  EXPECT_EQ(resolved1, static_cast<int>(a.history.size()));
  EXPECT_EQ(a.best_overrides, b.best_overrides);
  // The start (1 m from the hover point (1, 0, 1) in x) is evaluation 0; the search does better.
  EXPECT_LT(a.best.objective, a.history.front().score.objective);
  EXPECT_FALSE(a.best.failed);
  EXPECT_EQ(a.best.runs, 2u);
  for (const TuningEvaluation& e : a.history) {
    if (e.x[0] > 1.8) {
      EXPECT_EQ(e.score.failure, "rejected");
    }
  }

  const std::vector<std::uint64_t> holdout = {3, 4, 5};
  const HoldoutComparison c =
      CompareOnHoldout(HoverSetup(2, resolved1), objective, a.best_overrides, holdout);
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{3, 4, 5}));
  EXPECT_EQ(c.before.runs.records.size(), 3u);
  EXPECT_EQ(c.after.runs.records.size(), 3u);
  EXPECT_EQ(c.after.seed_objective.size(), 3u);
  // The resolver's default start x = 0 is the "before"; the tuned x is nearer the hover point.
  EXPECT_LT(c.after.score.objective, c.before.score.objective);
  const std::string csv = io::FormatHoldoutCsv(objective, c);
  EXPECT_EQ(csv.rfind("quantity,before,after,change_pct\nobjective,", 0), 0u);
  EXPECT_NE(csv.find("\nobjective[seed=5],"), std::string::npos);
  const std::string history = io::FormatHistoryCsv(params, objective, a.history);
  EXPECT_EQ(history.rfind("evaluation,iteration,initial.x,objective,best_so_far,failed,failure,"
                          "diverged_runs,mean(ise_pos)\n1,0,-1,",
                          0),
            0u)
      << history.substr(0, 200);
}

TEST(Tune, AStopRequestEndsTheSearchWithTuningInterrupted) {
  std::atomic<bool> stop{true};
  int resolved = 0;
  TuningSetup setup = HoverSetup(1, resolved);
  setup.stop = &stop;
  const std::vector<TuningParam> params = {{"initial.x", -1.0, 1.0}};
  MinimizeOptions options;
  options.budget = 12;
  EXPECT_THROW(Tune(setup, Objective::Parse("ise_pos"), params, std::vector<std::uint64_t>{1},
                    PigeonInspiredOptimizer(), options),
               TuningInterrupted);
}

TEST(TuningDocs, NameEveryMethodAndFunction) {
  std::ifstream in("docs/tuning.md");
  ASSERT_TRUE(in) << "run from the repository root";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  for (const MinimizerInfo& m : MinimizerMethods()) {
    EXPECT_NE(doc.find("`" + std::string(m.name) + "`"), std::string::npos) << m.name;
  }
  for (const std::string_view f : SeedStatisticNames()) {
    EXPECT_NE(doc.find("`" + std::string(f) + "`"), std::string::npos) << f;
  }
  // Options as the table writes them, "`--budget N`".
  for (const char* word :
       {"`--param ", "`--objective ", "`--method ", "`--budget ", "`--optimizer-seed ", "`--seeds ",
        "`--holdout ", "`--controller ", "`--jobs ", "`--set ", "`--out ", "`--overwrite`",
        "`--quiet`", "history.csv", "holdout.csv", "tuned.yaml", "experiment.yaml",
        "convergence.png", "manifest.json"}) {
    EXPECT_NE(doc.find(word), std::string::npos) << word;
  }
}

}  // namespace
}  // namespace rotorlab
