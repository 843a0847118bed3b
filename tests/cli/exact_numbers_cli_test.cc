// Issue 18 §7, exact numbers: every integer option of every command is decimal digits only, in its
// documented range, else exit 2 with one line naming the option and the range (README
// "The command line"); seeds span the whole unsigned 64-bit range and `--seed N` equals `--set
// seed=N`. Also: an unknown command is named, with the list of commands.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace rotorlab::cli_test {
namespace {

class ExactNumbersCli : public CliTest {};

constexpr const char* kMax64 = "18446744073709551615";

TEST_F(ExactNumbersCli, SeedTakesTheWholeUnsigned64BitRangeAsSetSeedDoes) {
  // The random disturbance from t = 0, so the seed shapes the run.
  const std::string base =
      "simulate scenarios/s1-paper.yaml --set horizon_s=0.5 --set disturbances.0.start_s=0 ";
  const fs::path a = dir_ / "a", b = dir_ / "b";
  const Result flag = Run(base + "--seed " + kMax64 + " --out " + a.string());
  ASSERT_EQ(flag.exit_code, 0) << flag.err;
  const Result set = Run(base + "--set seed=" + kMax64 + " --out " + b.string());
  ASSERT_EQ(set.exit_code, 0) << set.err;
  // It used to be clamped to 2^63 - 1, and so differ from --set seed=.
  const auto summary = nlohmann::json::parse(ReadFile(a / "summary.json"));
  EXPECT_EQ(summary["seed"].get<std::uint64_t>(), 18446744073709551615u);
  EXPECT_EQ(ReadFile(a / "log.csv"), ReadFile(b / "log.csv"));
  const auto other = nlohmann::json::parse(ReadFile(b / "summary.json"));
  EXPECT_EQ(other["seed"].get<std::uint64_t>(), 18446744073709551615u);
  EXPECT_EQ(summary["metrics"], other["metrics"]);
  // A different seed gives a different run (so the comparison above can fail).
  const fs::path c = dir_ / "c";
  ASSERT_EQ(Run(base + "--seed 9223372036854775807 --out " + c.string()).exit_code, 0);
  EXPECT_NE(ReadFile(a / "log.csv"), ReadFile(c / "log.csv"));
}

TEST_F(ExactNumbersCli, SeedRefusesHexSignsFractionsAndOverflow) {
  const fs::path out = dir_ / "out";
  const std::string syntax = "' is not a decimal integer from 0 to 18446744073709551615\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0x10", "--seed: '0x10" + syntax},
      {"-1", "--seed: -1 is out of range: valid values are 0 to 18446744073709551615\n"},
      {"+3", "--seed: '+3" + syntax},
      {"1.5", "--seed: '1.5" + syntax},
      {"1e3", "--seed: '1e3" + syntax},
      {"18446744073709551616",
       "--seed: 18446744073709551616 is out of range: valid values are 0 to "
       "18446744073709551615\n"},
      {"99999999999999999999999",
       "--seed: 99999999999999999999999 is out of range: valid values are 0 to "
       "18446744073709551615\n"},
  };
  for (const auto& [value, expected] : cases) {
    const Result r =
        Run("simulate scenarios/s7-step.yaml --seed " + value + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << value << "\n" << r.err;
    EXPECT_EQ(r.err, expected) << value;
    EXPECT_FALSE(fs::exists(out)) << value;
  }
  // The same rules in a scenario file and in --set.
  const Result set = Run("simulate scenarios/s7-step.yaml --set seed=0x10 --out " + out.string());
  EXPECT_EQ(set.exit_code, 2);
  EXPECT_EQ(set.err,
            "--set: seed: expected a decimal integer from 0 to 18446744073709551615, got '0x10'\n");
  const Result over =
      Run("simulate scenarios/s7-step.yaml --set seed=18446744073709551616 --out " + out.string());
  EXPECT_EQ(over.exit_code, 2);
  EXPECT_EQ(over.err,
            "--set: seed: integer 18446744073709551616 out of range [0, 18446744073709551615]\n");
}

// Every integer option of every command, with the values CLI11 used to accept or wrap.
TEST_F(ExactNumbersCli, EveryIntegerOptionIsExactAndNamed) {
  const fs::path exp = Write("exp.yaml", "name: e\nscenarios: [s7-step]\ncontrollers: [smc]\n");
  const fs::path tune_exp =
      Write("tune.yaml",
            "name: t\nseeds: [1]\nscenarios: [s7-step]\ncontrollers:\n  - {label: smc-detuned, "
            "controller: smc}\n");
  const std::string out = " --out " + (dir_ / "out").string();
  const std::string tune = "tune " + tune_exp.string() +
                           " --controller smc-detuned --param controller.x.lambda=0.05:3"
                           " --objective ise_pos" +
                           out;
  struct Case {
    std::string command;  // with the option's placeholder VALUE
    std::string option;
    std::string range;  // "from A to B"
  };
  const std::string max_int = "2147483647";
  const std::vector<Case> cases = {
      {"simulate scenarios/s7-step.yaml" + out + " --seed VALUE", "--seed",
       "0 to 18446744073709551615"},
      {"run " + exp.string() + out + " --seeds VALUE", "--seeds", "1 to " + max_int},
      {"run " + exp.string() + out + " --jobs VALUE", "--jobs", "0 to " + max_int},
      {"reproduce" + out + " --seeds VALUE", "--seeds", "1 to " + max_int},
      {"reproduce" + out + " --jobs VALUE", "--jobs", "0 to " + max_int},
      {"sweep " + exp.string() + out + " --seeds VALUE", "--seeds", "1 to " + max_int},
      {"sweep " + exp.string() + out + " --seeds 2 --jobs VALUE", "--jobs", "0 to " + max_int},
      {"report " + (dir_ / "none").string() + " --jobs VALUE", "--jobs", "0 to " + max_int},
      {tune + " --budget VALUE", "--budget", "1 to 1000000"},
      {tune + " --optimizer-seed VALUE", "--optimizer-seed", "0 to 18446744073709551615"},
      {tune + " --seeds VALUE", "--seeds", "1 to " + max_int},
      {tune + " --holdout VALUE", "--holdout", "1 to 100000"},
      {tune + " --jobs VALUE", "--jobs", "0 to " + max_int},
  };
  for (const Case& c : cases) {
    for (const std::string value : {"-1", "0x10", "2.5", "7x", "99999999999999999999999"}) {
      std::string command = c.command;
      command.replace(command.find("VALUE"), 5, value);
      const Result r = Run(command);
      EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
      EXPECT_EQ(Lines(r.err), 1) << command << "\n" << r.err;
      const bool out_of_range = value.starts_with("9999") || value.starts_with("-");
      const std::string expected =
          out_of_range
              ? c.option + ": " + value + " is out of range: valid values are " + c.range + "\n"
              : c.option + ": '" + value + "' is not a decimal integer from " +
                    c.range.substr(0, c.range.find(' ')) + " to " +
                    c.range.substr(c.range.rfind(' ') + 1) + "\n";
      EXPECT_EQ(r.err, expected) << command;
      EXPECT_FALSE(fs::exists(dir_ / "out")) << command;
    }
  }
}

TEST_F(ExactNumbersCli, UnknownCommandIsNamedWithTheCommands) {
  const Result r = Run("bogus --out x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("rotorlab: unknown command 'bogus'; commands: list, describe, validate, "
                        "simulate, ",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find("tune"), std::string::npos) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  const Result none = Run("");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.err.rfind("rotorlab: a command is required; commands: list, describe, ", 0), 0u)
      << none.err;
  // Options before the command and --plugin's PATH are not the command.
  const Result help = Run("--help");
  EXPECT_EQ(help.exit_code, 0) << help.err;
}

// Issue 18 §4 at the command line: a device or FIFO as the scenario is refused at once.
TEST_F(ExactNumbersCli, DeviceAsScenarioIsRefusedAtOnce) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero on this machine";
  const Result r = Run("simulate /dev/zero --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "/dev/zero: cannot read: is a character device, not a regular file\n");
}

}  // namespace
}  // namespace rotorlab::cli_test
