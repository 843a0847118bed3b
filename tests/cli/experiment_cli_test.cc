// `rotorlab run` and `rotorlab reproduce` as a user runs them: outputs, determinism across --jobs,
// interruption and --resume, bad input, and the ordering of docs/model.md §15.3 in a short
// reproduction.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.h"

namespace fs = std::filesystem;

extern char** environ;

namespace {

using rotorlab::cli_test::CountFiles;
using rotorlab::cli_test::Lines;
using rotorlab::cli_test::ReadFile;
using rotorlab::cli_test::Result;

class ExperimentCli : public rotorlab::cli_test::CliTest {
 protected:
  // A small experiment: the step scenario (noise-free) and S1 shortened, two controllers, seeds.
  fs::path SmallExperiment(int seeds, double horizon_s) {
    return Write("exp.yaml",
                 "name: small\n"
                 "description: \"two scenarios, two controllers\"\n"
                 "seeds: {first: 1, count: " +
                     std::to_string(seeds) +
                     "}\n"
                     "baseline: fsmc\n"
                     "set: [horizon_s=" +
                     std::to_string(horizon_s) +
                     ", rates.log_hz=100]\n"
                     "scenarios: [s1-paper, s7-step]\n"
                     "controllers: [fsmc, dlsdf]\n");
  }
};

// A tuned study (docs/experiment-format.md "Tuned studies") and a factorial design: the tuning
// runs first on its training seeds, writes tuned/, the runs use the tuned gains, and the summaries
// carry the findings, the design's attribution and the tuning.
TEST_F(ExperimentCli, TunedStudyAndDesignGiveFindings) {
  const fs::path exp = Write(
      "tuned.yaml",
      "name: tuned\n"
      "seeds: [1, 2]\n"
      "set: [horizon_s=12, rates.log_hz=100, metrics.tracking_start_s=4]\n"
      "studies:\n"
      "  - name: t\n"
      "    scenarios: [s1-paper]\n"
      "    controllers:\n"
      "      - {label: smc-t, controller: smc, set: [estimation.observer.kind=eso]}\n"
      "      - {label: dlsdf-t, controller: dlsdf}\n"
      "    tuning:\n"
      "      objective: mean(rmse_pos_tracking_m)\n"
      "      budget: 12\n"
      "      seeds: [7]\n"
      "      params: {smc-t: [controller.x.k=0.1:2], dlsdf-t: [controller.x.k=0.1:2]}\n"
      "  - name: x\n"
      "    scenarios: [s1-paper]\n"
      "    controllers:\n"
      "      - {label: smc-do, controller: smc, set: [estimation.observer.kind=eso]}\n"
      "      - {label: fsmc-do, controller: fsmc, set: [estimation.observer.kind=eso]}\n"
      "  - name: d\n"
      "    scenarios: [s1-paper]\n"
      "    controllers: [smc, fsmc, smc-do, fsmc-do]\n"
      "    design:\n"
      "      factors: [{name: law, levels: [sign, fuzzy]}, {name: obs, levels: [none, eso]}]\n"
      "      cells: {smc: [sign, none], fsmc: [fuzzy, none], smc-do: [sign, eso], fsmc-do: "
      "[fuzzy, eso]}\n"
      "      gain: {from: smc, to: fsmc-do}\n");
  const fs::path out = dir_ / "out";
  const Result r = Run("run " + exp.string() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"tuned/smc-t.yaml", "tuned/dlsdf-t.yaml", "tuned/smc-t-history.csv", "tuned/tuning.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  const nlohmann::json& tuning = summary["studies"][0]["tuning"];
  ASSERT_TRUE(tuning.is_object());
  EXPECT_TRUE(tuning["done"].get<bool>());
  const double k = tuning["controllers"]["smc-t"]["tuned"]["controller.x.k"].get<double>();
  EXPECT_GE(k, 0.1);
  EXPECT_LE(k, 2.0);
  // The runs used the tuned value (the resolved scenario of the run folder).
  EXPECT_NE(
      ReadFile(out / "runs/s1-paper/smc-t/seed-1/scenario.yaml").find(fmt::format("k: {}", k)),
      std::string::npos);
  std::size_t pairs = 0, attributions = 0;
  for (const auto& f : summary["findings"]) {
    EXPECT_TRUE(f.contains("ci95") && f.contains("verdict") && f.contains("mean_diff"));
    pairs += f["kind"] == "pair" ? 1 : 0;
    attributions += f["kind"] == "attribution" ? 1 : 0;
  }
  EXPECT_GT(pairs, 0u);
  EXPECT_GT(attributions, 0u);
  EXPECT_TRUE(summary["studies"][1]["comparability"].contains("controller.name"));
  for (const auto& g : summary["groups"]) {
    const auto& t = g["timing"];
    EXPECT_EQ(t["method"], "replay");
    EXPECT_LE(t["controller_compute_median_us"].get<double>(),
              t["controller_compute_p99_us"].get<double>());
  }
  const std::string md = ReadFile(out / "summary.md");
  EXPECT_NE(md.find("**Findings** (paired by seed"), std::string::npos);
  EXPECT_NE(md.find("**Attribution**"), std::string::npos);
  EXPECT_NE(md.find("**Tuning**"), std::string::npos);
  EXPECT_NE(md.find("## Differences from the paper"), std::string::npos);
  EXPECT_NE(md.find("Switching gain below the disturbance bound"), std::string::npos);
  // --resume reads the tuned values back (same config hash) instead of searching again.
  const Result again = Run("run " + exp.string() + " --out " + out.string() + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("tuned values read back"), std::string::npos) << again.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(out / "summary.json"))["findings"], summary["findings"]);
  // A sweep refuses a tuned study.
  const Result s = Run("sweep " + exp.string() + " --seeds 1 --out " + (dir_ / "sw").string());
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("tunes its controllers"), std::string::npos) << s.err;
}

TEST_F(ExperimentCli, RunWritesEveryOutput) {
  const fs::path exp = SmallExperiment(2, 30.0);
  const fs::path out = dir_ / "out";
  const Result r = Run("run " + exp.string() + " --out " + out.string() + " --jobs 2 --logs");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"metrics.csv", "summary.json", "summary.md", "manifest.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const std::string csv = ReadFile(out / "metrics.csv");
  EXPECT_EQ(Lines(csv), 1 + 2 * 2 * 2);  // header + scenarios x controllers x seeds
  EXPECT_EQ(csv.rfind("index,scenario,controller,seed,exit_status,", 0), 0u);
  for (const char* m : {"ise_x", "chattering_pct", "steady_state_error_m"}) {
    EXPECT_NE(csv.substr(0, csv.find('\n')).find(m), std::string::npos) << m;
  }
  EXPECT_EQ(CountFiles(out / "runs", "result.json"), 8);
  EXPECT_EQ(CountFiles(out / "runs", "log.csv"), 8);
  EXPECT_TRUE(fs::exists(out / "runs" / "s1-paper" / "dlsdf" / "seed-2" / "result.json"));

  const auto manifest = nlohmann::json::parse(ReadFile(out / "manifest.json"));
  EXPECT_EQ(manifest["status"], "complete");
  EXPECT_EQ(manifest["runs_done"], 8);
  for (const char* key : {"git", "config_hash", "seeds", "compiler", "cxx_flags", "build_type",
                          "started_utc", "ended_utc", "machine"}) {
    EXPECT_TRUE(manifest.contains(key)) << key;
  }
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  EXPECT_TRUE(summary.is_object());
  const std::string md = ReadFile(out / "summary.md");
  EXPECT_NE(md.find("s1-paper"), std::string::npos);
  EXPECT_NE(md.find("dlsdf"), std::string::npos);
}

// Progress on stderr: one line per finished scenario when stderr is not a terminal, a redrawn bar
// with ETA on a terminal (faked with script(1)), nothing with --quiet.
TEST_F(ExperimentCli, ProgressLinesBarAndQuiet) {
  const fs::path exp = SmallExperiment(2, 5.0);
  const Result lines = Run("run " + exp.string() + " --jobs 1 --out " + (dir_ / "a").string());
  ASSERT_EQ(lines.exit_code, 0) << lines.err;
  EXPECT_NE(lines.err.find("s1-paper: 4 runs done"), std::string::npos) << lines.err;
  EXPECT_NE(lines.err.find("s7-step: 4 runs done (8/8 in all"), std::string::npos) << lines.err;
  EXPECT_EQ(lines.err.find("ETA"), std::string::npos) << lines.err;

  const Result quiet =
      Run("run " + exp.string() + " --jobs 1 --quiet --out " + (dir_ / "b").string());
  ASSERT_EQ(quiet.exit_code, 0);
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  EXPECT_TRUE(quiet.out.empty()) << quiet.out;

  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  const fs::path tty_out = dir_ / "tty.txt";
  const std::string cmd = "script -qec \"" + std::string(ROTORLAB_CLI) + " run " + exp.string() +
                          " --jobs 1 --out " + (dir_ / "c").string() + "\" /dev/null > " +
                          tty_out.string() + " 2>&1 </dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string tty = ReadFile(tty_out);
  EXPECT_NE(tty.find("\r["), std::string::npos) << tty;  // redrawn in place
  EXPECT_NE(tty.find("8/8 runs"), std::string::npos) << tty;
  EXPECT_NE(tty.find("ETA"), std::string::npos) << tty;
}

TEST_F(ExperimentCli, JobsDoNotChangeTheResults) {
  const fs::path exp = SmallExperiment(3, 20.0);
  ASSERT_EQ(
      Run("run " + exp.string() + " --quiet --jobs 1 --out " + (dir_ / "j1").string()).exit_code,
      0);
  ASSERT_EQ(
      Run("run " + exp.string() + " --quiet --jobs 2 --out " + (dir_ / "j2").string()).exit_code,
      0);
  const std::string a = ReadFile(dir_ / "j1" / "metrics.csv");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, ReadFile(dir_ / "j2" / "metrics.csv"));
}

// Interrupt with SIGINT once a few runs are done; --resume then finishes with the same metrics.csv
// as an uninterrupted run.
TEST_F(ExperimentCli, InterruptedThenResumedEqualsUninterrupted) {
  const fs::path exp = SmallExperiment(12, 30.0);  // 48 runs
  const fs::path full = dir_ / "full", cut = dir_ / "cut";
  ASSERT_EQ(Run("run " + exp.string() + " --quiet --jobs 1 --out " + full.string()).exit_code, 0);

  const std::string cli = ROTORLAB_CLI;
  std::vector<std::string> args = {cli,      "run", exp.string(), "--quiet",
                                   "--jobs", "1",   "--out",      cut.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, cli.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (CountFiles(cut / "runs", "result.json") < 3 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const int done = CountFiles(cut / "runs", "result.json");
  if (WEXITSTATUS(status) == 130) {
    EXPECT_LT(done, 48);
    EXPECT_GE(done, 3);
    EXPECT_FALSE(fs::exists(cut / "metrics.csv"));  // only complete experiments are summarised
    const auto manifest = nlohmann::json::parse(ReadFile(cut / "manifest.json"));
    EXPECT_EQ(manifest["status"], "interrupted");
  } else {
    // The machine finished all 48 runs before the signal landed; the resume below still checks
    // that a complete folder resumes to the same file.
    EXPECT_EQ(WEXITSTATUS(status), 0);
  }
  // Without --resume the folder is refused, so nothing is lost.
  const Result refused = Run("run " + exp.string() + " --quiet --out " + cut.string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;

  const Result resumed = Run("run " + exp.string() + " --quiet --resume --out " + cut.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(ReadFile(cut / "metrics.csv"), ReadFile(full / "metrics.csv"));
  const auto manifest = nlohmann::json::parse(ReadFile(cut / "manifest.json"));
  EXPECT_EQ(manifest["status"], "complete");
  EXPECT_EQ(manifest["runs_resumed"].get<int>(), done);
}

TEST_F(ExperimentCli, ResumeRefusesAChangedExperiment) {
  const fs::path exp = SmallExperiment(1, 10.0);
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Run("run " + exp.string() + " --quiet --out " + out.string()).exit_code, 0);
  const Result r =
      Run("run " + exp.string() + " --quiet --resume --set horizon_s=11 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("config hash"), std::string::npos) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  // --overwrite replaces it.
  EXPECT_EQ(
      Run("run " + exp.string() + " --quiet --overwrite --set horizon_s=11 --out " + out.string())
          .exit_code,
      0);
}

TEST_F(ExperimentCli, BadInputIsOneLineAndExitTwo) {
  const fs::path out = dir_ / "out";
  for (const std::string& args :
       {std::string("run ") + (dir_ / "missing.yaml").string() + " --out " + out.string(),
        "run " + SmallExperiment(1, 10.0).string() + " --seeds 0 --out " + out.string(),
        "run " + SmallExperiment(1, 10.0).string() + " --set horizon_s=-1 --out " + out.string(),
        "run " +
            Write("bad.yaml", "name: x\nscenarios: [s1-paper]\ncontrollers: [nope]\n").string() +
            " --out " + out.string()}) {
    const Result r = Run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out / "manifest.json")) << args;
  }
}

// `reproduce --seeds 2` on a 40-s horizon: the ordering of docs/model.md §15.3 on S1 (the presets).
TEST_F(ExperimentCli, ReproduceShowsThePaperOrdering) {
  const fs::path out = dir_ / "repro";
  const Result r =
      Run("reproduce --seeds 2 --set horizon_s=40 --set rates.log_hz=500 --quiet --no-report "
          "--out " +
          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(ReadFile(out / "summary.json"));
  ASSERT_TRUE(summary.contains("groups"));
  auto metric = [&](const std::string& scenario, const std::string& controller,
                    const std::string& name) -> nlohmann::json {
    for (const auto& g : summary["groups"]) {
      if (g["scenario"] == scenario && g["controller"] == controller) return g["metrics"][name];
    }
    ADD_FAILURE() << "no group " << scenario << " / " << controller;
    return nlohmann::json();
  };
  auto mean = [&](const std::string& controller, const std::string& name) {
    return metric("s1-paper", controller, name)["mean"].get<double>();
  };
  // C-FSMC deviates and stays deviated; C-DLSDF does not stay deviated and spends a small
  // fraction of FSMC's time off the path (seed 2 has one 1.7-s excursion at the onset, before the
  // LESO has converged: the note on issue 4 explains it).
  EXPECT_EQ(mean("fsmc", "remains_deviated"), 1.0);
  EXPECT_EQ(mean("dlsdf", "remains_deviated"), 0.0);
  EXPECT_LT(mean("dlsdf", "deviated_time_s"), 0.2 * mean("fsmc", "deviated_time_s"));
  // C-SMC chatters most.
  EXPECT_GT(mean("smc", "chattering_pct"), 5.0 * mean("fsmc", "chattering_pct"));
  EXPECT_GT(mean("smc", "chattering_pct"), 5.0 * mean("dlsdf", "chattering_pct"));
  EXPECT_GT(mean("fsmc", "steady_state_error_m"), 2.0 * mean("dlsdf", "steady_state_error_m"));
  const std::string md = ReadFile(out / "summary.md");
  EXPECT_NE(md.find("ompar"), std::string::npos);  // the comparability section
  // Readers do not have the specification: the summaries cite docs/model.md (issue 16 §7).
  const std::string json_text = ReadFile(out / "summary.json");
  for (const std::string* text : {&md, &json_text}) {
    EXPECT_EQ(text->find("spec §"), std::string::npos);
    EXPECT_EQ(text->find("Spec §"), std::string::npos);
    EXPECT_EQ(text->find("(spec"), std::string::npos);
  }
  EXPECT_NE(md.find("docs/model.md §"), std::string::npos);
}

}  // namespace
