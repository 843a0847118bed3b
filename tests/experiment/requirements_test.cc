// The Table 2 verdicts (experiment/requirements.h) on hand-built groups: each rule's pass and fail
// side, what a diverged run does to "every run" and "mean" rules, and the not-applicable cases.
#include "rotorlab/experiment/requirements.h"

#include <gtest/gtest.h>

#include <string>

namespace rotorlab {
namespace {

const Requirement& Find(std::string_view metric) {
  for (const Requirement& r : Table2Requirements()) {
    if (r.metric == metric) return r;
  }
  ADD_FAILURE() << "no requirement on " << metric;
  return Table2Requirements().front();
}

// A group of `runs` runs, `failures` of them diverged, whose `metric` has the given mean and max
// over `n` runs and is undefined in `undefined` of them.
GroupSummary Group(std::string_view metric, double mean, double max, std::size_t runs = 5,
                   std::size_t failures = 0, std::size_t undefined = 0) {
  GroupSummary g;
  g.scenario = "s";
  g.controller = "c";
  g.runs = runs;
  g.failures = failures;
  MetricSummary m;
  m.metric = metric;
  SampleStats s;
  s.n = runs - failures - undefined;
  s.mean = mean;
  s.max = max;
  s.min = 0.0;
  m.stats = s;
  m.undefined = undefined;
  g.metrics.push_back(m);
  return g;
}

TEST(Table2RequirementsTest, ListsTheNineRowsInTheOrderSummaryMdPrints) {
  const auto rows = Table2Requirements();
  ASSERT_EQ(rows.size(), 9u);
  EXPECT_EQ(rows.front().requirement, "Stable");
  EXPECT_EQ(rows.front().rule, RequirementRule::kNoFailure);
  EXPECT_EQ(rows.back().metric, "control_energy_excess_tracking_pct");
}

TEST(Table2RequirementsTest, StableFailsOnAnyDivergedRun) {
  const Requirement& stable = Table2Requirements().front();
  GroupSummary g = Group("steady_state_error_m", 0.01, 0.02);
  EXPECT_EQ(Judge(stable, &g), RequirementVerdict::kPass);
  g.failures = 1;
  EXPECT_EQ(Judge(stable, &g), RequirementVerdict::kFail);
}

TEST(Table2RequirementsTest, MeanRuleComparesTheMeanWithTheLimit) {
  const Requirement& sse = Find("steady_state_error_m");
  const GroupSummary below = Group("steady_state_error_m", 0.09, 0.5);
  const GroupSummary at = Group("steady_state_error_m", 0.1, 0.1);
  EXPECT_EQ(Judge(sse, &below), RequirementVerdict::kPass);
  EXPECT_EQ(Judge(sse, &at), RequirementVerdict::kFail);  // strictly below
  // A diverged run is left out of a mean: the others still decide.
  const GroupSummary diverged = Group("steady_state_error_m", 0.05, 0.06, 5, 1);
  EXPECT_EQ(Judge(sse, &diverged), RequirementVerdict::kPass);
}

TEST(Table2RequirementsTest, EveryRunRulesUseTheWorstRunAndFailOnADivergedOne) {
  const Requirement& overshoot = Find("overshoot_pct");
  const GroupSummary ok = Group("overshoot_pct", 2.0, 9.9);
  const GroupSummary one_bad = Group("overshoot_pct", 2.0, 10.5);
  const GroupSummary diverged = Group("overshoot_pct", 2.0, 3.0, 5, 1);
  EXPECT_EQ(Judge(overshoot, &ok), RequirementVerdict::kPass);
  EXPECT_EQ(Judge(overshoot, &one_bad), RequirementVerdict::kFail);
  EXPECT_EQ(Judge(overshoot, &diverged), RequirementVerdict::kFail);

  const Requirement& deviation = Find("deviation_count");
  const GroupSummary none = Group("deviation_count", 0.0, 0.0);
  const GroupSummary some = Group("deviation_count", 0.2, 1.0);
  EXPECT_EQ(Judge(deviation, &none), RequirementVerdict::kPass);
  EXPECT_EQ(Judge(deviation, &some), RequirementVerdict::kFail);
}

TEST(Table2RequirementsTest, SettlingMustBeDefinedInEveryRun) {
  const Requirement& settling = Find("settling_time_s");
  const GroupSummary all = Group("settling_time_s", 3.0, 4.0);
  const GroupSummary one_undefined = Group("settling_time_s", 3.0, 4.0, 5, 0, 1);
  EXPECT_EQ(Judge(settling, &all), RequirementVerdict::kPass);
  EXPECT_EQ(Judge(settling, &one_undefined), RequirementVerdict::kFail);
  // An "every run where defined" rule ignores the undefined run.
  const Requirement& delay = Find("pe_delay_s");
  const GroupSummary delay_partly = Group("pe_delay_s", 0.02, 0.05, 5, 0, 2);
  EXPECT_EQ(Judge(delay, &delay_partly), RequirementVerdict::kPass);
}

TEST(Table2RequirementsTest, NotApplicableWithoutRunsOrValues) {
  const Requirement& sse = Find("steady_state_error_m");
  EXPECT_EQ(Judge(sse, nullptr), RequirementVerdict::kNotApplicable);
  GroupSummary empty = Group("steady_state_error_m", 0.0, 0.0, 0);
  EXPECT_EQ(Judge(sse, &empty), RequirementVerdict::kNotApplicable);
  GroupSummary undefined_everywhere = Group("steady_state_error_m", 0.0, 0.0);
  undefined_everywhere.metrics.front().stats.reset();
  EXPECT_EQ(Judge(sse, &undefined_everywhere), RequirementVerdict::kNotApplicable);
  GroupSummary other_metric = Group("rmse_pos_m", 0.0, 0.0);
  EXPECT_EQ(Judge(sse, &other_metric), RequirementVerdict::kNotApplicable);
  EXPECT_EQ(VerdictText(RequirementVerdict::kNotApplicable), "n/a");
  EXPECT_EQ(VerdictText(RequirementVerdict::kPass), "PASS");
  EXPECT_EQ(VerdictText(RequirementVerdict::kFail), "FAIL");
}

}  // namespace
}  // namespace rotorlab
