// `rotorlab sweep` and `rotorlab merge` as a user runs them (issue 7): the outputs with their grid
// columns, the same metrics.csv from --jobs 1, --jobs 2, mpirun -np 2 --mpi and two merged shards,
// --resume, and bad --grid / --shard / merge input as one line with exit code 2. A tiny
// experiment: S1 cut to 10 s (the disturbance moved into it), 2 controllers x 3 seeds x 4 points.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace fs = std::filesystem;

namespace {

using rotorlab::cli_test::CountFiles;
using rotorlab::cli_test::Lines;
using rotorlab::cli_test::ReadFile;
using rotorlab::cli_test::Result;

constexpr const char* kGrid =
    " --grid disturbances.0.start_s=2,5 --grid estimation.observer.position_bandwidth_radps=4,8";

class SweepCli : public rotorlab::cli_test::CliTest {
 protected:
  fs::path Experiment() {
    return Write("exp.yaml",
                 "name: tiny\n"
                 "seeds: [7]\n"  // --seeds replaces them
                 "baseline: fsmc\n"
                 "set: [horizon_s=10, rates.log_hz=100]\n"
                 "scenarios: [s1-paper]\n"
                 "controllers: [fsmc, dlsdf]\n");
  }

  // `rotorlab sweep` on the tiny experiment into dir_/NAME, with `extra` flags.
  Result Sweep(const std::string& name, const std::string& extra = "") {
    return Run("sweep " + Experiment().string() + " --seeds 3" + kGrid + " --quiet --out " +
               (dir_ / name).string() + " " + extra);
  }

  // The same under `mpirun -np 2 ... --mpi`, limited in time so a hang fails instead of blocking.
  // --allow-run-as-root: containers run tests as root; --oversubscribe: 2 ranks on fewer cores.
  Result MpiSweep(const std::string& name, const std::string& extra = "") {
    return RunShell(std::string("timeout 120 ") + ROTORLAB_MPIEXEC +
                        " --allow-run-as-root --oversubscribe -np 2 " + ROTORLAB_CLI + " sweep " +
                        Experiment().string() + " --seeds 3" + kGrid + " --quiet --mpi --out " +
                        (dir_ / name).string() + " " + extra,
                    "mpi");
  }

  std::string Csv(const std::string& name) { return ReadFile(dir_ / name / "metrics.csv"); }
  nlohmann::json Json(const fs::path& path) { return nlohmann::json::parse(ReadFile(path)); }
};

TEST_F(SweepCli, WritesTheRunOutputsWithTheGrid) {
  const Result r = Sweep("out", "--jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path out = dir_ / "out";
  for (const char* f :
       {"metrics.csv", "summary.json", "summary.md", "manifest.json", "plan.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const std::string csv = Csv("out");
  EXPECT_EQ(Lines(csv), 1 + 4 * 2 * 3);  // header + points x controllers x seeds
  EXPECT_EQ(csv.rfind("index,scenario,controller,seed,grid_point,disturbances.0.start_s,"
                      "estimation.observer.position_bandwidth_radps,exit_status,",
                      0),
            0u);
  // Point-major, first --grid slowest: run 18 is point 3 (5, 8), fsmc, seed 1.
  EXPECT_NE(csv.find("\n18,s1-paper,fsmc,1,3,5,8,completed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n9,s1-paper,dlsdf,1,1,2,8,"), std::string::npos) << csv;
  EXPECT_EQ(CountFiles(out / "runs", "result.json"), 24);
  EXPECT_TRUE(
      fs::exists(out / "runs" / "grid-3" / "s1-paper" / "dlsdf" / "seed-3" / "result.json"));

  const nlohmann::json summary = Json(out / "summary.json");
  ASSERT_EQ(summary["grid"]["points"].size(), 4u);
  EXPECT_EQ(summary["grid"]["points"][2]["values"], nlohmann::json({"5", "4"}));
  EXPECT_EQ(summary["groups"][0]["runs"], 12);  // pooled over the points
  EXPECT_EQ(summary["grid"]["points"][2]["groups"][0]["runs"], 3);
  const std::string md = ReadFile(out / "summary.md");
  EXPECT_NE(md.find("## Scenario `s1-paper` per grid point"), std::string::npos);
  EXPECT_NE(md.find("## All grid points pooled"), std::string::npos);
  const nlohmann::json manifest = Json(out / "manifest.json");
  EXPECT_EQ(manifest["command"], "sweep");
  EXPECT_EQ(manifest["status"], "complete");
  EXPECT_EQ(manifest["grid_points"], 4);
  EXPECT_EQ(manifest["runs_done"], 24);
  EXPECT_TRUE(manifest["shard"].is_null());

  // A grid point is the experiment with its values as --set: the same runs, the same hash.
  const Result one = Run("run " + Experiment().string() +
                         " --seeds 3 --quiet --set disturbances.0.start_s=5"
                         " --set estimation.observer.position_bandwidth_radps=4 --out " +
                         (dir_ / "point2").string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(summary["grid"]["points"][2]["config_hash"],
            Json(dir_ / "point2" / "manifest.json")["config_hash"]);
  const std::string run_csv = Csv("point2");
  std::size_t at = run_csv.find('\n') + 1;  // the first data row: fsmc, seed 1
  const std::string run_row = run_csv.substr(at, run_csv.find('\n', at) - at);
  at = csv.find("\n12,s1-paper,fsmc,1,2,5,4,") + 1;
  const std::string sweep_row = csv.substr(at, csv.find('\n', at) - at);
  // Without index and the grid fields the rows are equal.
  EXPECT_EQ(sweep_row.substr(sweep_row.find(",completed,")),
            run_row.substr(run_row.find(",completed,")));
}

// The contract: one metrics.csv whatever runs it.
TEST_F(SweepCli, JobsMpiAndMergedShardsGiveTheSameMetricsCsv) {
  ASSERT_EQ(Sweep("j1", "--jobs 1").exit_code, 0);
  const std::string reference = Csv("j1");
  ASSERT_EQ(Lines(reference), 25);

  ASSERT_EQ(Sweep("j2", "--jobs 2").exit_code, 0);
  EXPECT_EQ(Csv("j2"), reference);

  const Result mpi = MpiSweep("mpi", "--jobs 1");
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  EXPECT_EQ(Csv("mpi"), reference);
  EXPECT_EQ(Json(dir_ / "mpi" / "manifest.json")["mpi_ranks"], 2);

  const Result s1 = Sweep("s1", "--jobs 1 --shard 1/2");
  const Result s2 = Sweep("s2", "--jobs 2 --shard 2/2");
  ASSERT_EQ(s1.exit_code, 0) << s1.err;
  ASSERT_EQ(s2.exit_code, 0) << s2.err;
  EXPECT_FALSE(fs::exists(dir_ / "s1" / "metrics.csv"));  // a shard writes no table
  EXPECT_EQ(CountFiles(dir_ / "s1" / "runs", "result.json"), 12);
  const Result merged = Run("merge " + (dir_ / "s2").string() + " " + (dir_ / "s1").string() +
                            " --quiet --out " + (dir_ / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(Csv("merged"), reference);
  EXPECT_EQ(ReadFile(dir_ / "merged" / "plan.json"), ReadFile(dir_ / "j1" / "plan.json"));
  EXPECT_EQ(Json(dir_ / "merged" / "manifest.json")["config_hash"],
            Json(dir_ / "j1" / "manifest.json")["config_hash"]);
}

// A rank that fails does not leave the others waiting: rank 0 cannot write (runs/ is a file),
// records the failure and aborts every rank.
TEST_F(SweepCli, MpiFailureEndsEveryRank) {
  // A folder rotorlab marked as an experiment's (docs/experiment-output.md "Folders rotorlab
  // owns") in which runs/ is a file of someone else's: --overwrite leaves it, rank 0 cannot write.
  fs::create_directories(dir_ / "fail" / ".rotorlab");
  Write("fail/.rotorlab/mark.json",
        "{\"format\": \"rotorlab-folder-1\", \"kind\": \"experiment\", \"config_hash\": \"\"}\n");
  Write("fail/runs", "not a folder\n");
  const Result r = MpiSweep("fail", "--jobs 1 --overwrite");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.exit_code, 124) << "mpirun hung and was killed by timeout";
  EXPECT_NE(r.err.find("ends every rank"), std::string::npos) << r.err;
  EXPECT_EQ(Json(dir_ / "fail" / "manifest.json")["status"], "failed");
}

// Under MPI the other rank writes its runs' log.csv itself; rank 0 lists them in the folder's
// journal all the same, so --overwrite removes them (docs/experiment-output.md "Folders rotorlab
// owns").
TEST_F(SweepCli, OverwriteRemovesTheLogsOfEveryMpiRank) {
  const Result mpi = MpiSweep("mpi", "--jobs 1 --logs");
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  ASSERT_EQ(rotorlab::cli_test::CountFiles(dir_ / "mpi" / "runs", "log.csv"), 24);
  const Result again = Sweep("mpi", "--jobs 2 --overwrite");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(rotorlab::cli_test::CountFiles(dir_ / "mpi" / "runs", "log.csv"), 0);
  EXPECT_EQ(rotorlab::cli_test::CountFiles(dir_ / "mpi" / "runs", "result.json"), 24);
}

TEST_F(SweepCli, ResumeAfterLostRunsGivesTheSameMetricsCsv) {
  ASSERT_EQ(Sweep("full", "--jobs 2").exit_code, 0);
  ASSERT_EQ(Sweep("cut", "--jobs 2").exit_code, 0);
  // An interruption, as far as the folder can tell: runs without result.json, no tables.
  const fs::path cut = dir_ / "cut";
  for (const char* run : {"grid-0/s1-paper/fsmc/seed-1", "grid-2/s1-paper/dlsdf/seed-3",
                          "grid-3/s1-paper/fsmc/seed-2"}) {
    ASSERT_TRUE(fs::remove(cut / "runs" / run / "result.json")) << run;
  }
  fs::remove(cut / "metrics.csv");
  const Result refused = Sweep("cut");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;
  EXPECT_EQ(Lines(refused.err), 1) << refused.err;

  const Result resumed = Sweep("cut", "--jobs 2 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(Csv("cut"), Csv("full"));
  EXPECT_EQ(Json(cut / "manifest.json")["runs_resumed"], 21);

  // Another grid is another sweep: --resume refuses it.
  const Result other =
      Run("sweep " + Experiment().string() +
          " --seeds 3 --grid horizon_s=9,10 --quiet --resume --out " + cut.string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("config hash"), std::string::npos) << other.err;
  // So is another shard of this one.
  ASSERT_EQ(Sweep("shard", "--shard 1/2").exit_code, 0);
  const Result shard = Sweep("shard", "--shard 2/2 --resume");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_NE(shard.err.find("shard 1/2"), std::string::npos) << shard.err;
  EXPECT_EQ(Lines(shard.err), 1) << shard.err;
}

TEST_F(SweepCli, BadGridOrShardIsOneLineAndExitTwo) {
  const fs::path out = dir_ / "out";
  const std::string exp = Experiment().string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--grid horizon_s", "--grid: 'horizon_s': expected dotted.key=v1,v2,..."},
      {"--grid horizon_s=", "--grid: horizon_s: no values"},
      {"--grid horizon_s=5,,6", "--grid: horizon_s: value 2 of '5,,6' is empty"},
      {"--grid no.such.key=1,2", "--grid: no: unknown key"},
      {"--grid horizon_s=5,-1", "--grid: horizon_s: -1 must be in (0, 100000]"},
      {"--grid horizon_s=5 --grid horizon_s=6", "--grid: horizon_s: given twice"},
      {"--grid horizon_s=5 --set horizon_s=6", "--grid: horizon_s: also set by --set"},
      {"--grid rates.log_hz=100,7", "--grid: rates.log_hz: 7 must divide physics_hz"},
      {"--grid estimation.observer.kind=eso,esso",
       "--grid: estimation.observer.kind: unknown value 'esso'"},
      {"--grid seed=1,2", "--grid: seed: the seeds come from --seeds"},
      {"--shard 0/2", "--shard: '0/2': I must be in [1, 2]"},
      {"--shard 3/2", "--shard: '3/2': I must be in [1, 2]"},
      {"--shard 2", "--shard: '2': expected I/N"},
      {"--seeds 0", "--seeds: 0 is out of range: valid values are 1 to 2147483647"},
      {"--seeds 0x10", "--seeds: '0x10' is not a decimal integer from 1 to 2147483647"},
  };
  for (const auto& [flags, expected] : cases) {
    const std::string seeds = flags.starts_with("--seeds") ? "" : " --seeds 2";
    const Result r = Run("sweep " + exp + seeds + " " + flags + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << flags << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << flags << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(expected, 0), 0u) << flags << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << flags;
  }
  const Result no_seeds = Run("sweep " + exp + " --out " + out.string());
  EXPECT_EQ(no_seeds.exit_code, 2);
  EXPECT_NE(no_seeds.err.find("--seeds"), std::string::npos) << no_seeds.err;
}

TEST_F(SweepCli, MergeRefusesShardsThatDoNotMakeOneSweep) {
  ASSERT_EQ(Sweep("a1", "--shard 1/2").exit_code, 0);
  ASSERT_EQ(Sweep("a2", "--shard 2/2").exit_code, 0);
  ASSERT_EQ(Sweep("b3", "--shard 2/3").exit_code, 0);
  ASSERT_EQ(Run("sweep " + Experiment().string() + " --seeds 2" + kGrid +
                " --quiet --shard 2/2 --out " + (dir_ / "other").string())
                .exit_code,
            0);
  ASSERT_EQ(
      Run("run " + Experiment().string() + " --quiet --out " + (dir_ / "run").string()).exit_code,
      0);
  const auto dir = [&](const char* name) { return (dir_ / name).string(); };
  const fs::path out = dir_ / "merged";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir("a1") + " " + dir("other"), "differs from"},
      {dir("a1"), "shard 2 of 2 is missing"},
      {dir("a1") + " " + dir("a1"), "is given twice"},
      {dir("a1") + " " + dir("b3"), "every shard must split the sweep the same way"},
      {dir("a1") + " " + dir("run"), "holds no sweep"},
      {dir("a1") + " " + dir("nowhere"), "no manifest.json"},
  };
  for (const auto& [dirs, expected] : cases) {
    const Result r = Run("merge " + dirs + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << dirs << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << dirs << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << dirs << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << dirs;
  }
  const Result into_shard = Run("merge " + dir("a1") + " " + dir("a2") + " --out " + dir("a2"));
  EXPECT_EQ(into_shard.exit_code, 2);
  EXPECT_NE(into_shard.err.find("is one of the shard folders"), std::string::npos)
      << into_shard.err;

  // A shard that lost a run is not merged (and says how to finish it).
  ASSERT_TRUE(fs::remove(dir_ / "a2" / "runs" / "grid-1" / "s1-paper" / "dlsdf" / "seed-1" /
                         "result.json"));
  const Result lost = Run("merge " + dir("a1") + " " + dir("a2") + " --out " + out.string());
  EXPECT_EQ(lost.exit_code, 2);
  EXPECT_EQ(Lines(lost.err), 1) << lost.err;
  EXPECT_NE(lost.err.find("--shard 2/2 --resume"), std::string::npos) << lost.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
