// Every file under tests/config/bad/ must be rejected with a message that names the file, the line
// and the key, and says why (docs/scenario-format.md, "Errors").

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "rotorlab/config/scenario_reader.h"

namespace rotorlab {
namespace {

struct BadCase {
  const char* file;      // under tests/config/bad/, without .yaml
  int line;              // 0: the message has no line
  const char* key;       // "": the message has no key
  const char* fragment;  // must appear in the reason
};

// Tests run with the repository root as the working directory.
std::string BadPath(const char* name) {
  return std::string("tests/config/bad/") + name + ".yaml";
}

const std::vector<BadCase>& Cases() {
  static const std::vector<BadCase> kCases = {
      {"unknown_top_key", 4, "horizn_s", "unknown key; valid keys at the top level: name, "},
      {"unknown_nested_key", 4, "airframe.mass",
       "unknown key; valid keys in airframe: preset, mass_kg"},
      {"wrong_type_string", 2, "horizon_s", "expected a number, got 'long'"},
      {"wrong_type_scalar_for_list", 4, "initial.position_m",
       "expected a list of 3 numbers, got '3'"},
      {"nan", 4, "trajectory.radius_m", ".nan must be finite"},
      {"inf", 3, "airframe.mass_kg", ".inf must be finite"},
      {"negative_mass", 5, "airframe.mass_kg", "-1 must be in (0, 1000]"},
      {"inertia_triangle", 3, "airframe.inertia_kgm2", "triangle inequality"},
      {"zero_radius", 5, "trajectory.radius_m", "0 must be in (0, inf)"},
      {"unknown_trajectory_type", 3, "trajectory.type",
       "unknown trajectory type 'spiral'; valid types: helix, circle, diamond, hover, lemniscate"},
      {"unknown_disturbance_type", 4, "disturbances[1].type",
       "unknown disturbance type 'hurricane'; valid types: paper_random, paper_random_strong, "
       "paper_random_yaw, wind, step_force, payload, rotor_loss, parameter_mismatch, gps_outage, "
       "accel_bias_step"},
      {"unknown_controller", 3, "controller.name",
       "unknown controller 'smcx'; valid names: smc, fsmc, dlsdf"},
      {"unknown_airframe_preset", 2, "airframe",
       "unknown airframe preset 'heavy'; valid presets: paper, realistic"},
      {"vector_wrong_length", 3, "trajectory.center_m",
       "expected a list of 3 numbers, got a list of 2"},
      {"empty", 0, "", "empty scenario file"},
      {"comments_only", 0, "", "empty scenario file"},
      {"truncated", 3, "", "YAML syntax error: end of map flow not found"},
      {"syntax_error", 3, "", "YAML syntax error: "},
      {"negative_seed", 2, "seed", "must be a non-negative integer, got -3"},
      {"non_integer_seed", 2, "seed",
       "expected a decimal integer from 0 to 18446744073709551615, got '1.5'"},
      {"rates_not_dividing", 4, "rates.inner_hz", "300 must divide physics_hz = 1000 exactly"},
      {"rotor_index", 4, "disturbances[0].rotor", "5 must be in [1, 4]"},
      {"duplicate_key", 3, "horizon_s", "duplicate key (first given on line 2)"},
      {"bool_not_true_false", 3, "plant.motor_lag", "expected true or false, got 'yes'"},
      {"unknown_enum_value", 2, "plant.model", "unknown value 'exact'; valid values: full, design"},
      {"quoted_number", 3, "airframe.mass_kg", "expected a number, got '2.5'"},
      {"top_level_list", 1, "", "the top level must be a mapping of keys, got a list"},
      {"two_documents", 3, "", "more than one YAML document"},
      {"disturbances_not_list", 2, "disturbances",
       "expected a list of disturbances, got a mapping"},
      {"missing_trajectory_type", 2, "trajectory", "missing required key 'type'"},
      {"wrong_key_for_kind", 4, "disturbances[0].mean_mps2",
       "unknown key; valid keys for a wind disturbance: type, start_s, mean_wind_mps,"},
      {"unknown_turbulence", 4, "disturbances[0].turbulence",
       "unknown value 'strong'; valid values: none, dryden"},
      {"negative_horizon", 2, "horizon_s", "-5 must be in (0, 100000]"},
      {"release_before_start", 5, "disturbances[0].release_s", "10 must be > start_s (40)"},
      {"number_overflow", 2, "horizon_s", "1e999 must be finite"},
      {"list_for_string", 1, "name", "expected a string, got a list"},
  };
  return kCases;
}

class BadScenarioTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenarioTest, RejectedWithFileLineKeyAndReason) {
  const BadCase& c = GetParam();
  const std::string path = BadPath(c.file);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  try {
    LoadScenarioFile(path);
    FAIL() << path << " was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    std::string prefix = path;
    if (c.line > 0) prefix += ":" + std::to_string(c.line);
    prefix += ": ";
    if (*c.key != '\0') prefix += std::string(c.key) + ": ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << "expected prefix '" << prefix << "' in: " << what;
    EXPECT_NE(what.find(c.fragment), std::string::npos)
        << "expected '" << c.fragment << "' in: " << what;
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), c.line);
    EXPECT_EQ(e.key(), c.key);
    EXPECT_EQ(what.find('\n'), std::string::npos) << "what() must be one line: " << what;
    ASSERT_FALSE(e.messages().empty());
    EXPECT_EQ(e.messages().front(), what);
  }
}

INSTANTIATE_TEST_SUITE_P(AllBadFiles, BadScenarioTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<BadCase>& param_info) {
                           return std::string(param_info.param.file);
                         });

// Every file in the folder has a case, so a new bad file cannot go unchecked.
TEST(BadScenarioFolder, EveryFileHasACase) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator("tests/config/bad")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string stem = entry.path().stem().string();
    bool found = false;
    for (const auto& c : Cases()) found |= stem == c.file;
    EXPECT_TRUE(found) << entry.path() << " has no entry in Cases()";
  }
  EXPECT_EQ(files, Cases().size());
  EXPECT_GE(files, 15u);
}

TEST(BadScenarioFile, MissingFileSaysCannotRead) {
  try {
    LoadScenarioFile("tests/config/bad/does_not_exist.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "tests/config/bad/does_not_exist.yaml: cannot read: No such file or directory");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.key(), "");
  }
}

TEST(BadScenarioFile, DirectorySaysCannotRead) {
  try {
    LoadScenarioFile("tests/config/bad");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("tests/config/bad: cannot read: ", 0), 0u) << e.what();
  }
}

// Validation problems are all reported in messages(), each with its own line.
TEST(BadScenarioFile, AllValidationProblemsAreListed) {
  const std::string text =
      "name: two-problems\n"
      "horizon_s: -1\n"
      "airframe:\n"
      "  mass_kg: 0\n";
  try {
    ParseScenario(text, "two.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "two.yaml:2: horizon_s: -1 must be in (0, 100000]");
    ASSERT_GE(e.messages().size(), 2u);
    EXPECT_EQ(e.messages()[0], e.what());
    EXPECT_EQ(e.messages()[1], "two.yaml:4: airframe.mass_kg: 0 must be in (0, 1000]");
  }
}

}  // namespace
}  // namespace rotorlab
