// Runs build/bin/rotorlab as a user would and checks exit codes, stderr and the files it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.h"

namespace fs = std::filesystem;

namespace {

using rotorlab::cli_test::Lines;
using rotorlab::cli_test::ReadFile;
using rotorlab::cli_test::Result;

class Cli : public rotorlab::cli_test::CliTest {};

TEST_F(Cli, Version) {
  const Result r = Run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("rotorlab 0."), std::string::npos) << r.out;
}

TEST_F(Cli, ListEverySection) {
  const Result r = Run("list");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s :
       {"airframes:", "trajectories:", "disturbances:", "controllers:", "paper", "realistic",
        "helix", "diamond", "lemniscate", "paper_random", "wind", "rotor_loss", "pd"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  }
  const Result c = Run("list controllers");
  EXPECT_EQ(c.exit_code, 0);
  EXPECT_EQ(c.out.find("trajectories:"), std::string::npos);
  EXPECT_EQ(Run("list bogus").exit_code, 2);
  // Users do not have the specification: what the CLI prints cites docs/model.md (issue 16).
  const Result all = Run("list scenarios");
  const Result fll = Run("export-fll --controller fsmc");
  const Result scenario = Run("describe scenario");
  const Result dlsdf = Run("describe controller dlsdf");
  const Result hover = Run("describe trajectory hover");
  EXPECT_EQ(scenario.exit_code, 0);
  EXPECT_NE(scenario.out.find("tracking_start_s"), std::string::npos);
  for (const std::string& text : {r.out, all.out, fll.out, scenario.out, dlsdf.out, hover.out}) {
    EXPECT_EQ(text.find("spec "), std::string::npos);
    EXPECT_EQ(text.find("(spec"), std::string::npos);
  }
  EXPECT_NE(r.out.find("docs/model.md §4.1"), std::string::npos);
}

// A sliding-mode gain below the bound the disturbances imply is a warning on stderr, not an
// error (issue 16 §5): validate and analyze still succeed, and say whether an observer runs.
TEST_F(Cli, ValidateAndAnalyzeWarnWhenTheSwitchingGainIsBelowTheDisturbanceBound) {
  const Result v = Run("validate scenarios/s1-paper.yaml");
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find(": ok"), std::string::npos);
  EXPECT_NE(
      v.err.find("scenarios/s1-paper.yaml: warning: controller.x.k = 0.5 m/s^2 is below the "
                 "x-channel disturbance bound 1.7 m/s^2 (disturbances[0] paper_random: |mu| + "
                 "3 sigma = 0.5 + 3 x 0.4); its disturbance observer compensates d_hat"),
      std::string::npos)
      << v.err;
  EXPECT_EQ(Lines(v.err), 3) << v.err;  // x, y, z: D1 has no attitude part
  const Result a = Run("analyze scenarios/s1-paper.yaml");
  EXPECT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.err.find("warning: controller.z.k = 0.5 m/s^2 is below the z-channel"),
            std::string::npos)
      << a.err;
  // No disturbance (S0, the noise-free step S7), no bound.
  EXPECT_EQ(Run("validate scenarios/s0-nominal.yaml").err, "");
  EXPECT_EQ(Run("validate scenarios/s7-step.yaml").err, "");
}

TEST_F(Cli, ValidateEveryShippedScenario) {
  for (const char* s : {"s0-nominal", "s1-paper", "s1-strong", "s2-wind", "s3-payload",
                        "s4-rotor-loss", "s5-circle", "s6-diamond", "s7-step"}) {
    const Result r = Run(std::string("validate scenarios/") + s + ".yaml");
    EXPECT_EQ(r.exit_code, 0) << s << ": " << r.err;
  }
}

TEST_F(Cli, SimulateWritesLogAndSummary) {
  const fs::path out = dir_ / "run";
  const Result r =
      Run("simulate scenarios/s1-paper.yaml --seed 4 --set horizon_s=3 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = ReadFile(out / "log.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("t,x,y,z,vx,vy,vz,phi,theta,psi,p,q,r,x_ref,y_ref,z_ref,", 0), 0u);
  for (const char* c :
       {"psi_ref", "U1",     "U4",     "Omega1",   "Omega4",     "d_x",     "d_psi", "x_hat",
        "y_hat",   "z_hat",  "vx_hat", "vy_hat",   "vz_hat",     "gps_x",   "gps_y", "gps_z",
        "dhat_x",  "dhat_y", "dhat_z", "dhat_phi", "dhat_theta", "dhat_psi"}) {
    EXPECT_NE(header.find(c), std::string::npos) << c;
  }
  EXPECT_EQ(Lines(csv), 1 + 3001);  // header + 1 kHz over [0, 3] s
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["exit_status"], "completed");
  EXPECT_EQ(summary["seed"], 4);
  EXPECT_GT(summary["real_time_factor"].get<double>(), 0.0);
  EXPECT_GT(summary["wall_time_s"].get<double>(), 0.0);
  // Every metric of the table (docs/metrics.md), a number or null where undefined.
  ASSERT_TRUE(summary.contains("metrics"));
  for (const char* key : {"ise_x", "chattering_pct", "steady_state_error_m"}) {
    ASSERT_TRUE(summary["metrics"].contains(key)) << key;
    EXPECT_TRUE(summary["metrics"][key].is_number()) << key;
  }
  EXPECT_GE(summary["metrics"]["chattering_pct"].get<double>(), 0.0);
  ASSERT_TRUE(summary.contains("estimation"));
  EXPECT_TRUE(summary["estimation"].contains("state_source"));
  EXPECT_TRUE(fs::exists(out / "scenario.yaml"));
  // The resolved scenario reproduces the run byte for byte.
  const fs::path again = dir_ / "again";
  ASSERT_EQ(
      Run("simulate " + (out / "scenario.yaml").string() + " --out " + again.string()).exit_code,
      0);
  EXPECT_EQ(ReadFile(again / "log.csv"), csv);
}

TEST_F(Cli, SameSeedByteIdenticalLogDifferentSeedDifferent) {
  const std::string base = "simulate scenarios/s1-paper.yaml --set horizon_s=30 ";
  ASSERT_EQ(Run(base + "--seed 1 --out " + (dir_ / "a").string()).exit_code, 0);
  ASSERT_EQ(Run(base + "--seed 1 --out " + (dir_ / "b").string()).exit_code, 0);
  ASSERT_EQ(Run(base + "--seed 2 --out " + (dir_ / "c").string()).exit_code, 0);
  const std::string a = ReadFile(dir_ / "a/log.csv"), b = ReadFile(dir_ / "b/log.csv"),
                    c = ReadFile(dir_ / "c/log.csv");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST_F(Cli, BadInputIsOneLineExitTwoAndNoOutput) {
  struct Case {
    std::string args;
    std::string fragment;
  };
  const fs::path unknown = Write("unknown.yaml", "name: x\nbogus_key_xyz: 1\n");
  const fs::path negative =
      Write("negative.yaml", "name: x\nairframe: {preset: paper, mass_kg: -2}\n");
  const fs::path empty = Write("empty.yaml", "");
  const std::vector<Case> cases = {
      {"simulate " + unknown.string(), "bogus_key_xyz"},
      {"simulate " + negative.string(), "mass_kg"},
      {"simulate " + empty.string(), "empty"},
      {"simulate " + (dir_ / "missing.yaml").string(), "missing.yaml"},
      {"simulate scenarios/s1-paper.yaml --controller no_such_controller", "no_such_controller"},
      {"simulate scenarios/s1-paper.yaml --set airframe.mass_kg=.nan", "mass_kg"},
      {"simulate scenarios/s1-paper.yaml --set trajectory.no_such_key=1", "no_such_key"},
      {"simulate scenarios/s1-paper.yaml --seed -3", "seed"},
  };
  for (const auto& c : cases) {
    const fs::path out = dir_ / "out";
    const Result r = Run(c.args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  const Result v = Run("validate " + unknown.string());
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.err.find(unknown.string() + ":2"), std::string::npos) << v.err;
}

TEST_F(Cli, BadInputNeverDestroysEarlierResults) {
  const fs::path out = dir_ / "keep";
  ASSERT_EQ(
      Run("simulate scenarios/s7-step.yaml --set horizon_s=1 --out " + out.string()).exit_code, 0);
  const std::string before = ReadFile(out / "log.csv");
  const fs::path bad = Write("bad.yaml", "name: x\nhorizon_s: -1\n");
  EXPECT_EQ(Run("simulate " + bad.string() + " --out " + out.string()).exit_code, 2);
  EXPECT_EQ(ReadFile(out / "log.csv"), before);
}

TEST_F(Cli, DivergedRunIsAResult) {
  const fs::path out = dir_ / "div";
  // An absurd attitude gain makes the discrete inner loop unstable: the run must end cleanly.
  const Result r =
      Run("simulate scenarios/s7-step.yaml --controller pd"
          " --set controller.attitude_kp=[900000,900000,36]"
          " --set controller.attitude_kd=[9000,9000,12] --out " +
          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_EQ(summary["exit_status"], "diverged");
  EXPECT_NE(summary["divergence_reason"], "none");
  EXPECT_LT(summary["end_time_s"].get<double>(), 30.0);
}

}  // namespace

namespace {

TEST_F(Cli, ListsEveryController) {
  const Result r = Run("list controllers");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* c : {"smc", "fsmc", "dlsdf", "smc_sat", "pid", "lqr", "se3", "stsmc", "pd"}) {
    EXPECT_NE(r.out.find(std::string("  ") + c + " "), std::string::npos) << c;
  }
}

TEST_F(Cli, AnalyzeGivesTheLinearisedGainsAndTheRiccatiSolution) {
  const Result r = Run("analyze scenarios/s1-paper.yaml --controller dlsdf");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["channels"].size(), 6u);
  // Spec §7.5 (T-C7): phi K_p = 200.2, K_d = 28; x K_p = 2.55.
  EXPECT_NEAR(j["channels"][3]["linearised_kp"].get<double>(), 200.2, 1e-9);
  EXPECT_NEAR(j["channels"][3]["linearised_kd"].get<double>(), 28.0, 1e-9);
  EXPECT_NEAR(j["channels"][0]["linearised_kp"].get<double>(), 2.55, 1e-9);
  for (const auto& ch : j["channels"]) {
    for (const auto& pole : ch["poles"]) EXPECT_LT(pole[0].get<double>(), 0.0);
  }
  // Spec §8: K = [52.16, 5.216] for phi, residual tiny.
  const auto& lqr = j["attitude_lqr_surface"];
  EXPECT_NEAR(lqr["K"][0][0].get<double>(), 52.16, 1e-6);
  EXPECT_NEAR(lqr["K"][0][1].get<double>(), 5.216, 1e-6);
  EXPECT_LT(lqr["riccati_relative_residual"].get<double>(), 1e-9);
  EXPECT_EQ(Run("analyze scenarios/s1-paper.yaml --controller nope").exit_code, 2);
  // Every registered controller can be analysed.
  for (const char* c : {"smc", "fsmc", "pid", "lqr", "se3", "stsmc", "pd"}) {
    const Result a = Run(std::string("analyze scenarios/s0-nominal.yaml --controller ") + c);
    EXPECT_EQ(a.exit_code, 0) << c << a.err;
    EXPECT_TRUE(nlohmann::json::accept(a.out)) << c;
  }
}

TEST_F(Cli, ExportFllWritesTheRuleBase) {
  const Result r = Run("export-fll --controller fsmc");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Engine:"), std::string::npos);
  int rules = 0;
  for (std::size_t pos = 0; (pos = r.out.find("rule: if", pos)) != std::string::npos; ++pos)
    ++rules;
  EXPECT_EQ(rules, 49);
  const fs::path out = dir_ / "dlsdf.fll";
  const Result d = Run("export-fll --controller dlsdf --channel roll --out " + out.string());
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const std::string text = ReadFile(out);
  EXPECT_NE(text.find("# channel roll: lambda=10"), std::string::npos) << text;
  EXPECT_EQ(Run("export-fll --controller dlsdf --channel q").exit_code, 2);
  EXPECT_EQ(Run("export-fll --controller pid").exit_code, 2);
}

}  // namespace
