// Controller entries that name a file (`{file: tuned.yaml}`, docs/experiment-format.md), the form
// `rotorlab tune` writes its tuned controller in, and the controller definitions the reader hands
// back (ExperimentDefinition).

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/config/scenario_reader.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

class ControllerFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           fmt::format("rotorlab_controller_file_{}_{}", info->name(), ::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  ExperimentDefinition Load(const std::string& text) {
    Write("exp.yaml", text);
    return LoadExperimentDefinition(dir_ / "exp.yaml");
  }
  std::string ErrorOf(const std::string& text) {
    try {
      Load(text);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  std::string Resolved(const ExperimentPlan& plan, const std::string& label) {
    for (const RunSpec& run : plan.runs) {
      if (run.controller == label) return DumpScenarioYaml(run.params);
    }
    return "";
  }

  fs::path dir_;
};

constexpr const char* kTuned =
    "# a comment, as rotorlab tune writes one\n"
    "label: smc-tuned\n"
    "controller: smc\n"
    "set:\n"
    "  - \"controller.x.lambda=1.5\"\n"
    "  - \"controller.z.k=0.8\"\n";

TEST_F(ControllerFile, RunsLikeTheSameEntryWrittenInline) {
  Write("tuned.yaml", kTuned);
  const ExperimentDefinition d = Load(
      "name: e\nscenarios: [s7-step]\ncontrollers:\n"
      "  - {file: tuned.yaml}\n"
      "  - {label: inline, controller: smc, set: [controller.x.lambda=1.5, controller.z.k=0.8]}\n");
  ASSERT_EQ(d.plan.groups.size(), 2u);
  EXPECT_EQ(d.plan.groups[0].controller, "smc-tuned");
  EXPECT_EQ(Resolved(d.plan, "smc-tuned"), Resolved(d.plan, "inline"));
  EXPECT_NE(Resolved(d.plan, "smc-tuned").find("lambda: 1.5"), std::string::npos);

  // The definitions in label order, the file's contents read in.
  ASSERT_EQ(d.controllers.size(), 2u);
  EXPECT_EQ(d.controllers[0].label, "inline");
  const ControllerDefinition& tuned = d.controllers[1];
  EXPECT_EQ(tuned.label, "smc-tuned");
  EXPECT_EQ(tuned.controller, "smc");
  EXPECT_EQ(tuned.set, (std::vector<std::string>{"controller.x.lambda=1.5", "controller.z.k=0.8"}));
}

TEST_F(ControllerFile, TheEntryMayRelabelAndAddOverridesAfterTheFiles) {
  Write("tuned.yaml", kTuned);
  const ExperimentDefinition d = Load(
      "name: e\nscenarios: [s7-step]\ncontrollers:\n"
      "  - {file: tuned.yaml, label: again, set: [controller.x.lambda=2]}\n"
      "  - {label: inline, controller: smc, set: [controller.z.k=0.8, controller.x.lambda=2]}\n");
  EXPECT_EQ(d.plan.groups[0].controller, "again");
  EXPECT_EQ(Resolved(d.plan, "again"), Resolved(d.plan, "inline"));
  EXPECT_EQ(d.controllers[0].set.back(), "controller.x.lambda=2");
}

TEST_F(ControllerFile, AFileWithoutControllerKeepsTheScenariosOwn) {
  Write("own.yaml", "label: own-tuned\nset: [controller.x.k=0.9]\n");
  const ExperimentDefinition d = Load(
      "name: e\nscenarios: [s7-step]\ncontrollers:\n"
      "  - {file: own.yaml}\n  - {label: inline, set: [controller.x.k=0.9]}\n");
  EXPECT_EQ(Resolved(d.plan, "own-tuned"), Resolved(d.plan, "inline"));
  EXPECT_FALSE(d.controllers[1].controller.has_value());
}

TEST_F(ControllerFile, ProblemsAreOneLineNamingTheFileOrTheEntry) {
  const std::string head = "name: e\nscenarios: [s7-step]\ncontrollers:\n";
  const std::string exp = (dir_ / "exp.yaml").string();
  const std::string file = (dir_ / "c.yaml").string();
  EXPECT_EQ(ErrorOf(head + "  - {file: missing.yaml}\n"),
            fmt::format("{}:4: controllers[0].file: cannot read controller file '{}': No such "
                        "file or directory",
                        exp, (dir_ / "missing.yaml").string()));
  Write("c.yaml", "label: x\nname: smc\n");
  EXPECT_EQ(ErrorOf(head + "  - {file: c.yaml}\n"),
            fmt::format("{}:2: name: unknown key; valid keys in a controller file: label, "
                        "controller, set",
                        file));
  Write("c.yaml", "label: x\ncontroller: fuzzy\n");
  EXPECT_EQ(ErrorOf(head + "  - {file: c.yaml}\n")
                .rfind(fmt::format("{}:2: controller: unknown controller 'fuzzy'; valid names: smc",
                                   file),
                       0),
            0u);
  Write("c.yaml", "set: [controller.x.k=1]\n");
  EXPECT_EQ(
      ErrorOf(head + "  - {file: c.yaml}\n"),
      fmt::format("{}:4: controllers[0]: missing required key 'label' (or 'controller')", exp));
  Write("c.yaml", "[smc]\n");
  EXPECT_EQ(ErrorOf(head + "  - {file: c.yaml}\n"),
            fmt::format("{}:1: expected a mapping with 'label', 'controller' and 'set', got a list",
                        file));
  Write("c.yaml", "");
  EXPECT_EQ(ErrorOf(head + "  - {file: c.yaml}\n"), fmt::format("{}: empty controller file", file));
  Write("c.yaml", kTuned);
  EXPECT_EQ(ErrorOf(head + "  - {file: c.yaml, controller: smc}\n"),
            fmt::format("{}:4: controllers[0].controller: give either 'file' or 'controller', not "
                        "both (the file names its controller)",
                        exp));
  // An override the scenario refuses sends the user to the entry's `file`.
  Write("c.yaml", "label: x\ncontroller: smc\nset: [controller.x.lambda=-1]\n");
  EXPECT_EQ(ErrorOf(head + "  - {file: c.yaml}\n"),
            fmt::format("{}:4: controllers[0].file: controller.x.lambda: -1 must be in (0, 1000] "
                        "(run s7-step x x)",
                        exp));
}

}  // namespace
}  // namespace rotorlab
