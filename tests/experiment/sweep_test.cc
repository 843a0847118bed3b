// Sweeps (issue 7): --grid parsing and the Cartesian expansion, combining the grid points' plans,
// shard slicing (and its MPI sub-slicing), the checks a merge makes on a set of shards, and the
// statistics per grid point and pooled, on hand-built plans and records.

#include "rotorlab/experiment/sweep.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/core/override_key.h"
#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab {
namespace {

std::vector<GridAxis> Grid(std::vector<std::string> expressions) {
  return ParseGrid(expressions);
}

// The message of the std::invalid_argument `f` throws; "" when it throws none.
template <class F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string GridError(std::vector<std::string> expressions) {
  return ErrorOf([&] { ParseGrid(expressions); });
}

// ------------------------------------------------------------------ grid

TEST(ParseGrid, KeysAndValuesAsGiven) {
  const std::vector<GridAxis> g =
      Grid({"disturbances[0].sigma_mps2=0.2, 0.4,0.8", "estimation.observer.kind=eso,none"});
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].key, "disturbances[0].sigma_mps2");
  EXPECT_EQ(g[0].values, (std::vector<std::string>{"0.2", "0.4", "0.8"}));  // spaces dropped
  EXPECT_EQ(g[1].key, "estimation.observer.kind");
  EXPECT_EQ(g[1].values, (std::vector<std::string>{"eso", "none"}));
  EXPECT_EQ(Grid({"horizon_s=20"})[0].values, std::vector<std::string>{"20"});
  EXPECT_TRUE(Grid({}).empty());
  // '=' in a value belongs to the value (YAML may hold one).
  EXPECT_EQ(Grid({"description=a=b"})[0].values, std::vector<std::string>{"a=b"});
}

TEST(ParseGrid, BadExpressionsAreOneLineNamingTheKey) {
  const std::map<std::string, std::string> cases = {
      {"horizon_s", "'horizon_s': expected dotted.key=v1,v2,..."},
      {"=1,2", "'=1,2': expected dotted.key=v1,v2,..."},
      {"horizon_s=", "horizon_s: no values"},
      {"horizon_s=  ", "horizon_s: no values"},
      {"horizon_s=1,,2", "horizon_s: value 2 of '1,,2' is empty"},
      {"horizon_s=1,", "horizon_s: value 2 of '1,' is empty"},
      {"horizon_s=1,2,1", "horizon_s: value '1' is listed twice"},
      {"seed=1,2", "seed: the seeds come from --seeds"},
      {"a,b=1", "'a,b': a key must not hold"},
      {"initial.p_W=[1,2,3],[4,5,6]", "initial.p_W: value '[1,2,3]' holds ','"},
      {"name=\"x\"", "name: value '\"x\"' must not hold"},
  };
  for (const auto& [expression, expected] : cases) {
    const std::string error = GridError({expression});
    EXPECT_EQ(error.rfind(expected, 0), 0u) << expression << " -> " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(ParseGrid, AKeyOnceAndNoAxisInsideAnother) {
  EXPECT_EQ(GridError({"horizon_s=1,2", "horizon_s=3"}).rfind("horizon_s: given twice", 0), 0u);
  // The two spellings of a list index are one key.
  EXPECT_EQ(GridError({"disturbances.0.start_s=1,2", "disturbances[0].start_s=3"})
                .rfind("disturbances[0].start_s: given twice", 0),
            0u);
  EXPECT_EQ(GridError({"disturbances=[],[{type: wind}]"}).find("holds ','"), std::string::npos)
      << "a comma inside brackets and braces does not split";
  EXPECT_NE(GridError({"disturbances[0]={type: wind}", "disturbances[0].start_s=1"})
                .find("overlaps --grid disturbances[0]"),
            std::string::npos);
  EXPECT_EQ(GridError({"trajectory.radius_m=1,2", "trajectory.radius=3"}), "");  // a prefix only
}

TEST(ParseGrid, RefusesAHugeGrid) {
  const auto values = [](int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += (i ? "," : "") + std::to_string(i);
    return out;
  };
  EXPECT_EQ(GridError({"a=" + values(400), "b=" + values(250)}), "");  // kMaxGridPoints exactly
  EXPECT_EQ(GridError({"a=" + values(400), "b=" + values(251)}),
            "b: the grid would have more than 100000 points");
}

TEST(CanonicalOverrideKey, IndexSpellingsAgree) {
  EXPECT_EQ(CanonicalOverrideKey("disturbances.0.start_s"), "disturbances[0].start_s");
  EXPECT_EQ(CanonicalOverrideKey("disturbances[0].start_s"), "disturbances[0].start_s");
  EXPECT_EQ(CanonicalOverrideKey("a.b.c"), "a.b.c");
  EXPECT_EQ(CanonicalOverrideKey("x[2][1]"), "x[2][1]");
  EXPECT_TRUE(KeysOverlap("controller", "controller.x.k"));
  EXPECT_TRUE(KeysOverlap("disturbances.0", "disturbances[0].mean_mps2"));
  EXPECT_TRUE(KeysOverlap("horizon_s", "horizon_s"));
  EXPECT_FALSE(KeysOverlap("controller.x", "controller.xy"));
  EXPECT_FALSE(KeysOverlap("disturbances[0]", "disturbances[1]"));
}

TEST(GridPoints, CartesianProductFirstAxisSlowest) {
  const std::vector<GridAxis> g = Grid({"a=1,2", "b=x,y,z"});
  ASSERT_EQ(GridPointCount(g), 6u);
  const std::vector<std::vector<std::string>> expected = {{"1", "x"}, {"1", "y"}, {"1", "z"},
                                                          {"2", "x"}, {"2", "y"}, {"2", "z"}};
  for (std::size_t p = 0; p < 6; ++p) EXPECT_EQ(GridPointValues(g, p), expected[p]) << p;
  EXPECT_EQ(GridPointOverrides(g, 4), (std::vector<std::string>{"a=2", "b=y"}));
  EXPECT_EQ(DescribeGridPoint(g, 5), "a=2, b=z");
  EXPECT_THROW(GridPointValues(g, 6), std::out_of_range);
  EXPECT_EQ(GridPointCount({}), 1u);
  EXPECT_TRUE(GridPointValues({}, 0).empty());
  EXPECT_EQ(DescribeGridPoint({}, 0), "the only point");
}

// ------------------------------------------------------------------ combining the points

ExperimentPlan MakePlan(const std::string& hash, const std::vector<std::uint64_t>& seeds = {1, 2},
                        bool paper_mode = false) {
  ExperimentPlan plan;
  plan.name = "unit";
  plan.seeds = seeds;
  plan.baseline = "pid";
  plan.groups = {{"helix", "smc"}, {"helix", "pid"}};
  ExperimentStudy study;
  study.name = "unit";
  study.scenarios = {"helix"};
  study.controllers = {"smc", "pid"};
  study.groups = {0, 1};
  plan.studies = {study};
  plan.config_hash = hash;
  for (const RunGroup& g : plan.groups) {
    for (const std::uint64_t seed : plan.seeds) {
      ScenarioParams params;
      params.paper_mode = paper_mode;
      AddRun(plan, g.scenario, g.controller, params, seed);
    }
  }
  return plan;
}

TEST(CombineGridPoints, RunsArePointMajorAndCarryTheirPoint) {
  const SweepPlan s =
      CombineGridPoints({MakePlan("h0"), MakePlan("h1"), MakePlan("h2")}, Grid({"a=1,2,3"}));
  ASSERT_EQ(s.plan.runs.size(), 12u);
  EXPECT_EQ(s.points(), 3u);
  EXPECT_EQ(s.runs_per_point(), 4u);
  EXPECT_EQ(s.point_hashes, (std::vector<std::string>{"h0", "h1", "h2"}));
  for (std::size_t i = 0; i < s.plan.runs.size(); ++i) {
    const RunSpec& run = s.plan.runs[i];
    EXPECT_EQ(run.index, i);
    EXPECT_EQ(run.grid_point, i / 4);
    EXPECT_EQ(run.controller, (i % 4) < 2 ? "smc" : "pid");
    EXPECT_EQ(run.seed(), i % 2 + 1);
  }
  EXPECT_EQ(s.plan.groups.size(), 2u);
  EXPECT_EQ(s.plan.seeds.size(), 2u);
  EXPECT_EQ(s.plan.baseline, "pid");
  EXPECT_EQ(s.plan.config_hash.size(), 16u);
}

TEST(CombineGridPoints, TheHashCoversTheGridAndEveryPoint) {
  const auto hash = [](std::vector<std::string> hashes, std::vector<std::string> grid) {
    std::vector<ExperimentPlan> plans;
    for (const std::string& h : hashes) plans.push_back(MakePlan(h));
    return CombineGridPoints(std::move(plans), Grid(grid)).plan.config_hash;
  };
  const std::string base = hash({"h0", "h1"}, {"a=1,2"});
  EXPECT_EQ(base, hash({"h0", "h1"}, {"a=1,2"}));
  EXPECT_NE(base, hash({"h0", "hX"}, {"a=1,2"}));  // a point's runs changed
  EXPECT_NE(base, hash({"h0", "h1"}, {"a=1,3"}));  // a grid value
  EXPECT_NE(base, hash({"h0", "h1"}, {"b=1,2"}));  // a grid key
  EXPECT_NE(base, hash({"h0", "h1"}, {"a=2,1"}));  // the order of the points
  EXPECT_NE(CombineGridPoints({MakePlan("h0")}, {}).plan.config_hash, "h0");  // a sweep, not a run
}

TEST(CombineGridPoints, RefusesPlansThatDoNotLineUp) {
  EXPECT_THROW(CombineGridPoints({MakePlan("h0")}, Grid({"a=1,2"})), std::invalid_argument);
  EXPECT_THROW(CombineGridPoints({MakePlan("h0"), MakePlan("h1", {1, 2, 3})}, Grid({"a=1,2"})),
               std::invalid_argument);
  ExperimentPlan other = MakePlan("h1");
  other.groups[1].controller = "lqr";
  EXPECT_THROW(CombineGridPoints({MakePlan("h0"), other}, Grid({"a=1,2"})), std::invalid_argument);
}

// ------------------------------------------------------------------ shards

TEST(ParseShard, OneBasedIOfN) {
  EXPECT_EQ(ParseShard("1/1"), (Shard{1, 1}));
  EXPECT_EQ(ParseShard("3/8"), (Shard{3, 8}));
  EXPECT_EQ(ParseShard("8/8"), (Shard{8, 8}));
  for (const char* bad : {"0/2", "3/2", "1/0", "2", "", "/", "1/", "/2", "a/b", "1/2/3", "-1/2",
                          "+1/2", " 1/2", "1.0/2", "99999999999999999999999/2"}) {
    EXPECT_THROW(ParseShard(bad), std::invalid_argument) << bad;
  }
  EXPECT_NE(ErrorOf([] { ParseShard("0/2"); }).find("I must be in [1, 2]"), std::string::npos);
}

TEST(Shards, SlicesAreDisjointCompleteAndRoundRobin) {
  constexpr std::size_t kRuns = 23;
  for (std::size_t n = 1; n <= 5; ++n) {
    std::vector<int> owners(kRuns, 0);
    for (std::size_t i = 1; i <= n; ++i) {
      const std::vector<bool> skip = SliceSkipMask(kRuns, Shard{i, n});
      for (std::size_t r = 0; r < kRuns; ++r) {
        EXPECT_EQ(!skip[r], InShard(r, Shard{i, n}));
        EXPECT_EQ(InShard(r, Shard{i, n}), r % n == i - 1);
        owners[r] += skip[r] ? 0 : 1;
      }
    }
    for (std::size_t r = 0; r < kRuns; ++r) EXPECT_EQ(owners[r], 1) << "run " << r << ", N " << n;
  }
}

TEST(Shards, RanksSplitTheirShardByPosition) {
  constexpr std::size_t kRuns = 30;
  const Shard shard{2, 3};  // runs 1, 4, 7, ..., 28
  std::vector<int> owners(kRuns, 0);
  for (int rank = 0; rank < 4; ++rank) {
    const std::vector<bool> skip = SliceSkipMask(kRuns, shard, rank, 4);
    std::size_t mine = 0;
    for (std::size_t r = 0; r < kRuns; ++r) {
      if (skip[r]) continue;
      ++owners[r];
      ++mine;
      EXPECT_TRUE(InShard(r, shard));
      EXPECT_EQ(((r - 1) / 3) % 4, static_cast<std::size_t>(rank)) << r;
    }
    EXPECT_GE(mine, 2u);  // 10 shard runs over 4 ranks: 3, 3, 2, 2
  }
  for (std::size_t r = 0; r < kRuns; ++r) EXPECT_EQ(owners[r], InShard(r, shard) ? 1 : 0) << r;
  EXPECT_THROW(SliceSkipMask(kRuns, shard, 4, 4), std::invalid_argument);
  EXPECT_THROW(SliceSkipMask(kRuns, shard, 0, 0), std::invalid_argument);
}

std::string ShardSetError(std::vector<ShardInfo> shards) {
  return ErrorOf([&] { CheckShardSet(shards); });
}

TEST(CheckShardSet, CompleteDisjointAndFromOneSweep) {
  EXPECT_EQ(ShardSetError({{"b", "h", {2, 2}}, {"a", "h", {1, 2}}}), "");  // any order
  EXPECT_EQ(ShardSetError({{"a", "h", {1, 1}}}), "");
  EXPECT_EQ(ShardSetError({{"a", "h", {1, 2}}, {"b", "g", {2, 2}}}),
            "b: config hash g differs from h in a; the shards come from different sweeps");
  EXPECT_EQ(ShardSetError({{"a", "h", {1, 2}}, {"b", "h", {2, 3}}})
                .rfind("b: shard 2/3, but a is "
                       "shard 1/2",
                       0),
            0u);
  EXPECT_EQ(ShardSetError({{"a", "h", {1, 2}}, {"b", "h", {1, 2}}}),
            "b: shard 1/2 is given twice (also a)");
  EXPECT_EQ(ShardSetError({{"a", "h", {1, 4}}, {"c", "h", {3, 4}}})
                .rfind("shards 2, 4 of 4 are "
                       "missing",
                       0),
            0u);
  EXPECT_EQ(ShardSetError({{"a", "h", {2, 2}}}).rfind("shard 1 of 2 is missing", 0), 0u);
  EXPECT_NE(ShardSetError({}), "");
}

// ------------------------------------------------------------------ statistics

RunRecord MakeRecord(const SweepPlan& s, std::size_t index, double ise, bool diverged = false) {
  const RunSpec& run = s.plan.runs[index];
  RunRecord r;
  r.index = index;
  r.scenario = run.scenario;
  r.controller = run.controller;
  r.seed = run.seed();
  r.exit = diverged ? SimExit::kDiverged : SimExit::kCompleted;
  for (const MetricInfo& info : MetricTable()) {
    r.metrics.push_back(
        {info.name, info.name == "ise_pos" ? std::optional<double>(ise) : std::nullopt});
  }
  return r;
}

const MetricSummary& IsePos(const ExperimentSummary& summary, std::string_view controller) {
  const GroupSummary* g = FindGroup(summary, "helix", controller);
  if (g == nullptr) throw std::logic_error("no group");
  return *FindMetricSummary(*g, "ise_pos");
}

TEST(SummarizeSweep, PerPointStatisticsAndPooledPairs) {
  const SweepPlan s = CombineGridPoints({MakePlan("h0"), MakePlan("h1")}, Grid({"a=1,2"}));
  // Run i's ise_pos is i; runs 0-3 are point 0 (smc seeds 1, 2; pid seeds 1, 2), 4-7 point 1.
  std::vector<RunRecord> records;
  for (std::size_t i = 0; i < 8; ++i) records.push_back(MakeRecord(s, i, static_cast<double>(i)));
  const SweepSummary summary = SummarizeSweep(s, records);
  ASSERT_EQ(summary.points.size(), 2u);
  EXPECT_EQ(summary.points[0].runs_planned, 4u);
  EXPECT_EQ(summary.points[1].runs_done, 4u);
  EXPECT_DOUBLE_EQ(IsePos(summary.points[0], "smc").stats->mean, 0.5);
  EXPECT_DOUBLE_EQ(IsePos(summary.points[1], "smc").stats->mean, 4.5);
  EXPECT_DOUBLE_EQ(IsePos(summary.points[1], "pid").stats->mean, 6.5);
  // smc - pid on the same point and seed is -2 everywhere; smc is better on every pair.
  EXPECT_DOUBLE_EQ(IsePos(summary.points[0], "smc").vs_baseline->mean_diff, -2.0);
  EXPECT_DOUBLE_EQ(IsePos(summary.points[0], "smc").vs_baseline->win_rate, 1.0);

  EXPECT_EQ(summary.pooled.runs_planned, 8u);
  EXPECT_EQ(summary.pooled.runs_done, 8u);
  const MetricSummary& pooled = IsePos(summary.pooled, "smc");
  EXPECT_EQ(pooled.stats->n, 4u);
  EXPECT_DOUBLE_EQ(pooled.stats->mean, (0.0 + 1.0 + 4.0 + 5.0) / 4.0);
  ASSERT_TRUE(pooled.vs_baseline);
  EXPECT_EQ(pooled.vs_baseline->n, 4u);  // pairs on (point, seed), not on seed alone
  EXPECT_DOUBLE_EQ(pooled.vs_baseline->mean_diff, -2.0);
  EXPECT_DOUBLE_EQ(pooled.vs_baseline->sd_diff, 0.0);
}

TEST(SummarizeSweep, SubsetsAndStrangers) {
  const SweepPlan s = CombineGridPoints({MakePlan("h0"), MakePlan("h1")}, Grid({"a=1,2"}));
  const SweepSummary partial = SummarizeSweep(s, {MakeRecord(s, 5, 1.0), MakeRecord(s, 6, 2.0)});
  EXPECT_EQ(partial.points[0].runs_done, 0u);
  EXPECT_EQ(partial.points[1].runs_done, 2u);
  EXPECT_EQ(partial.pooled.runs_done, 2u);

  RunRecord wrong = MakeRecord(s, 1, 1.0);
  wrong.controller = "pid";  // run 1 is smc's
  EXPECT_THROW(SummarizeSweep(s, {wrong}), std::invalid_argument);
  RunRecord past = MakeRecord(s, 1, 1.0);
  past.index = 8;
  EXPECT_THROW(SummarizeSweep(s, {past}), std::invalid_argument);
  EXPECT_THROW(SummarizeSweep(s, {MakeRecord(s, 2, 1.0), MakeRecord(s, 2, 1.0)}),
               std::invalid_argument);
}

}  // namespace
}  // namespace rotorlab
