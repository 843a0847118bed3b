// The built-in scenarios and experiments (builtin.h) are exactly the files in scenarios/ and
// experiments/: a file that rotorlab/config/CMakeLists.txt does not list, a listed file that is
// gone, or text that no longer matches the file fails here.

#include "rotorlab/config/builtin.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rotorlab/config/scenario_reader.h"

namespace rotorlab {
namespace {

// Tests run with the repository root as the working directory.
std::vector<std::filesystem::path> YamlFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every file is embedded under its stem with its exact text, and nothing else is.
void ExpectEmbedsDirectory(const std::filesystem::path& dir, std::span<const BuiltinText> table,
                           const BuiltinText* (*find)(std::string_view)) {
  const auto files = YamlFiles(dir);
  ASSERT_FALSE(files.empty()) << dir << " not found (run from the repository root)";
  for (const auto& file : files) {
    const std::string stem = file.stem().string();
    const BuiltinText* builtin = find(stem);
    ASSERT_NE(builtin, nullptr) << file << " is not embedded: add '" << stem
                                << "' to its list in rotorlab/config/CMakeLists.txt";
    EXPECT_EQ(builtin->name, stem);
    EXPECT_EQ(builtin->yaml, ReadFile(file)) << file << " differs from its embedded text";
  }
  EXPECT_EQ(table.size(), files.size()) << "an embedded entry has no file in " << dir;
}

TEST(Builtin, EmbedsEveryScenarioFile) {
  ExpectEmbedsDirectory("scenarios", BuiltinScenarios(), &FindBuiltinScenario);
}

TEST(Builtin, EmbedsEveryExperimentFile) {
  ExpectEmbedsDirectory("experiments", BuiltinExperiments(), &FindBuiltinExperiment);
}

TEST(Builtin, TablesAreSortedByName) {
  for (const auto table : {BuiltinScenarios(), BuiltinExperiments()}) {
    ASSERT_FALSE(table.empty());
    EXPECT_TRUE(
        std::is_sorted(table.begin(), table.end(),
                       [](const BuiltinText& a, const BuiltinText& b) { return a.name < b.name; }));
  }
}

TEST(Builtin, ShipsTheSpecScenariosAndReproduce) {
  for (const char* name : {"s0-nominal", "s1-paper", "s1-strong", "s2-wind", "s3-payload",
                           "s4-rotor-loss", "s5-circle", "s6-diamond", "s7-step"}) {
    EXPECT_NE(FindBuiltinScenario(name), nullptr) << name;
  }
  EXPECT_NE(FindBuiltinExperiment("reproduce"), nullptr);
}

TEST(Builtin, UnknownNamesAreNotFound) {
  EXPECT_EQ(FindBuiltinScenario("s9-nothing"), nullptr);
  EXPECT_EQ(FindBuiltinScenario(""), nullptr);
  EXPECT_EQ(FindBuiltinScenario("s1-paper.yaml"), nullptr);
  EXPECT_EQ(FindBuiltinExperiment("s1-paper"), nullptr);  // the tables are separate
}

// The embedded text is a usable scenario (a delimiter or escaping mistake would corrupt it).
TEST(Builtin, EmbeddedScenariosParseLikeTheirFiles) {
  for (const BuiltinText& builtin : BuiltinScenarios()) {
    SCOPED_TRACE(std::string(builtin.name));
    const ScenarioParams from_text = ParseScenario(builtin.yaml, builtin.name);
    EXPECT_EQ(from_text.name, builtin.name);
    EXPECT_EQ(DumpScenarioYaml(from_text),
              DumpScenarioYaml(LoadScenarioFile(fmt::format("scenarios/{}.yaml", builtin.name))));
  }
}

}  // namespace
}  // namespace rotorlab
