// Every input a fuzz target of fuzz/ found a crash with (docs/fuzzing.md) lies in
// fuzz/regressions/TARGET/ and is fed here to the reader it crashed: the reader must now end in its
// one documented error or a result. Under AddressSanitizer (the fuzz build, `make test-asan`) this
// catches the memory errors the fuzzer saw; in every build it catches crashes and stray exceptions.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotorlab/config/builtin.h"
#include "rotorlab/config/config_error.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/io/run_record_reader.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The files of fuzz/regressions/TARGET (tests run from the repository root).
std::vector<fs::path> Inputs(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path("fuzz/regressions") / target;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file()) out.push_back(e.path());
  }
  return out;
}

TEST(FuzzRegressions, ScenarioReader) {
  for (const fs::path& p : Inputs("scenario_reader")) {
    try {
      ParseScenario(ReadAll(p), "fuzz.yaml");
    } catch (const ConfigError&) {
    }
  }
}

TEST(FuzzRegressions, ExperimentReader) {
  const std::vector<fs::path> inputs = Inputs("experiment_reader");
  EXPECT_FALSE(inputs.empty());
  for (const fs::path& p : inputs) {
    try {
      ParseExperiment(ReadAll(p), "fuzz.yaml", "/nonexistent/rotorlab-fuzz");
    } catch (const ConfigError&) {
    }
  }
}

TEST(FuzzRegressions, SetParser) {
  const std::string_view scenario = FindBuiltinScenario("s1-paper")->yaml;
  for (const fs::path& p : Inputs("set_parser")) {
    std::vector<std::string> overrides;
    std::istringstream lines(ReadAll(p));
    for (std::string line; std::getline(lines, line);) overrides.push_back(line);
    try {
      ParseScenario(scenario, "builtin:s1-paper", overrides);
    } catch (const ConfigError&) {
    }
  }
}

TEST(FuzzRegressions, RunResult) {
  for (const fs::path& p : Inputs("run_result")) {
    const nlohmann::json json = nlohmann::json::parse(ReadAll(p), nullptr, false);
    if (json.is_discarded()) continue;
    try {
      io::RunRecordFromJson(json);
    } catch (const std::runtime_error&) {
    }
  }
}

// The first finding (issue 18): a design's cells were read through a reference to a temporary of
// yaml-cpp's iterator (stack-use-after-scope). The design must come out whole.
TEST(FuzzRegressions, DesignCellsAreReadFromLiveNodes) {
  const ExperimentPlan plan =
      ParseExperiment(ReadAll("fuzz/regressions/experiment_reader/design-cells-dangling-node.yaml"),
                      "design.yaml", ".");
  ASSERT_EQ(plan.studies.size(), 1u);
  ASSERT_TRUE(plan.studies[0].design.has_value());
  const FactorialDesign& design = *plan.studies[0].design;
  ASSERT_EQ(design.factors.size(), 1u);
  EXPECT_EQ(design.factors[0].levels, (std::vector<std::string>{"low", "high"}));
  EXPECT_EQ(design.cells, (std::vector<std::vector<std::size_t>>{{0}, {1}}));
  EXPECT_EQ(design.gain_from, "a");
  EXPECT_EQ(design.gain_to, "b");
}

}  // namespace
}  // namespace rotorlab
