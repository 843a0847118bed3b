// `rotorlab tune` as a user runs it (issue 7): a deliberately detuned SMC on S7 is tuned and its
// objective falls on held-out seeds; the files it writes (history, figure, tuned controller,
// comparison experiment) are complete and `rotorlab run` accepts them, reproducing the held-out
// numbers exactly; the same seed gives the same search on 1 or 2 threads; bad --param and
// --objective get one line and exit 2 and write nothing.
//
// S7 is noise-free and has no disturbance, so every seed would give the same run and "held-out"
// would mean nothing; the experiment here turns the sensor noise on, so the seeds differ.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace fs = std::filesystem;

namespace {

using rotorlab::cli_test::Lines;
using rotorlab::cli_test::ReadFile;
using rotorlab::cli_test::Result;

// "quantity,before,after,change_pct" rows of holdout.csv -> (before, after).
std::pair<double, double> HoldoutRow(const std::string& csv, const std::string& quantity) {
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(quantity + ",", 0) != 0) continue;
    std::istringstream fields(line.substr(quantity.size() + 1));
    std::string before, after;
    std::getline(fields, before, ',');
    std::getline(fields, after, ',');
    return {std::stod(before), std::stod(after)};
  }
  ADD_FAILURE() << "no row " << quantity;
  return {0.0, 0.0};
}

double MeanIse(const nlohmann::json& summary, const std::string& controller) {
  for (const auto& g : summary["groups"]) {
    if (g["controller"] != controller) continue;
    return g["metrics"]["ise_pos"]["mean"].get<double>();
  }
  ADD_FAILURE() << "no ise_pos for " << controller;
  return 0.0;
}

class TuneCli : public rotorlab::cli_test::CliTest {
 protected:
  // lambda 0.1 in x and z (defaults 0.8 and 1): a slow, badly tracking step.
  fs::path DetunedExperiment() {
    return Write("exp.yaml",
                 "name: detuned\n"
                 "seeds: [1, 2]\n"
                 "set: [horizon_s=6, rates.log_hz=100, sensors.noise_free=false]\n"
                 "scenarios: [s7-step]\n"
                 "controllers:\n"
                 "  - {label: smc-detuned, controller: smc,\n"
                 "     set: [controller.x.lambda=0.1, controller.z.lambda=0.1]}\n");
  }
  std::string TuneArgs(const fs::path& out, int budget, const std::string& extra = "") {
    return "tune " + (dir_ / "exp.yaml").string() +
           " --controller smc-detuned --param controller.x.lambda=0.05:3"
           " --param controller.z.lambda=0.05:3 --objective 'mean(ise_pos) + 0.1*cvar(chattering)'"
           " --holdout 2 --quiet --budget " +
           std::to_string(budget) + " --out " + out.string() + " " + extra;
  }
};

TEST_F(TuneCli, TuningADetunedSmcOnS7LowersItsObjectiveOnHeldOutSeeds) {
  DetunedExperiment();
  const fs::path out = dir_ / "out";
  const Result r = Run(TuneArgs(out, 20, "--jobs 2"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"manifest.json", "history.csv", "convergence.png", "convergence.svg", "convergence.gp",
        "tuned.yaml", "experiment.yaml", "holdout.csv", "holdout.md", "scenarios/s7-step.yaml"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }

  const std::string holdout = ReadFile(out / "holdout.csv");
  const auto [before, after] = HoldoutRow(holdout, "objective");
  EXPECT_LT(after, 0.5 * before) << holdout;
  EXPECT_EQ(HoldoutRow(holdout, "failed").second, 0.0);
  for (const char* seed : {"objective[seed=3]", "objective[seed=4]"}) {
    const auto [b, a] = HoldoutRow(holdout, seed);
    EXPECT_LT(a, b) << seed;
  }

  const std::string history = ReadFile(out / "history.csv");
  EXPECT_EQ(history.rfind("evaluation,iteration,controller.x.lambda,controller.z.lambda,objective,"
                          "best_so_far,failed,failure,diverged_runs,mean(ise_pos),"
                          "cvar(chattering_pct)\n",
                          0),
            0u);
  // The first candidate is the experiment's own gains.
  EXPECT_NE(history.find("\n1,0,0.1,0.1,"), std::string::npos);
  const auto manifest = nlohmann::json::parse(ReadFile(out / "manifest.json"));
  EXPECT_EQ(manifest["status"], "complete");
  EXPECT_EQ(manifest["method"], "pio");
  EXPECT_EQ(manifest["tuning_seeds"], nlohmann::json::array({1, 2}));
  EXPECT_EQ(manifest["holdout_seeds"], nlohmann::json::array({3, 4}));
  EXPECT_EQ(Lines(history), 1 + manifest["evaluations"].get<int>());
  for (const char* key :
       {"git", "config_hash", "objective", "params", "budget", "optimizer_seed"}) {
    EXPECT_TRUE(manifest.contains(key)) << key;
  }
  EXPECT_EQ(ReadFile(out / "convergence.png").substr(1, 3), "PNG");

  // experiment.yaml reruns the held-out comparison, bit for bit.
  const Result cmp = Run("run " + (out / "experiment.yaml").string() + " --quiet --out " +
                         (dir_ / "cmp").string());
  ASSERT_EQ(cmp.exit_code, 0) << cmp.err;
  const auto summary = nlohmann::json::parse(ReadFile(dir_ / "cmp" / "summary.json"));
  EXPECT_EQ(MeanIse(summary, "smc-detuned"), HoldoutRow(holdout, "mean(ise_pos)").first);
  EXPECT_EQ(MeanIse(summary, "smc-detuned-tuned"), HoldoutRow(holdout, "mean(ise_pos)").second);

  // tuned.yaml drops into another experiment as a controller entry.
  Write("use.yaml",
        "name: use\nseeds: [3, 4]\n"
        "set: [horizon_s=6, rates.log_hz=100, sensors.noise_free=false]\n"
        "scenarios: [s7-step]\n"
        "controllers: [{file: out/tuned.yaml}]\n");
  const Result use =
      Run("run " + (dir_ / "use.yaml").string() + " --quiet --out " + (dir_ / "use").string());
  ASSERT_EQ(use.exit_code, 0) << use.err;
  const auto used = nlohmann::json::parse(ReadFile(dir_ / "use" / "summary.json"));
  EXPECT_EQ(MeanIse(used, "smc-detuned-tuned"), HoldoutRow(holdout, "mean(ise_pos)").second);
}

TEST_F(TuneCli, TheSameSeedGivesTheSameSearchOnOneThreadOrTwo) {
  DetunedExperiment();
  ASSERT_EQ(Run(TuneArgs(dir_ / "a", 12, "--jobs 1")).exit_code, 0);
  ASSERT_EQ(Run(TuneArgs(dir_ / "b", 12, "--jobs 2")).exit_code, 0);
  ASSERT_EQ(Run(TuneArgs(dir_ / "c", 12, "--jobs 2 --optimizer-seed 2")).exit_code, 0);
  EXPECT_EQ(ReadFile(dir_ / "a" / "history.csv"), ReadFile(dir_ / "b" / "history.csv"));
  EXPECT_EQ(ReadFile(dir_ / "a" / "holdout.csv"), ReadFile(dir_ / "b" / "holdout.csv"));
  EXPECT_NE(ReadFile(dir_ / "a" / "history.csv"), ReadFile(dir_ / "c" / "history.csv"));
  // A second run into a folder with results needs --overwrite.
  const Result again = Run(TuneArgs(dir_ / "a", 12));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already holds a tuning"), std::string::npos) << again.err;
  EXPECT_EQ(Run(TuneArgs(dir_ / "a", 12, "--overwrite")).exit_code, 0);
}

TEST_F(TuneCli, BadParamsAndObjectivesGetOneLineAndExitTwo) {
  DetunedExperiment();
  const std::string exp = (dir_ / "exp.yaml").string();
  const std::string out = (dir_ / "out").string();
  auto tune = [&](const std::string& param, const std::string& objective,
                  const std::string& extra = "") {
    return Run("tune " + exp + " --controller smc-detuned --param " + param + " --objective " +
               objective + " --out " + out + " " + extra);
  };
  struct Case {
    Result result;
    std::string starts;
  };
  const std::string good = "controller.x.lambda=0.05:3";
  const Case cases[] = {
      {tune("controller.x.lambda", "ise_pos"),
       "--param 'controller.x.lambda': expected dotted.key=lo:hi"},
      {tune("controller.x.lambda=3:1", "ise_pos"),
       "--param 'controller.x.lambda=3:1': the lower bound 3 must be below the upper bound 1"},
      {tune("controller.x.lambda=a:1", "ise_pos"),
       "--param 'controller.x.lambda=a:1': the lower bound 'a' is not a finite number"},
      {tune("controller.x.lambdaa=0.1:1", "ise_pos"),
       "--param controller.x.lambdaa=0.1:1: controller.x.lambdaa: unknown key; valid keys in "
       "controller.x: lambda,"},
      {tune("controller.x.lambda=0:1", "ise_pos"),
       "--param controller.x.lambda=0:1: at the lower bound 0: controller.x.lambda: 0 must be in "
       "(0, 1000]"},
      {tune(good + " --param controller.x.lambda=1:2", "ise_pos"),
       "--param 'controller.x.lambda=1:2': the key controller.x.lambda is given twice"},
      {tune(good, "'mean(ise_poss)'"),
       "--objective: column 6: unknown metric 'ise_poss'; similar metrics: ise_x,"},
      {tune(good, "'avg(ise_pos)'"),
       "--objective: column 1: unknown function 'avg'; valid "
       "functions: mean, median, sd, min, max, cvar, worst, best"},
      {tune(good, "'mean(ise_pos) +'"), "--objective: column 16: unexpected end of expression"},
      {tune(good, "'2*(mean(ise_pos)'"),
       "--objective: column 17: expected ')' to close the '(' at column 3"},
      {tune(good, "''"), "--objective: column 1: empty objective"},
      {tune(good, "ise_pos", "--method simplex"),
       "--method: unknown method 'simplex'; valid methods: pio, sbplx,"},
      {tune(good, "ise_pos", "--budget 5"),
       "--budget: 5 is below the 10 evaluations pio needs for 1 parameter"},
      {tune(good, "ise_pos", "--holdout 0"),
       "--holdout: 0 is out of range: valid values are 1 to 100000"},
      // Issue 18: -1 became 2^64-1 (--optimizer-seed) or a vector::reserve failure (--budget).
      {tune(good, "ise_pos", "--optimizer-seed -1"),
       "--optimizer-seed: -1 is out of range: valid values are 0 to 18446744073709551615"},
      {tune(good, "ise_pos", "--budget -1"),
       "--budget: -1 is out of range: valid values are 1 to 1000000"},
      {tune(good, "ise_pos", "--budget 1000001"),
       "--budget: 1000001 is out of range: valid values are 1 to 1000000"},
      {Run("tune " + exp + " --controller smc --param " + good + " --objective ise_pos --out " +
           out),
       "--controller: 'smc' is not a controller label of " + exp + "; labels: smc-detuned"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(c.result.exit_code, 2) << c.starts << "\n" << c.result.err;
    EXPECT_EQ(Lines(c.result.err), 1) << c.result.err;
    EXPECT_EQ(c.result.err.rfind(c.starts, 0), 0u) << c.result.err;
  }
  EXPECT_FALSE(fs::exists(out));  // bad input writes nothing
}

}  // namespace
