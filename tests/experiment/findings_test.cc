// The findings of a study (experiment/findings.h): every pair on the headline metrics with its
// paired 95 % interval and verdict, the honest special cases (one seed, identical runs, a constant
// difference), a factorial design's main effects and the Shapley split of its gain, and the
// dedicated timing pass (experiment/timing.h), structurally.

#include "rotorlab/experiment/findings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rotorlab/experiment/statistics.h"
#include "rotorlab/experiment/timing.h"
#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab {
namespace {

std::size_t Row(std::string_view name) {
  const auto table = MetricTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].name == name) return i;
  }
  ADD_FAILURE() << name;
  return 0;
}

// One scenario, the given controllers and seeds; values[controller][metric] = per-seed values.
struct Fixture {
  ExperimentPlan plan;
  std::map<std::string, std::map<std::string, std::vector<std::optional<double>>>> values;
  std::vector<std::vector<std::vector<std::optional<double>>>> table;  // [group][row][seed]

  Fixture(std::vector<std::string> controllers, std::size_t seeds, bool step = false) {
    plan.name = "unit";
    for (std::size_t s = 1; s <= seeds; ++s) plan.seeds.push_back(s);
    ExperimentStudy study;
    study.name = "study";
    study.scenarios = {"s"};
    study.controllers = controllers;
    for (const std::string& c : controllers) {
      study.groups.push_back(plan.groups.size());
      plan.groups.push_back({"s", c});
      for (std::size_t s = 1; s <= seeds; ++s) {
        ScenarioParams params;
        if (step) params.trajectory = HoverParams{};
        AddRun(plan, "s", c, params, s);
      }
    }
    plan.studies = {study};
  }

  void Set(const std::string& controller, std::string_view metric,
           std::vector<std::optional<double>> v) {
    values[controller][std::string(metric)] = std::move(v);
  }

  std::vector<Finding> Compute() {
    const std::size_t rows = MetricTable().size();
    table.assign(plan.groups.size(),
                 std::vector<std::vector<std::optional<double>>>(
                     rows, std::vector<std::optional<double>>(plan.seeds.size())));
    for (std::size_t g = 0; g < plan.groups.size(); ++g) {
      for (const auto& [metric, v] : values[plan.groups[g].controller]) {
        table[g][Row(metric)] = v;
      }
    }
    return ComputeFindings(plan, [&](std::size_t g, std::size_t row) {
      return std::span<const std::optional<double>>(table[g][row]);
    });
  }
};

const Finding* Find(const std::vector<Finding>& f, FindingKind kind, std::string_view metric,
                    std::string_view a, std::string_view b, std::string_view factor = "") {
  for (const Finding& x : f) {
    if (x.kind == kind && x.metric == metric && x.a == a && x.b == b &&
        (factor.empty() || x.factor == factor)) {
      return &x;
    }
  }
  return nullptr;
}

TEST(Findings, EveryPairOnTheHeadlineMetricsWithThePairedInterval) {
  Fixture fx({"x", "y", "z"}, 4);
  const std::vector<std::optional<double>> x = {0.10, 0.12, 0.11, 0.13};
  const std::vector<std::optional<double>> y = {0.30, 0.29, 0.33, 0.31};
  const std::vector<std::optional<double>> z = {0.101, 0.119, 0.112, 0.129};
  fx.Set("x", "steady_state_error_m", x);
  fx.Set("y", "steady_state_error_m", y);
  fx.Set("z", "steady_state_error_m", z);
  const std::vector<Finding> f = fx.Compute();
  // Three pairs of one metric; nothing for the metrics no run defines.
  ASSERT_EQ(f.size(), 3u);
  const Finding* xy = Find(f, FindingKind::kPair, "steady_state_error_m", "x", "y");
  ASSERT_NE(xy, nullptr);
  const auto p = ComparePaired(x, y);
  EXPECT_EQ(xy->n, 4u);
  EXPECT_DOUBLE_EQ(xy->mean_diff, p->mean_diff);
  EXPECT_DOUBLE_EQ(*xy->ci95_low, *p->ci95_low);
  EXPECT_DOUBLE_EQ(*xy->ci95_high, *p->ci95_high);
  EXPECT_LT(*xy->ci95_high, 0.0);
  EXPECT_EQ(xy->verdict, Verdict::kABetter);  // lower is better, a − b < 0
  EXPECT_EQ(xy->wins_a, 4u);
  EXPECT_DOUBLE_EQ(xy->win_rate, 1.0);
  EXPECT_NEAR(xy->mean_a, 0.115, 1e-12);
  const Finding* yz = Find(f, FindingKind::kPair, "steady_state_error_m", "y", "z");
  ASSERT_NE(yz, nullptr);
  EXPECT_EQ(yz->verdict, Verdict::kBBetter);
  // x and z differ by a few mm either way: the interval includes 0, no claim.
  const Finding* xz = Find(f, FindingKind::kPair, "steady_state_error_m", "x", "z");
  ASSERT_NE(xz, nullptr);
  EXPECT_LT(*xz->ci95_low, 0.0);
  EXPECT_GT(*xz->ci95_high, 0.0);
  EXPECT_EQ(xz->verdict, Verdict::kNoDifference);
  EXPECT_FALSE(xz->identical);
}

TEST(Findings, OneSeedIdenticalRunsAndAConstantDifferenceAreSaidAsTheyAre) {
  Fixture fx({"a", "b"}, 3);
  fx.Set("a", "chattering_tracking_pct", {1.0, std::nullopt, std::nullopt});
  fx.Set("b", "chattering_tracking_pct", {3.0, 2.0, std::nullopt});
  fx.Set("a", "deviated_time_s", {0.0, 0.0, 0.0});
  fx.Set("b", "deviated_time_s", {0.0, 0.0, 0.0});
  fx.Set("a", "rmse_pos_tracking_m", {0.5, 0.6, 0.7});
  fx.Set("b", "rmse_pos_tracking_m", {0.4, 0.5, 0.6});
  const std::vector<Finding> f = fx.Compute();
  const Finding* one = Find(f, FindingKind::kPair, "chattering_tracking_pct", "a", "b");
  ASSERT_NE(one, nullptr);
  EXPECT_EQ(one->n, 1u);
  EXPECT_FALSE(one->ci95_low);
  EXPECT_EQ(one->verdict, Verdict::kNoDifference);  // one seed cannot show a difference
  const Finding* same = Find(f, FindingKind::kPair, "deviated_time_s", "a", "b");
  ASSERT_NE(same, nullptr);
  EXPECT_TRUE(same->identical);
  EXPECT_EQ(same->mean_diff, 0.0);
  EXPECT_EQ(*same->ci95_low, 0.0);
  EXPECT_EQ(*same->ci95_high, 0.0);
  EXPECT_EQ(same->verdict, Verdict::kNoDifference);
  EXPECT_EQ(same->ties, 3u);
  const Finding* shift = Find(f, FindingKind::kPair, "rmse_pos_tracking_m", "a", "b");
  ASSERT_NE(shift, nullptr);
  EXPECT_TRUE(shift->constant);
  EXPECT_FALSE(shift->identical);
  EXPECT_EQ(shift->sd_diff, 0.0);
  EXPECT_DOUBLE_EQ(*shift->ci95_low, shift->mean_diff);
  EXPECT_EQ(shift->verdict, Verdict::kBBetter);
}

TEST(Findings, SettlingAndOvershootOnlyOnAStepScenario) {
  for (const bool step : {false, true}) {
    Fixture fx({"a", "b"}, 2, step);
    fx.Set("a", "overshoot_pct", {1.0, 2.0});
    fx.Set("b", "overshoot_pct", {3.0, 4.5});
    fx.Set("a", "settling_time_s", {2.0, 2.1});
    fx.Set("b", "settling_time_s", {3.0, 3.3});
    const std::vector<Finding> f = fx.Compute();
    EXPECT_EQ(f.size(), step ? 2u : 0u) << step;
  }
}

// A 2 x 2 design with an interaction: y = 10 - 3 [law] - 5 [observer] - 1 [both], plus a seed
// effect that pairing removes.
TEST(Findings, MainEffectsAndAShapleySplitThatAddsUpToTheGain) {
  Fixture fx({"ref", "law", "obs", "both"}, 3);
  FactorialDesign d;
  d.factors = {{"reaching_law", {"sign", "fuzzy"}}, {"observer", {"none", "LESO"}}};
  d.cells = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  d.gain_from = "ref";
  d.gain_to = "both";
  fx.plan.studies[0].design = d;
  const std::vector<double> seed = {0.0, 0.7, -0.4};
  const auto cell = [&](double v, double jitter) {
    std::vector<std::optional<double>> out;
    for (std::size_t s = 0; s < seed.size(); ++s) out.push_back(v + seed[s] + jitter * s);
    return out;
  };
  fx.Set("ref", "steady_state_error_m", cell(10.0, 0.0));
  fx.Set("law", "steady_state_error_m", cell(7.0, 0.01));
  fx.Set("obs", "steady_state_error_m", cell(5.0, -0.02));
  fx.Set("both", "steady_state_error_m", cell(1.0, 0.03));
  const std::vector<Finding> f = fx.Compute();

  // Main effect of the law: ((7 - 10) + (1 - 5)) / 2 = -3.5 on average.
  const Finding* law =
      Find(f, FindingKind::kMainEffect, "steady_state_error_m", "fuzzy", "sign", "reaching_law");
  ASSERT_NE(law, nullptr);
  EXPECT_NEAR(law->mean_diff, -3.5, 0.05);
  EXPECT_EQ(law->verdict, Verdict::kABetter);
  const Finding* obs =
      Find(f, FindingKind::kMainEffect, "steady_state_error_m", "LESO", "none", "observer");
  ASSERT_NE(obs, nullptr);
  EXPECT_NEAR(obs->mean_diff, -5.5, 0.05);

  const Finding* gain = Find(f, FindingKind::kGain, "steady_state_error_m", "both", "ref");
  ASSERT_NE(gain, nullptr);
  EXPECT_NEAR(gain->mean_diff, -9.0, 0.05);
  const Finding* s_law =
      Find(f, FindingKind::kAttribution, "steady_state_error_m", "fuzzy", "sign", "reaching_law");
  const Finding* s_obs =
      Find(f, FindingKind::kAttribution, "steady_state_error_m", "LESO", "none", "observer");
  ASSERT_NE(s_law, nullptr);
  ASSERT_NE(s_obs, nullptr);
  // Shapley: each factor's effect averaged over both orders; exactly the gain together.
  EXPECT_NEAR(s_law->mean_diff, 0.5 * ((7.0 - 10.0) + (1.0 - 5.0)), 0.05);
  EXPECT_NEAR(s_obs->mean_diff, 0.5 * ((5.0 - 10.0) + (1.0 - 7.0)), 0.05);
  EXPECT_NEAR(s_law->mean_diff + s_obs->mean_diff, gain->mean_diff, 1e-12);
  EXPECT_NEAR(*s_law->share_pct + *s_obs->share_pct, 100.0, 1e-9);
  const Finding* inter = Find(f, FindingKind::kInteraction, "steady_state_error_m", "both", "ref");
  ASSERT_NE(inter, nullptr);
  EXPECT_NEAR(inter->mean_diff, 1.0 - 7.0 - 5.0 + 10.0, 0.1);
}

TEST(Findings, ThreeLevelFactorGivesEveryLevelPair) {
  Fixture fx({"s0", "f0", "d0", "s1", "f1", "d1"}, 2);
  FactorialDesign d;
  d.factors = {{"law", {"sign", "7x7", "single"}}, {"observer", {"none", "LESO"}}};
  d.cells = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {1, 1}, {2, 1}};
  d.gain_from = "s0";
  d.gain_to = "d1";
  fx.plan.studies[0].design = d;
  const std::map<std::string, double> y = {{"s0", 9}, {"f0", 8}, {"d0", 8},
                                           {"s1", 4}, {"f1", 2}, {"d1", 2}};
  for (const auto& [c, v] : y) fx.Set(c, "chattering_tracking_pct", {v, v + 0.5});
  const std::vector<Finding> f = fx.Compute();
  std::size_t mains = 0;
  for (const Finding& x : f) mains += x.kind == FindingKind::kMainEffect ? 1 : 0;
  EXPECT_EQ(mains, 3u + 1u);  // law: 3 level pairs; observer: 1
  const Finding* fd =
      Find(f, FindingKind::kMainEffect, "chattering_tracking_pct", "single", "7x7", "law");
  ASSERT_NE(fd, nullptr);
  EXPECT_TRUE(fd->identical);  // 8 = 8 and 2 = 2 on both seeds
  const Finding* s_law =
      Find(f, FindingKind::kAttribution, "chattering_tracking_pct", "single", "sign", "law");
  const Finding* s_obs =
      Find(f, FindingKind::kAttribution, "chattering_tracking_pct", "LESO", "none", "observer");
  ASSERT_NE(s_law, nullptr);
  ASSERT_NE(s_obs, nullptr);
  EXPECT_DOUBLE_EQ(s_law->mean_diff, 0.5 * ((8 - 9) + (2 - 4)));
  EXPECT_DOUBLE_EQ(s_obs->mean_diff, 0.5 * ((4 - 9) + (2 - 8)));
}

TEST(Findings, ControllersWithoutAGroupOnTheScenarioAreSkipped) {
  Fixture fx({"a", "b"}, 2);
  fx.plan.groups.pop_back();
  fx.plan.runs.resize(2);
  fx.Set("a", "steady_state_error_m", {0.1, 0.2});
  EXPECT_TRUE(fx.Compute().empty());
}

TEST(ReplayTiming, MedianAtMostP99AndEveryFieldSet) {
  ScenarioParams s;  // the default: helix, PD controller
  ReplayTimingOptions o;
  o.record_s = 0.5;
  o.repetitions = 3;
  o.warmup_calls = 10;
  const ReplayTiming t = MeasureControllerReplay(s, o);
  EXPECT_EQ(t.repetitions, 3);
  EXPECT_GT(t.calls_per_repetition, 200u);  // 0.5 s of 500-Hz inner ticks, less the warm-up
  EXPECT_LE(t.calls_per_repetition, 250u);
  EXPECT_LE(t.median_us, t.p99_us);
  EXPECT_LE(t.repetition_median_min_us, t.repetition_median_max_us);
  EXPECT_GE(t.median_us, 0.0);
  EXPECT_GE(t.timer_overhead_us, 0.0);
  EXPECT_TRUE(std::isfinite(t.mean_us));
  o.repetitions = 0;
  EXPECT_THROW(MeasureControllerReplay(s, o), std::invalid_argument);
}

// Several groups in interleaved rounds: one result per scenario, in order, each with its own
// calls (a 100-Hz inner loop gives a fifth of the calls), every field set as for one group.
TEST(ReplayTiming, SeveralGroupsInRoundsOneResultEach) {
  ScenarioParams pd;
  ScenarioParams slow;  // the same PD with its inner loop at 100 Hz
  slow.rates.inner_hz = 100.0;
  ReplayTimingOptions o;
  o.record_s = 0.5;
  o.repetitions = 2;
  o.warmup_calls = 10;
  const std::vector<ReplayTiming> t = MeasureControllerReplays({&pd, &slow, &pd}, o);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].calls_per_repetition, t[2].calls_per_repetition);
  EXPECT_GT(t[0].calls_per_repetition, 200u);
  EXPECT_GT(t[1].calls_per_repetition, 30u);
  EXPECT_LE(t[1].calls_per_repetition, 41u);  // 0.5 s at 100 Hz, less the warm-up
  for (const ReplayTiming& r : t) {
    EXPECT_EQ(r.repetitions, 2);
    EXPECT_LE(r.median_us, r.p99_us);
    EXPECT_LE(r.repetition_median_min_us, r.repetition_median_max_us);
  }
  // Too few calls for the warm-up: nothing timed, no division by zero.
  o.warmup_calls = 100000;
  const std::vector<ReplayTiming> none = MeasureControllerReplays({&pd}, o);
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].calls_per_repetition, 0u);
  EXPECT_EQ(none[0].median_us, 0.0);
  EXPECT_TRUE(MeasureControllerReplays({}, o).empty());
}

}  // namespace
}  // namespace rotorlab
