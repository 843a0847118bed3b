// Experiment files -> ExperimentPlan (docs/experiment-format.md): expansion into groups and runs,
// the override order, label rules, every error, the config hash, the built-in `reproduce`, and the
// format doc naming every key.

#include "rotorlab/config/experiment_reader.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "rotorlab/config/builtin.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"

namespace rotorlab {
namespace {

ExperimentPlan Parse(const std::string& text, const ExperimentLoadOptions& options = {}) {
  return ParseExperiment(text, "exp.yaml", ".", options);
}

// What() of the ConfigError `f` throws, or "" when it does not throw.
template <class F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string ParseError(const std::string& text, const ExperimentLoadOptions& options = {}) {
  return ErrorOf([&] { Parse(text, options); });
}

// The scenario the CLI would build: built-in `name` with these overrides.
std::string ResolvedText(std::string_view name, const std::vector<std::string>& overrides) {
  return DumpScenarioYaml(ParseScenario(FindBuiltinScenario(name)->yaml, name, overrides));
}

// A scratch folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            fmt::format("rotorlab_experiment_{}_{}", info->name(), ::getpid());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  void Write(const std::string& name, const std::string& text) const {
    std::filesystem::create_directories((path_ / name).parent_path());
    std::ofstream(path_ / name, std::ios::binary) << text;
  }

 private:
  std::filesystem::path path_;
};

std::string BuiltinScenarioText(std::string_view name) {
  return std::string(FindBuiltinScenario(name)->yaml);
}

// ---------------------------------------------------------------- expansion

TEST(ExperimentReader, MinimalExperimentIsOneStudyOneRun) {
  const ExperimentPlan plan = Parse(
      "name: tiny\n"
      "scenarios: [s1-paper]\n"
      "controllers: [smc]\n");
  EXPECT_EQ(plan.name, "tiny");
  EXPECT_EQ(plan.description, "");
  EXPECT_EQ(plan.seeds, std::vector<std::uint64_t>{1});
  EXPECT_FALSE(plan.baseline.has_value());
  ASSERT_EQ(plan.studies.size(), 1u);
  EXPECT_EQ(plan.studies[0].name, "tiny");
  EXPECT_EQ(plan.studies[0].title, "tiny");
  EXPECT_EQ(plan.studies[0].groups, std::vector<std::size_t>{0});
  ASSERT_EQ(plan.groups.size(), 1u);
  EXPECT_EQ(plan.groups[0].scenario, "s1-paper");
  EXPECT_EQ(plan.groups[0].controller, "smc");
  ASSERT_EQ(plan.runs.size(), 1u);
  EXPECT_EQ(plan.runs[0].index, 0u);
  EXPECT_EQ(plan.runs[0].seed(), 1u);
  EXPECT_EQ(plan.runs[0].params.name, "s1-paper");
  EXPECT_EQ(ControllerName(plan.runs[0].params.controller), "smc");
}

TEST(ExperimentReader, RunsAreGroupMajorThenSeedInFileOrder) {
  const ExperimentPlan plan = Parse(
      "name: order\n"
      "description: \"two by two\"\n"
      "seeds: [3, 1, 2]\n"
      "scenarios: [s7-step, s1-paper]\n"
      "controllers: [fsmc, smc]\n");
  EXPECT_EQ(plan.studies[0].title, "two by two");
  EXPECT_EQ(plan.seeds, (std::vector<std::uint64_t>{3, 1, 2}));
  ASSERT_EQ(plan.groups.size(), 4u);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"s7-step", "fsmc"}, {"s7-step", "smc"}, {"s1-paper", "fsmc"}, {"s1-paper", "smc"}};
  for (std::size_t g = 0; g < 4; ++g) {
    EXPECT_EQ(plan.groups[g].scenario, expected[g].first) << g;
    EXPECT_EQ(plan.groups[g].controller, expected[g].second) << g;
  }
  EXPECT_EQ(plan.studies[0].groups, (std::vector<std::size_t>{0, 1, 2, 3}));
  ASSERT_EQ(plan.runs.size(), 12u);
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const RunSpec& run = plan.runs[i];
    EXPECT_EQ(run.index, i);
    EXPECT_EQ(run.scenario, expected[i / 3].first) << i;
    EXPECT_EQ(run.controller, expected[i / 3].second) << i;
    EXPECT_EQ(run.seed(), plan.seeds[i % 3]) << i;
    EXPECT_EQ(run.params.seed, run.seed()) << i;
    EXPECT_EQ(std::string(ControllerName(run.params.controller)), run.controller) << i;
  }
}

TEST(ExperimentReader, SeedRangeAndSeedCount) {
  const std::string base = "name: r\nscenarios: [s7-step]\ncontrollers: [smc]\n";
  EXPECT_EQ(Parse(base + "seeds: {first: 5, count: 3}\n").seeds,
            (std::vector<std::uint64_t>{5, 6, 7}));
  EXPECT_EQ(Parse(base + "seeds: {count: 2}\n").seeds, (std::vector<std::uint64_t>{1, 2}));

  ExperimentLoadOptions options;
  options.seed_count = 4;
  const ExperimentPlan plan = Parse(base + "seeds: [9, 8]\n", options);
  EXPECT_EQ(plan.seeds, (std::vector<std::uint64_t>{1, 2, 3, 4}));
  ASSERT_EQ(plan.runs.size(), 4u);
  EXPECT_EQ(plan.runs[3].params.seed, 4u);
}

TEST(ExperimentReader, ExplicitSeedsFromTheCaller) {
  const std::string base = "name: r\nscenarios: [s7-step]\ncontrollers: [smc]\nseeds: [9]\n";
  ExperimentLoadOptions options;
  options.seeds = std::vector<std::uint64_t>{4, 2};
  const ExperimentPlan plan = Parse(base, options);
  EXPECT_EQ(plan.seeds, (std::vector<std::uint64_t>{4, 2}));
  EXPECT_EQ(plan.runs[1].params.seed, 2u);
  options.seeds = std::vector<std::uint64_t>{3, 3};
  EXPECT_EQ(ParseError(base, options), "seeds: seeds[1]: seed 3 is listed twice");
  options.seeds = std::vector<std::uint64_t>{0};
  EXPECT_EQ(ParseError(base, options), "seeds: seeds[0]: 0 must be at least 1");
  options.seeds = std::vector<std::uint64_t>{};
  EXPECT_EQ(ParseError(base, options), "seeds: the list of seeds is empty");
  options.seeds = std::vector<std::uint64_t>{1};
  options.seed_count = 2;
  EXPECT_EQ(ParseError(base, options),
            "seeds: give either a seed count or a list of seeds, not both");
}

TEST(ExperimentReader, ExtraControllersJoinEveryStudy) {
  const std::string text =
      "name: r\nseeds: [1, 2]\nstudies:\n"
      "  - {name: a, scenarios: [s7-step], controllers: [smc]}\n"
      "  - {name: b, scenarios: [s1-paper, s7-step], controllers: [dlsdf]}\n";
  ExperimentLoadOptions options;
  options.extra_controllers = {{"pd-stiff", "pd", {"controller.position_kp=[4, 4, 4]"}},
                               {"fsmc", "fsmc", {}}};
  const ExperimentPlan plan = Parse(text, options);
  EXPECT_EQ(plan.studies[0].controllers, (std::vector<std::string>{"smc", "pd-stiff", "fsmc"}));
  EXPECT_EQ(plan.studies[1].controllers, (std::vector<std::string>{"dlsdf", "pd-stiff", "fsmc"}));
  // s7-step x pd-stiff is one group that both studies share.
  EXPECT_EQ(plan.groups.size(), 7u);
  const auto run = std::find_if(plan.runs.begin(), plan.runs.end(), [](const RunSpec& r) {
    return r.controller == "pd-stiff" && r.scenario == "s1-paper";
  });
  ASSERT_NE(run, plan.runs.end());
  EXPECT_EQ(DumpScenarioYaml(run->params),
            ResolvedText("s1-paper", {"controller={name: pd}", "controller.position_kp=[4, 4, 4]",
                                      fmt::format("seed={}", run->seed())}));
  // The same as naming them in the file: same runs, same hash.
  const std::string listed =
      "name: r\nseeds: [1, 2]\nstudies:\n"
      "  - {name: a, scenarios: [s7-step], controllers: [smc, {label: pd-stiff, controller: pd, "
      "set: ['controller.position_kp=[4, 4, 4]']}, fsmc]}\n"
      "  - {name: b, scenarios: [s1-paper, s7-step], controllers: [dlsdf, pd-stiff, fsmc]}\n";
  EXPECT_EQ(Parse(listed).config_hash, plan.config_hash);

  options.extra_controllers = {{"smc", "pd", {}}};
  EXPECT_EQ(ParseError(text, options),
            "controllers: controllers.smc: 'smc' is already a controller label of this "
            "experiment; choose another label");
  options.extra_controllers = {{"x", "nope", {}}};
  EXPECT_EQ(ParseError(text, options)
                .rfind("controllers: controllers.x: unknown controller "
                       "'nope'; valid names: smc, ",
                       0),
            0u);
  options.extra_controllers = {{"a b", "pd", {}}};
  EXPECT_NE(ParseError(text, options).find("label 'a b' must be letters"), std::string::npos);
}

TEST(ExperimentReader, StudiesShareGroupsAndKeepTheirOwnOrder) {
  const ExperimentPlan plan = Parse(
      "name: shared\n"
      "studies:\n"
      "  - {name: a, title: \"A\", scenarios: [s1-paper], controllers: [smc, dlsdf]}\n"
      "  - name: b\n"
      "    scenarios: [s1-paper, s7-step]\n"
      "    controllers: [dlsdf, fsmc]\n");
  ASSERT_EQ(plan.studies.size(), 2u);
  EXPECT_EQ(plan.studies[0].title, "A");
  EXPECT_EQ(plan.studies[1].title, "b");  // the name when there is no title
  EXPECT_EQ(plan.studies[1].scenarios, (std::vector<std::string>{"s1-paper", "s7-step"}));
  EXPECT_EQ(plan.studies[1].controllers, (std::vector<std::string>{"dlsdf", "fsmc"}));
  // (s1, smc) (s1, dlsdf) | (s1, dlsdf) shared, (s1, fsmc), (s7, dlsdf), (s7, fsmc)
  ASSERT_EQ(plan.groups.size(), 5u);
  EXPECT_EQ(plan.studies[0].groups, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(plan.studies[1].groups, (std::vector<std::size_t>{1, 2, 3, 4}));
  EXPECT_EQ(plan.groups[2].controller, "fsmc");
  EXPECT_EQ(plan.groups[3].scenario, "s7-step");
  EXPECT_EQ(plan.runs.size(), 5u);
}

TEST(ExperimentReader, ControllerEntryResetsToThatControllersDefaults) {
  // The scenario's own controller (dlsdf) is replaced by smc's defaults, as with
  // `rotorlab simulate --controller smc`.
  const ExperimentPlan plan = Parse(
      "name: c\n"
      "scenarios: [s1-paper]\n"
      "controllers:\n"
      "  - smc\n"
      "  - {label: smc-paper, controller: smc, set: [paper_mode=true]}\n"
      "  - {label: own}\n");
  ASSERT_EQ(plan.runs.size(), 3u);
  EXPECT_EQ(DumpScenarioYaml(plan.runs[0].params),
            ResolvedText("s1-paper", {"controller={name: smc}"}));
  EXPECT_EQ(DumpScenarioYaml(plan.runs[1].params),
            ResolvedText("s1-paper", {"controller={name: smc}", "paper_mode=true"}));
  // No `controller:`: the scenario's own controller, untouched.
  EXPECT_EQ(DumpScenarioYaml(plan.runs[2].params), ResolvedText("s1-paper", {}));
}

TEST(ExperimentReader, OverridesApplyInTheDocumentedOrder) {
  // experiment set < scenario entry set < controller=NAME < controller entry set < --set.
  const std::string text =
      "name: o\n"
      "set: [horizon_s=10, rates.log_hz=100]\n"
      "scenarios:\n"
      "  - {builtin: s7-step, label: a, set: [horizon_s=20, controller.adaptation.enabled=true]}\n"
      "controllers:\n"
      "  - {label: plain, controller: dlsdf}\n"
      "  - {label: tuned, controller: dlsdf, set: [horizon_s=30]}\n"
      "  - {label: own, set: [description=mine]}\n";
  ExperimentPlan plan = Parse(text);
  ASSERT_EQ(plan.runs.size(), 3u);
  EXPECT_EQ(plan.runs[0].scenario, "a");
  EXPECT_DOUBLE_EQ(plan.runs[0].params.horizon_s, 20.0);      // scenario set over experiment set
  EXPECT_DOUBLE_EQ(plan.runs[0].params.rates.log_hz, 100.0);  // experiment set kept
  EXPECT_DOUBLE_EQ(plan.runs[1].params.horizon_s, 30.0);      // controller set over both
  EXPECT_EQ(plan.runs[2].params.description, "mine");
  // controller=dlsdf resets the scenario entry's controller.* override; without it, it stays.
  EXPECT_EQ(
      DumpScenarioYaml(plan.runs[0].params),
      ResolvedText("s7-step", {"horizon_s=10", "rates.log_hz=100", "horizon_s=20",
                               "controller.adaptation.enabled=true", "controller={name: dlsdf}"}));
  EXPECT_EQ(DumpScenarioYaml(plan.runs[2].params),
            ResolvedText("s7-step", {"horizon_s=10", "rates.log_hz=100", "horizon_s=20",
                                     "controller.adaptation.enabled=true", "description=mine"}));
  EXPECT_NE(DumpScenarioYaml(plan.runs[0].params).find("enabled: false"), std::string::npos);
  EXPECT_NE(DumpScenarioYaml(plan.runs[2].params).find("enabled: true"), std::string::npos);

  ExperimentLoadOptions options;
  options.overrides = {"horizon_s=40"};
  plan = Parse(text, options);
  for (const RunSpec& run : plan.runs) EXPECT_DOUBLE_EQ(run.params.horizon_s, 40.0);
}

TEST(ExperimentReader, EquivalentFormsOfOneLabelAreTheSameDefinition) {
  const ExperimentPlan plan = Parse(
      "name: forms\n"
      "studies:\n"
      "  - {name: a, scenarios: [s1-paper], controllers: [smc]}\n"
      "  - {name: b, scenarios: [{builtin: s1-paper}], controllers: [{controller: smc}]}\n"
      "  - name: c\n"
      "    scenarios: [{builtin: s1-paper, label: s1-paper}]\n"
      "    controllers: [{label: smc, controller: smc}]\n");
  EXPECT_EQ(plan.groups.size(), 1u);
  EXPECT_EQ(plan.runs.size(), 1u);
}

TEST(ExperimentReader, ScenarioFilesAreRelativeToTheExperimentFile) {
  const TempDir dir;
  dir.Write("scn/mine.yaml", BuiltinScenarioText("s7-step"));
  dir.Write("exp.yaml",
            "name: files\n"
            "studies:\n"
            "  - {name: a, scenarios: [{file: scn/mine.yaml}], controllers: [smc]}\n"
            "  - name: b\n"
            "    scenarios:\n"
            "      - mine\n"  // a label defined above, reused by name
            "      - {file: scn/mine.yaml, label: short, set: [horizon_s=5]}\n"
            "    controllers: [smc]\n");
  const ExperimentPlan plan = LoadExperimentFile(dir.path() / "exp.yaml");
  ASSERT_EQ(plan.groups.size(), 2u);
  EXPECT_EQ(plan.groups[0].scenario, "mine");  // the file's stem
  EXPECT_EQ(plan.groups[1].scenario, "short");
  EXPECT_EQ(DumpScenarioYaml(plan.runs[0].params),
            ResolvedText("s7-step", {"controller={name: smc}"}));
  EXPECT_DOUBLE_EQ(plan.runs[1].params.horizon_s, 5.0);
}

// ---------------------------------------------------------------- errors

struct BadExperiment {
  const char* name;
  std::string text;
  std::string expected;  // the start of what(), or the whole of it when it ends in '$'
};

std::string Lines(std::initializer_list<const char*> lines) {
  std::string out;
  for (const char* line : lines) out += fmt::format("{}\n", line);
  return out;
}

const std::string kHead = "name: e\n";  // line 1 of every case below

std::vector<BadExperiment> BadExperiments() {
  return {
      {"unknown_top_key", kHead + "scenarios: [s1-paper]\ncontrollers: [smc]\nseed: 3\n",
       "exp.yaml:4: seed: unknown key; valid keys at the top level: name, description, seeds, "
       "baseline, set, scenarios, controllers, studies$"},
      {"missing_name", "scenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:1: missing required key 'name'$"},
      {"bad_name", "name: my exp\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:1: name: name 'my exp' must be letters, digits"},
      {"duplicate_key",
       kHead + "scenarios: [s1-paper]\ncontrollers: [smc]\nscenarios: [s0-nominal]\n",
       "exp.yaml:4: scenarios: duplicate key (first given on line 2)$"},
      {"both_forms",
       kHead + "scenarios: [s1-paper]\nstudies: [{name: a, scenarios: [s1-paper], controllers: "
               "[smc]}]\n",
       "exp.yaml:2: scenarios: give either 'studies' or top-level 'scenarios' and 'controllers'"},
      {"no_controllers", kHead + "scenarios: [s1-paper]\n",
       "exp.yaml:1: missing required key 'controllers' (or give 'studies')$"},
      {"empty_scenarios", kHead + "scenarios: []\ncontrollers: [smc]\n",
       "exp.yaml:2: scenarios: must not be empty$"},
      {"empty_controllers", kHead + "scenarios: [s1-paper]\ncontrollers: []\n",
       "exp.yaml:3: controllers: must not be empty$"},
      {"empty_studies", kHead + "studies: []\n", "exp.yaml:2: studies: must not be empty$"},
      {"scenarios_not_list", kHead + "scenarios: s1-paper\ncontrollers: [smc]\n",
       "exp.yaml:2: scenarios: expected a list of scenarios, got 's1-paper'$"},
      {"unknown_builtin", kHead + "scenarios: [s1-paper, s9-moon]\ncontrollers: [smc]\n",
       "exp.yaml:2: scenarios[1]: unknown built-in scenario 's9-moon'; built-in scenarios: "
       "s0-nominal, s1-paper, s1-strong, s2-wind, s3-payload, s4-rotor-loss, s5-circle, "
       "s6-diamond, s7-step"},
      {"unknown_builtin_key", kHead + "scenarios:\n  - {builtin: s8}\ncontrollers: [smc]\n",
       "exp.yaml:3: scenarios[0].builtin: unknown built-in scenario 's8'; built-in scenarios: "
       "s0-nominal,"},
      {"unknown_controller", kHead + "scenarios: [s1-paper]\ncontrollers: [smc, fuzzy]\n",
       "exp.yaml:3: controllers[1]: unknown controller 'fuzzy'; valid names: smc, fsmc, dlsdf"},
      {"unknown_controller_key",
       kHead + "scenarios: [s1-paper]\ncontrollers:\n  - {label: x, controller: pdd}\n",
       "exp.yaml:4: controllers[0].controller: unknown controller 'pdd'; valid names: smc,"},
      {"builtin_and_file",
       kHead + "scenarios:\n  - {builtin: s1-paper, file: a.yaml}\ncontrollers: [smc]\n",
       "exp.yaml:3: scenarios[0]: a scenario entry needs exactly one of 'builtin' and 'file'$"},
      {"neither_builtin_nor_file", kHead + "scenarios:\n  - {label: x}\ncontrollers: [smc]\n",
       "exp.yaml:3: scenarios[0]: a scenario entry needs exactly one of 'builtin' and 'file'$"},
      {"unknown_scenario_entry_key",
       kHead + "scenarios:\n  - {builtin: s1-paper, seed: 2}\ncontrollers: [smc]\n",
       "exp.yaml:3: scenarios[0].seed: unknown key; valid keys in a scenario entry: builtin, "
       "file, label, set$"},
      {"unknown_controller_entry_key",
       kHead + "scenarios: [s1-paper]\ncontrollers:\n  - {label: x, name: smc}\n",
       "exp.yaml:4: controllers[0].name: unknown key; valid keys in a controller entry: label, "
       "controller, set, file$"},
      {"controller_entry_without_label",
       kHead + "scenarios: [s1-paper]\ncontrollers:\n  - {set: [horizon_s=3]}\n",
       "exp.yaml:4: controllers[0]: missing required key 'label' (or 'controller')$"},
      {"bad_label",
       kHead + "scenarios: [s1-paper]\ncontrollers:\n  - {label: ../x, controller: smc}\n",
       "exp.yaml:4: controllers[0].label: label '../x' must be letters, digits"},
      {"listed_twice", kHead + "scenarios: [s1-paper]\ncontrollers: [smc, fsmc, smc]\n",
       "exp.yaml:3: controllers[2]: controller 'smc' is listed twice in this study$"},
      {"label_redefined",
       Lines({"name: e", "studies:",
              "  - {name: a, scenarios: [s1-paper], controllers: [{label: x, controller: smc}]}",
              "  - name: b", "    scenarios: [s1-paper]",
              "    controllers:", "      - {label: x, controller: fsmc}"}),
       "exp.yaml:7: studies[1].controllers[0]: controller label 'x' is defined differently at "
       "line 3 (studies[0].controllers[0]); a label must mean one thing in the whole experiment$"},
      {"scenario_label_redefined",
       Lines({"name: e", "studies:", "  - {name: a, scenarios: [s1-paper], controllers: [smc]}",
              "  - {name: b, scenarios: [{builtin: s1-paper, set: [horizon_s=5]}], controllers: "
              "[smc]}"}),
       "exp.yaml:4: studies[1].scenarios[0]: scenario label 's1-paper' is defined differently at "
       "line 3 (studies[0].scenarios[0])"},
      {"study_missing_name", kHead + "studies:\n  - {scenarios: [s1-paper], controllers: [smc]}\n",
       "exp.yaml:3: studies[0]: missing required key 'name'$"},
      {"study_twice",
       kHead + "studies:\n  - {name: a, scenarios: [s1-paper], controllers: [smc]}\n  - {name: a, "
               "scenarios: [s7-step], controllers: [smc]}\n",
       "exp.yaml:4: studies[1].name: study 'a' is defined twice (also studies[0])$"},
      {"study_unknown_key",
       kHead + "studies:\n  - {name: a, scenario: [s1-paper], controllers: [smc]}\n",
       "exp.yaml:3: studies[0].scenario: unknown key; valid keys in a study: name, title, "
       "scenarios, controllers, design, tuning$"},
      {"design_not_full_factorial",
       kHead +
           Lines({"studies:", "  - name: a", "    scenarios: [s1-paper]",
                  "    controllers: [smc, fsmc, dlsdf]", "    design:",
                  "      factors: [{name: law, levels: [sign, fuzzy]}, {name: obs, levels: "
                  "[none, eso]}]",
                  "      cells: {smc: [sign, none], fsmc: [fuzzy, none], dlsdf: [fuzzy, eso]}"}),
       "exp.yaml:8: studies[0].design.cells: 3 cells for 4 combinations of levels: a design must "
       "be "
       "a full factorial (every combination exactly once)$"},
      {"design_unknown_level",
       kHead + Lines({"studies:", "  - name: a", "    scenarios: [s1-paper]",
                      "    controllers: [smc, fsmc]",
                      "    design:", "      factors: [{name: law, levels: [sign, fuzzy]}]",
                      "      cells: {smc: [sign], fsmc: [fuzy]}"}),
       "exp.yaml:8: studies[0].design.cells.fsmc[0]: unknown level 'fuzy' of factor 'law'; levels: "
       "sign, fuzzy$"},
      {"design_same_cell_twice",
       kHead + Lines({"studies:", "  - name: a", "    scenarios: [s1-paper]",
                      "    controllers: [smc, fsmc]",
                      "    design:", "      factors: [{name: law, levels: [sign, fuzzy]}]",
                      "      cells: {smc: [sign], fsmc: [sign]}"}),
       "exp.yaml:8: studies[0].design.cells.fsmc: cell 'fsmc' has the same levels as 'smc'$"},
      {"design_gain_not_a_cell",
       kHead +
           Lines({"studies:", "  - name: a", "    scenarios: [s1-paper]",
                  "    controllers: [smc, fsmc]",
                  "    design:", "      factors: [{name: law, levels: [sign, fuzzy]}]",
                  "      cells: {smc: [sign], fsmc: [fuzzy]}", "      gain: {from: smc, to: pid}"}),
       "exp.yaml:9: studies[0].design.gain.to: 'pid' is not a controller of this study; "
       "controllers: smc, fsmc$"},
      {"tuning_seed_not_held_out",
       kHead + Lines({"seeds: [1, 2]", "studies:", "  - name: a", "    scenarios: [s1-paper]",
                      "    controllers: [smc]", "    tuning:",
                      "      {objective: mean(ise_pos), budget: 20, seeds: [2, 3], params: {smc: "
                      "[controller.x.k=0.1:2]}}"}),
       "exp.yaml:8: studies[0].tuning.seeds: training seed 2 is also a seed of the experiment; the "
       "tuned controllers must be compared on held-out seeds$"},
      {"tuning_bad_objective",
       kHead + Lines({"studies:", "  - name: a", "    scenarios: [s1-paper]",
                      "    controllers: [smc]", "    tuning:",
                      "      {objective: mean(nope), budget: 20, seeds: [5], params: {smc: "
                      "[controller.x.k=0.1:2]}}"}),
       "exp.yaml:7: studies[0].tuning.objective: "},
      {"tuning_key_refused",
       kHead + Lines({"studies:", "  - name: a", "    scenarios: [s1-paper]",
                      "    controllers: [smc]", "    tuning:",
                      "      {objective: mean(ise_pos), budget: 20, seeds: [5], params: {smc: "
                      "[controller.x.lambda=0:2]}}"}),
       "exp.yaml:7: studies[0].tuning.params.smc: controller.x.lambda at its lower bound: "},
      {"tuning_budget_too_small",
       kHead + Lines({"studies:", "  - name: a", "    scenarios: [s1-paper]",
                      "    controllers: [smc]", "    tuning:",
                      "      {objective: mean(ise_pos), budget: 2, seeds: [5], params: {smc: "
                      "[controller.x.k=0.1:2]}}"}),
       "exp.yaml:7: studies[0].tuning.budget: 2 is below the "},
      // Issue 18: a budget typo (or 2^64-1) used to end in vector::reserve.
      {"tuning_budget_too_large",
       kHead + Lines({"studies:", "  - name: a", "    scenarios: [s1-paper]",
                      "    controllers: [smc]", "    tuning:",
                      "      {objective: mean(ise_pos), budget: 18446744073709551615, seeds: [5], "
                      "params: {smc: [controller.x.k=0.1:2]}}"}),
       "exp.yaml:7: studies[0].tuning.budget: 18446744073709551615 must be in [1, 1000000]$"},
      {"study_missing_controllers", kHead + "studies:\n  - {name: a, scenarios: [s1-paper]}\n",
       "exp.yaml:3: studies[0]: missing required key 'controllers'$"},
      {"baseline_not_a_label",
       kHead + "baseline: pid\nscenarios: [s1-paper]\ncontrollers: [smc, fsmc]\n",
       "exp.yaml:2: baseline: 'pid' is not a controller label of this experiment; labels: smc, "
       "fsmc$"},
      {"seed_zero", kHead + "seeds: [1, 0]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds[1]: must be a positive integer, got 0$"},
      {"seed_negative", kHead + "seeds: [-2]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds[0]: expected a positive decimal integer (1 to 18446744073709551615), got "
       "'-2'$"},
      {"seed_fraction", kHead + "seeds: [1.5]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds[0]: expected a positive decimal integer (1 to 18446744073709551615), got "
       "'1.5'$"},
      {"seed_quoted", kHead + "seeds: [\"3\"]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds[0]: expected a positive decimal integer (1 to 18446744073709551615), got "
       "'3'$"},
      {"seed_hex", kHead + "seeds: [0x10]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds[0]: expected a positive decimal integer (1 to 18446744073709551615), "
       "got '0x10'$"},
      {"seed_plus", kHead + "seeds: [+3]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds[0]: expected a positive decimal integer (1 to 18446744073709551615), "
       "got '+3'$"},
      {"seed_overflow",
       kHead + "seeds: [18446744073709551616]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds[0]: integer 18446744073709551616 out of range [1, "
       "18446744073709551615]$"},
      {"seed_twice", kHead + "seeds: [1, 2, 1]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds[2]: seed 1 is listed twice$"},
      {"seeds_empty", kHead + "seeds: []\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds: must not be empty$"},
      {"seeds_scalar", kHead + "seeds: 3\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds: expected a list of seeds or {first, count}, got '3'$"},
      {"seed_count_zero",
       kHead + "seeds: {first: 1, count: 0}\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds.count: must be a positive integer, got 0$"},
      {"seed_count_missing",
       kHead + "seeds: {first: 4}\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds: missing required key 'count'$"},
      {"seed_range_unknown_key",
       kHead + "seeds: {start: 1, count: 3}\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds.start: unknown key; valid keys in seeds: first, count$"},
      {"seed_count_huge",
       kHead + "seeds: {count: 100000000}\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: seeds.count: 100000000 must be in [1, 100000]$"},
      {"missing_file", kHead + "scenarios:\n  - {file: no/such.yaml}\ncontrollers: [smc]\n",
       "exp.yaml:3: scenarios[0].file: cannot read scenario file 'no/such.yaml': No such file or "
       "directory$"},
      {"set_not_list", kHead + "set: horizon_s=3\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: set: expected a list of dotted.key=value overrides, got 'horizon_s=3'$"},
      {"set_no_equals", kHead + "set: [horizon_s]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: set[0]: 'horizon_s': expected dotted.key=value (e.g. horizon_s=60)$"},
      {"set_bad_yaml",
       kHead + "set: [\"horizon_s=[1\"]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: set[0]: 'horizon_s=[1': YAML syntax error in the value: "},
      {"set_unknown_key", kHead + "set: [horizn_s=3]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: set[0]: horizn_s: unknown key; valid keys at the top level: name, "},
      {"set_out_of_range",
       kHead + "set: [horizon_s=-1]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
       "exp.yaml:2: set[0]: horizon_s: -1 must be in (0, 100000] (run s1-paper x smc)$"},
      {"scenario_set_error",
       kHead + "scenarios:\n  - {builtin: s1-paper, set: [horizon_s=3, airframe.mass_kg=-1]}\n"
               "controllers: [smc]\n",
       "exp.yaml:3: scenarios[0].set[1]: airframe.mass_kg: -1 must be in (0, 1000] (run s1-paper "
       "x smc)$"},
      {"controller_set_error",
       Lines({"name: e", "scenarios: [s1-paper]", "controllers:", "  - smc", "  - label: adapt",
              "    controller: dlsdf", "    set:", "      - controller.adaptation.enabled=maybe"}),
       "exp.yaml:8: controllers[1].set[0]: controller.adaptation.enabled: expected true or false, "
       "got 'maybe' (run s1-paper x adapt)$"},
      {"controller_set_unknown_gain",
       kHead + "scenarios: [s1-paper]\ncontrollers:\n  - {label: p, controller: pd, set: "
               "[controller.x.k=1]}\n",
       "exp.yaml:4: controllers[0].set[0]: controller.x: unknown key; valid keys for controller "
       "pd: "},
      {"top_level_list", "- name: e\n",
       "exp.yaml:1: the top level must be a mapping of keys, "
       "got a list$"},
      {"empty_file", "# nothing\n", "exp.yaml: empty experiment file$"},
      {"syntax_error", kHead + "scenarios: [s1-paper\ncontrollers: [smc]\n",
       "exp.yaml:3: YAML syntax error: "},
      {"two_documents", kHead + "---\nname: f\n", "exp.yaml:3: more than one YAML document"},
  };
}

// gtest prints the case by name, not as bytes.
void PrintTo(const BadExperiment& c, std::ostream* os) {
  *os << c.name;
}

class BadExperimentTest : public ::testing::TestWithParam<BadExperiment> {};

TEST_P(BadExperimentTest, IsRejectedWithFileLineKeyAndReason) {
  const BadExperiment& c = GetParam();
  const std::string error = ParseError(c.text);
  ASSERT_FALSE(error.empty()) << "accepted:\n" << c.text;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  if (c.expected.ends_with('$')) {
    EXPECT_EQ(error, c.expected.substr(0, c.expected.size() - 1));
  } else {
    EXPECT_TRUE(error.starts_with(c.expected)) << error << "\nexpected to start with\n"
                                               << c.expected;
  }
}

INSTANTIATE_TEST_SUITE_P(ExperimentReader, BadExperimentTest, ::testing::ValuesIn(BadExperiments()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(ExperimentReaderErrors, CommandLineProblemsNameTheirSource) {
  const std::string text = kHead + "scenarios: [s1-paper]\ncontrollers: [smc]\n";
  ExperimentLoadOptions options;
  options.seed_count = 0;
  EXPECT_EQ(ParseError(text, options), "--seeds: 0 must be in [1, 100000]");
  options.seed_count = -3;
  EXPECT_EQ(ParseError(text, options), "--seeds: -3 must be in [1, 100000]");

  options = {};
  options.overrides = {"airframe.mass_kg=-1"};
  EXPECT_EQ(ParseError(text, options),
            "--set: airframe.mass_kg: -1 must be in (0, 1000] (run s1-paper x smc)");
  // An override the file also sets: the command line's is the one that counts, and is blamed.
  options.overrides = {"horizon_s=-2"};
  EXPECT_EQ(ParseError(kHead + "set: [horizon_s=5]\nscenarios: [s1-paper]\ncontrollers: [smc]\n",
                       options),
            "--set: horizon_s: -2 must be in (0, 100000] (run s1-paper x smc)");
}

TEST(ExperimentReaderErrors, ABadScenarioFileIsReportedInsideTheEntry) {
  const TempDir dir;
  dir.Write("bad.yaml", "name: bad\nhorizon_s: 10\nairframe: {mass_kg: -1}\n");
  dir.Write("exp.yaml", "name: e\nscenarios:\n  - {file: bad.yaml}\ncontrollers: [smc]\n");
  const std::string bad = (dir.path() / "bad.yaml").lexically_normal().string();
  const std::string exp = (dir.path() / "exp.yaml").string();
  EXPECT_EQ(ErrorOf([&] { LoadExperimentFile(dir.path() / "exp.yaml"); }),
            fmt::format("{}:3: scenarios[0].file: {}:3: airframe.mass_kg: -1 must be in (0, 1000] "
                        "(run bad x smc)",
                        exp, bad));
  try {
    LoadExperimentFile(dir.path() / "exp.yaml");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), exp);
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "scenarios[0].file");
    ASSERT_FALSE(e.messages().empty());
    EXPECT_EQ(e.messages()[0], e.what());
  }
}

TEST(ExperimentReaderErrors, MissingFilesAndUnknownBuiltins) {
  EXPECT_TRUE(ErrorOf([] {
                LoadExperimentFile("no/such/exp.yaml");
              }).starts_with("no/such/exp.yaml: cannot read: "));
  EXPECT_EQ(ErrorOf([] { LoadBuiltinExperiment("reproduse"); }),
            "reproduse: no built-in experiment of that name; built-in experiments: reproduce");
}

// ---------------------------------------------------------------- config hash

TEST(ExperimentConfigHash, StableAndSensitiveToEveryResolvedRun) {
  const std::string text =
      "name: h\nseeds: [1, 2]\nscenarios: [s7-step]\ncontrollers: [smc, dlsdf]\n";
  const std::string hash = Parse(text).config_hash;
  ASSERT_EQ(hash.size(), 16u);
  EXPECT_TRUE(std::all_of(hash.begin(), hash.end(), [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
  })) << hash;
  EXPECT_EQ(Parse(text).config_hash, hash);

  // Layout, comments and equivalent spellings do not change the runs, so not the hash.
  EXPECT_EQ(Parse("# a comment\nname:   h    # the name\nseeds: {first: 1, count: 2}\n\n"
                  "scenarios:\n  - {builtin: s7-step}\ncontrollers:\n  - smc\n"
                  "  - {controller: dlsdf}\n")
                .config_hash,
            hash);

  std::set<std::string> hashes = {hash};
  auto expect_new = [&](const std::string& changed, const ExperimentLoadOptions& options = {}) {
    const std::string h = Parse(changed, options).config_hash;
    EXPECT_TRUE(hashes.insert(h).second) << "same hash for:\n" << changed;
  };
  expect_new("name: h\nseeds: [1, 3]\nscenarios: [s7-step]\ncontrollers: [smc, dlsdf]\n");
  expect_new("name: h2\nseeds: [1, 2]\nscenarios: [s7-step]\ncontrollers: [smc, dlsdf]\n");
  expect_new("name: h\nseeds: [2, 1]\nscenarios: [s7-step]\ncontrollers: [smc, dlsdf]\n");
  expect_new("name: h\nseeds: [1, 2]\nscenarios: [s7-step]\ncontrollers: [dlsdf, smc]\n");
  expect_new(
      "name: h\nseeds: [1, 2]\nset: [horizon_s=29]\nscenarios: [s7-step]\n"
      "controllers: [smc, dlsdf]\n");
  expect_new(
      "name: h\nseeds: [1, 2]\nscenarios: [{builtin: s7-step, label: step}]\n"
      "controllers: [smc, dlsdf]\n");
  ExperimentLoadOptions cli;
  cli.overrides = {"rates.log_hz=500"};
  expect_new(text, cli);
  ExperimentLoadOptions seeds;
  seeds.seed_count = 3;
  expect_new(text, seeds);
}

TEST(ExperimentConfigHash, ChangesWhenAScenarioFileChanges) {
  const TempDir dir;
  const std::string exp = "name: h\nscenarios: [{file: s.yaml}]\ncontrollers: [smc]\n";
  dir.Write("exp.yaml", exp);
  dir.Write("s.yaml", BuiltinScenarioText("s7-step"));
  const std::string before = LoadExperimentFile(dir.path() / "exp.yaml").config_hash;
  dir.Write("s.yaml", BuiltinScenarioText("s7-step") + "# only a comment\n");
  EXPECT_EQ(LoadExperimentFile(dir.path() / "exp.yaml").config_hash, before);
  dir.Write("s.yaml", BuiltinScenarioText("s7-step") + "paper_mode: true\n");
  EXPECT_NE(LoadExperimentFile(dir.path() / "exp.yaml").config_hash, before);
}

// ---------------------------------------------------------------- the built-in `reproduce`

TEST(ReproduceExperiment, LoadsWithTheStudiesOfTheSpec) {
  const ExperimentPlan plan = LoadBuiltinExperiment("reproduce");
  EXPECT_EQ(plan.name, "reproduce");
  EXPECT_EQ(plan.baseline, "smc");
  ASSERT_EQ(plan.seeds.size(), 10u);
  EXPECT_EQ(plan.seeds.front(), 1u);
  EXPECT_EQ(plan.seeds.back(), 10u);

  std::vector<std::string> names;
  for (const auto& study : plan.studies) names.push_back(study.name);
  EXPECT_EQ(names, (std::vector<std::string>{
                       "paper-comparison", "fair-comparison", "tuned-comparison", "paper-mode",
                       "trajectories", "transient", "robustness", "ablations", "dlsdf-variants",
                       "sensing", "airframe", "baselines", "aerodynamics"}));
  // Groups: 3 + 2 (smc-do, fsmc-do) + 5 tuned + 2 paper mode + 2x3 + 3 + 4x3 + 1 (dlsdf-no-do)
  // + 3 dlsdf variants + 2 point-sampling + 3 realistic + 9 baselines + 3 on s1-aero.
  std::set<std::pair<std::string, std::string>> implied;
  std::size_t listed = 0;
  for (const auto& study : plan.studies) {
    EXPECT_FALSE(study.title.empty()) << study.name;
    EXPECT_EQ(study.groups.size(), study.scenarios.size() * study.controllers.size());
    for (const auto& s : study.scenarios) {
      for (const auto& c : study.controllers) implied.emplace(s, c);
    }
    listed += study.groups.size();
  }
  EXPECT_EQ(implied.size(), 54u);
  EXPECT_EQ(listed, 70u);  // S1 x dlsdf, smc, fsmc, ... are listed by several studies
  EXPECT_EQ(plan.groups.size(), implied.size());
  ASSERT_EQ(plan.runs.size(), plan.groups.size() * 10);

  for (const RunSpec& run : plan.runs) {
    SCOPED_TRACE(fmt::format("{} x {} seed {}", run.scenario, run.controller, run.seed()));
    EXPECT_TRUE(run.params.Validate().empty());
    EXPECT_EQ(run.params.seed, run.seed());
    EXPECT_EQ(run.params.name, run.scenario);  // every study uses built-ins under their own name
  }
}

TEST(ReproduceExperiment, VariantsResolveToWhatTheirLabelsSay) {
  const ExperimentPlan plan = LoadBuiltinExperiment("reproduce");
  auto params = [&](const std::string& scenario, const std::string& controller) {
    for (const RunSpec& run : plan.runs) {
      if (run.scenario == scenario && run.controller == controller) return run.params;
    }
    ADD_FAILURE() << "no run " << scenario << " x " << controller;
    return ScenarioParams{};
  };
  const ScenarioParams smc_paper = params("s1-paper", "smc-paper");
  EXPECT_EQ(ControllerName(smc_paper.controller), "smc");
  EXPECT_TRUE(smc_paper.paper_mode);
  EXPECT_FALSE(params("s1-paper", "smc").paper_mode);
  EXPECT_EQ(params("s1-paper", "dlsdf-no-do").estimation.observer.kind, ObserverChoice::kNone);
  EXPECT_EQ(params("s1-paper", "dlsdf-accel-do").estimation.observer.kind,
            ObserverChoice::kAcceleration);
  EXPECT_EQ(params("s1-paper", "dlsdf-truth").estimation.state_source, StateSource::kTruth);
  for (const char* label : {"fsmc-do", "smc-do", "pid-do", "lqr-do", "se3-do", "stsmc-do"}) {
    const ScenarioParams p = params("s1-paper", label);
    EXPECT_EQ(p.estimation.observer.kind, ObserverChoice::kEso) << label;
    const std::string name(label);
    EXPECT_EQ(ControllerName(p.controller), name.substr(0, name.size() - 3)) << label;
  }
  for (const char* label : {"pd", "pid", "lqr", "se3", "stsmc", "smc", "fsmc", "dlsdf"}) {
    EXPECT_EQ(ControllerName(params("s1-paper", label).controller), label);
    EXPECT_EQ(params("s1-paper", label).estimation.observer.kind, ObserverChoice::kPreset) << label;
  }
  EXPECT_EQ(DumpScenarioYaml(params("s1-paper", "dlsdf-adapt")),
            ResolvedText("s1-paper", {"controller={name: dlsdf}",
                                      "controller.adaptation.enabled=true", "seed=1"}));
}

TEST(ReproduceExperiment, DesignsTuningAndComparability) {
  const ExperimentPlan plan = LoadBuiltinExperiment("reproduce");
  const auto study = [&](std::string_view name) -> const ExperimentStudy& {
    for (const ExperimentStudy& s : plan.studies) {
      if (s.name == name) return s;
    }
    ADD_FAILURE() << name;
    return plan.studies.front();
  };
  // The ablations are the 3 x 2 design reaching law x observer, all six cells.
  const ExperimentStudy& ablations = study("ablations");
  ASSERT_TRUE(ablations.design);
  EXPECT_EQ(ablations.design->factors.size(), 2u);
  EXPECT_EQ(ablations.design->factors[0].levels,
            (std::vector<std::string>{"sign", "7x7", "single-dimension"}));
  EXPECT_EQ(ablations.design->cells.size(), 6u);
  EXPECT_EQ(ablations.design->gain_from, "smc");
  EXPECT_EQ(ablations.design->gain_to, "dlsdf");
  // The paper comparison differs in the effective observer, which its keys alone do not show.
  const auto row = [&](const ExperimentStudy& s, std::string_view key) -> const ComparabilityRow* {
    for (const ComparabilityRow& r : s.comparability) {
      if (r.key == key) return &r;
    }
    return nullptr;
  };
  const ComparabilityRow* observer = row(study("paper-comparison"), "effective.observer");
  ASSERT_NE(observer, nullptr);
  EXPECT_EQ(observer->values[0], "none");
  EXPECT_EQ(observer->values[2], "eso");
  EXPECT_EQ(row(study("paper-comparison"), "estimation.observer.kind"), nullptr);  // all preset
  EXPECT_EQ(row(study("fair-comparison"), "effective.observer"), nullptr);         // all eso
  EXPECT_NE(row(study("sensing"), "sensors.accel_averaging"), nullptr);
  EXPECT_NE(row(study("airframe"), "airframe.thrust_coeff"), nullptr);
  // The tuned study: five labels, the same objective and budget, training seeds held out.
  const ExperimentStudy& tuned = study("tuned-comparison");
  ASSERT_TRUE(tuned.tuning);
  EXPECT_EQ(tuned.tuning->controllers.size(), 5u);
  for (const std::uint64_t seed : tuned.tuning->seeds) {
    EXPECT_EQ(std::count(plan.seeds.begin(), plan.seeds.end(), seed), 0) << seed;
  }
  for (const TunedController& c : tuned.tuning->controllers) {
    EXPECT_EQ(c.params.size(), 6u) << c.label;
    EXPECT_EQ(c.start.size(), 6u) << c.label;
  }
}

TEST(ExperimentReader, ATuningSpecChangesTheConfigHash) {
  const std::string base = Lines({"name: e", "seeds: [1]", "studies:", "  - name: a",
                                  "    scenarios: [s1-paper]", "    controllers: [smc]"});
  const std::string tuned = base + Lines({"    tuning:",
                                          "      {objective: mean(ise_pos), budget: 20, seeds: "
                                          "[5], params: {smc: [controller.x.k=0.1:2]}}"});
  const ExperimentPlan a = ParseExperiment(base, "exp.yaml", ".");
  const ExperimentPlan b = ParseExperiment(tuned, "exp.yaml", ".");
  EXPECT_NE(a.config_hash, b.config_hash);
  ASSERT_TRUE(b.studies[0].tuning);
  EXPECT_EQ(b.studies[0].tuning->controllers[0].start, (std::vector<double>{0.5}));
  EXPECT_EQ(b.studies[0].tuning->method, "pio");
}

TEST(ReproduceExperiment, SeedCountReplacesTheSeeds) {
  ExperimentLoadOptions options;
  options.seed_count = 2;
  const ExperimentPlan two = LoadBuiltinExperiment("reproduce", options);
  EXPECT_EQ(two.seeds, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(two.runs.size(), two.groups.size() * 2);
  EXPECT_NE(two.config_hash, LoadBuiltinExperiment("reproduce").config_hash);
}

// ---------------------------------------------------------------- docs/experiment-format.md

TEST(ExperimentFormatDoc, MentionsEveryKey) {
  std::ifstream in("docs/experiment-format.md");  // tests run from the repository root
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  ASSERT_FALSE(doc.empty()) << "docs/experiment-format.md not found";
  std::size_t keys = 0;
  for (const ExperimentKeySection& section : ExperimentFileKeys()) {
    for (const std::string_view key : section.keys) {
      ++keys;
      EXPECT_NE(doc.find(fmt::format("`{}`", key)), std::string::npos)
          << "key `" << key << "` (" << section.section << ") is not in docs/experiment-format.md";
    }
  }
  EXPECT_GE(keys, 15u);
  for (const char* name : {"`--seeds`", "`--set`", "`reproduce`", "config_hash"}) {
    EXPECT_NE(doc.find(name), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace rotorlab
