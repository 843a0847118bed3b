// The output folders rotorlab owns (issue 18, docs/experiment-output.md "Folders rotorlab owns"),
// command by command as a user meets them: foreign folders refused with or without --overwrite,
// --overwrite removing only rotorlab's files, never a command's own inputs, one writer at a time,
// results checked before --resume, report and merge trust them, stale temporaries removed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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

class OutputFolderCli : public rotorlab::cli_test::CliTest {
 protected:
  // 2 scenarios x 2 controllers x `seeds`, short and at 100 Hz.
  fs::path Experiment(int seeds = 2, double horizon_s = 6.0) {
    return Write("exp.yaml", "name: small\nseeds: {first: 1, count: " + std::to_string(seeds) +
                                 "}\nset: [horizon_s=" + std::to_string(horizon_s) +
                                 ", rates.log_hz=100]\n"
                                 "scenarios: [s1-paper, s7-step]\ncontrollers: [fsmc, dlsdf]\n");
  }
  Result RunInto(const fs::path& out, const std::string& extra = "") {
    return Run("run " + Experiment().string() + " --quiet --out " + out.string() + " " + extra);
  }
  // The user's folder of the issue: a manifest.json of their own beside their data.
  fs::path UsersFolder(const std::string& name) {
    const fs::path d = dir_ / name;
    fs::create_directories(d / "runs" / "2024");
    fs::create_directories(d / "figures");
    std::ofstream(d / "manifest.json") << "{\"name\":\"My PWA\"}\n";
    std::ofstream(d / "runs" / "2024" / "flight1.csv") << "t,x\n0,1\n";
    std::ofstream(d / "figures" / "plot.png") << "png";
    std::ofstream(d / "report.html") << "<html></html>\n";
    return d;
  }
  void ExpectUsersFolderIntact(const fs::path& d) {
    EXPECT_EQ(ReadFile(d / "manifest.json"), "{\"name\":\"My PWA\"}\n");
    EXPECT_EQ(ReadFile(d / "runs" / "2024" / "flight1.csv"), "t,x\n0,1\n");
    EXPECT_EQ(ReadFile(d / "figures" / "plot.png"), "png");
    EXPECT_EQ(ReadFile(d / "report.html"), "<html></html>\n");
    EXPECT_FALSE(fs::exists(d / ".rotorlab"));
  }
  fs::path TuneExperiment() {
    return Write("tune.yaml",
                 "name: t\nseeds: [1, 2]\nset: [horizon_s=3, rates.log_hz=100]\n"
                 "scenarios: [s7-step]\ncontrollers: [smc]\n");
  }
  std::string TuneArgs(const fs::path& experiment, const fs::path& out) {
    return "tune " + experiment.string() +
           " --controller smc --param controller.x.lambda=0.05:3 --objective 'mean(ise_pos)'"
           " --seeds 1 --holdout 1 --budget 10 --quiet --out " +
           out.string();
  }
};

// run, sweep and reproduce --overwrite took any manifest.json as proof of an experiment.
TEST_F(OutputFolderCli, OverwriteNeverDeletesAFolderRotorlabDidNotMake) {
  const fs::path d = UsersFolder("pwa");
  for (const std::string& args :
       {"run " + Experiment().string() + " --overwrite --out " + d.string(),
        "sweep " + Experiment().string() + " --seeds 1 --grid horizon_s=5,6 --overwrite --out " +
            d.string(),
        "reproduce --seeds 1 --no-report --overwrite --out " + d.string()}) {
    const Result r = Run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("manifest.json but no rotorlab mark"), std::string::npos) << r.err;
    ExpectUsersFolderIntact(d);
  }
  // Without a manifest the first foreign entry is named.
  fs::remove(d / "manifest.json");
  const Result r = RunInto(d, "--overwrite");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("it holds 'figures' and 2 more"), std::string::npos) << r.err;
}

// --overwrite of rotorlab's own folder removes its files and keeps what the user added.
TEST_F(OutputFolderCli, OverwriteRemovesOnlyTheFilesTheMarkLists) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunInto(out).exit_code, 0);
  std::ofstream(out / "notes.md") << "mine\n";
  std::ofstream(out / "runs" / "s1-paper" / "mine.txt") << "mine\n";
  const fs::path stale = out / "runs" / "s7-step" / "fsmc" / "seed-2" / "result.json";
  ASSERT_TRUE(fs::exists(stale));
  // A run with one seed fewer: seed-2's folders must go, the user's files stay.
  const Result r =
      Run("run " + Experiment(1).string() + " --quiet --overwrite --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(stale.parent_path()));
  EXPECT_EQ(ReadFile(out / "notes.md"), "mine\n");
  EXPECT_EQ(ReadFile(out / "runs" / "s1-paper" / "mine.txt"), "mine\n");
  EXPECT_EQ(CountFiles(out / "runs", "result.json"), 4);
}

// tune --out . in the user's folder replaced experiment.yaml and scenarios/mine.yaml; with
// --overwrite it deleted scenarios/.
TEST_F(OutputFolderCli, TuneNeverWritesOverTheUsersFilesOrItsOwnInput) {
  const fs::path d = dir_ / "work";
  fs::create_directories(d / "scenarios");
  std::ofstream(d / "scenarios" / "mine.yaml") << "name: mine\n";
  const std::string experiment_text = ReadFile(TuneExperiment());
  std::ofstream(d / "experiment.yaml") << experiment_text;
  for (const char* extra : {"", " --overwrite"}) {
    // Its own input in the folder...
    Result r = Run(TuneArgs(d / "experiment.yaml", d) + extra);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("is one of this command's inputs"), std::string::npos) << r.err;
    // ... or the same experiment from elsewhere: the folder is not rotorlab's.
    r = Run(TuneArgs(dir_ / "tune.yaml", d) + extra);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("it holds 'experiment.yaml' and 1 more"), std::string::npos) << r.err;
    EXPECT_EQ(ReadFile(d / "experiment.yaml"), experiment_text);
    EXPECT_EQ(ReadFile(d / "scenarios" / "mine.yaml"), "name: mine\n");
  }
  // Its own folder: tuning again from the experiment.yaml it wrote there is refused too.
  const fs::path t = dir_ / "tuned";
  const Result tuned = Run(TuneArgs(dir_ / "tune.yaml", t));
  ASSERT_EQ(tuned.exit_code, 0) << tuned.err;
  const Result again = Run(TuneArgs(t / "experiment.yaml", t) + " --overwrite");
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_NE(again.err.find("is one of this command's inputs"), std::string::npos) << again.err;
  EXPECT_TRUE(fs::exists(t / "experiment.yaml"));
}

// merge --overwrite deleted Q/runs/ of a folder without an experiment, and would delete the
// shards it read when they sit under Q/runs.
TEST_F(OutputFolderCli, MergeNeverDeletesAForeignFolderOrItsShards) {
  const std::string sweep =
      "sweep " + Experiment(1).string() + " --seeds 1 --grid horizon_s=5,6 --quiet";
  const fs::path q = dir_ / "q";
  ASSERT_EQ(Run(sweep + " --shard 1/2 --out " + (q / "runs" / "a1").string()).exit_code, 0);
  ASSERT_EQ(Run(sweep + " --shard 2/2 --out " + (q / "runs" / "a2").string()).exit_code, 0);
  const std::string shards = (q / "runs" / "a1").string() + " " + (q / "runs" / "a2").string();
  const Result inside = Run("merge " + shards + " --overwrite --out " + q.string());
  EXPECT_EQ(inside.exit_code, 2) << inside.err;
  EXPECT_NE(inside.err.find("is one of this command's inputs"), std::string::npos) << inside.err;
  EXPECT_EQ(CountFiles(q / "runs", "result.json"), 8);

  const fs::path user = dir_ / "user";
  fs::create_directories(user / "runs");
  std::ofstream(user / "runs" / "keep.txt") << "mine\n";
  const Result foreign = Run("merge " + shards + " --overwrite --out " + user.string());
  EXPECT_EQ(foreign.exit_code, 2) << foreign.err;
  EXPECT_EQ(ReadFile(user / "runs" / "keep.txt"), "mine\n");

  // An edited result in a shard is refused, naming it.
  const fs::path merged = dir_ / "merged";
  ASSERT_EQ(Run("merge " + shards + " --quiet --out " + merged.string()).exit_code, 0);
  fs::path result;
  for (const auto& e : fs::recursive_directory_iterator(q / "runs" / "a2")) {
    if (e.path().filename() == "result.json") result = e.path();
  }
  std::string text = ReadFile(result);
  text.replace(text.find("\"seed\": 1"), 9, "\"seed\": 2");
  std::ofstream(result) << text;
  const Result edited = Run("merge " + shards + " --quiet --overwrite --out " + merged.string());
  EXPECT_EQ(edited.exit_code, 2);
  EXPECT_EQ(Lines(edited.err), 1) << edited.err;
  EXPECT_NE(edited.err.find(result.string() + ": edited since it was written"), std::string::npos)
      << edited.err;
  EXPECT_TRUE(fs::exists(merged / "metrics.csv"));  // nothing removed on bad input
}

// simulate never checked its folder: it replaced an experiment's summary.json and the user's
// scenario.yaml.
TEST_F(OutputFolderCli, SimulateChecksItsFolder) {
  const fs::path exp = dir_ / "exp";
  ASSERT_EQ(RunInto(exp).exit_code, 0);
  const std::string summary = ReadFile(exp / "summary.json");
  const std::string sim = "simulate s7-step --set horizon_s=2 --set rates.log_hz=100 --out ";
  Result r = Run(sim + exp.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("holds an experiment"), std::string::npos) << r.err;
  EXPECT_EQ(ReadFile(exp / "summary.json"), summary);

  const fs::path user = dir_ / "user";
  fs::create_directories(user);
  std::ofstream(user / "scenario.yaml") << "name: mine\n";
  r = Run(sim + user.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("'scenario.yaml'"), std::string::npos) << r.err;
  EXPECT_EQ(ReadFile(user / "scenario.yaml"), "name: mine\n");

  // Its own folder is replaced run by run, but never from the scenario.yaml it holds.
  const fs::path run = dir_ / "run";
  ASSERT_EQ(Run(sim + run.string()).exit_code, 0);
  ASSERT_EQ(Run(sim + run.string()).exit_code, 0);
  r = Run("simulate " + (run / "scenario.yaml").string() + " --out " + run.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is one of this command's inputs"), std::string::npos) << r.err;
  // And `view` adds its page to the run's folder (and its journal).
  ASSERT_EQ(Run("view " + run.string() + " --quiet").exit_code, 0);
  EXPECT_NE(ReadFile(run / ".rotorlab" / "files").find("view.html\n"), std::string::npos);
}

// Stale temporaries of a killed command (log.csv.tmp-*, .figures.tmp-*) are removed by the next
// command that takes the folder's lock.
TEST_F(OutputFolderCli, StaleTemporariesAreRemovedByTheNextCommand) {
  const fs::path run = dir_ / "run";
  const std::string sim = "simulate s7-step --set horizon_s=2 --set rates.log_hz=100 --out ";
  ASSERT_EQ(Run(sim + run.string()).exit_code, 0);
  std::ofstream(run / "log.csv.tmp-999999-0") << "half a log";
  ASSERT_EQ(Run(sim + run.string()).exit_code, 0);
  EXPECT_FALSE(fs::exists(run / "log.csv.tmp-999999-0"));

  const fs::path exp = dir_ / "exp";
  ASSERT_EQ(RunInto(exp).exit_code, 0);
  fs::create_directories(exp / ".figures.tmp-999999");
  std::ofstream(exp / ".figures.tmp-999999" / "f.png") << "x";
  std::ofstream(exp / "runs" / "s1-paper" / "fsmc" / "seed-1" / "result.json.tmp-999999-3") << "{";
  ASSERT_EQ(RunInto(exp, "--resume").exit_code, 0);
  EXPECT_FALSE(fs::exists(exp / ".figures.tmp-999999"));
  EXPECT_FALSE(
      fs::exists(exp / "runs" / "s1-paper" / "fsmc" / "seed-1" / "result.json.tmp-999999-3"));
}

// No lock: two runs into one --out both exited 0 and mixed their results.
TEST_F(OutputFolderCli, ASecondWriterIsRefusedAtOnceNamingTheHolder) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunInto(out).exit_code, 0);
  // This process holds the lock as a running rotorlab would.
  const int fd = ::open((out / ".rotorlab" / "lock").c_str(), O_RDWR | O_CLOEXEC);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid()) + "\n";
  ASSERT_EQ(::pwrite(fd, pid.data(), pid.size(), 0), static_cast<ssize_t>(pid.size()));
  for (const char* extra : {"--resume", "--overwrite"}) {
    const Result r = RunInto(out, extra);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("in use by another rotorlab command (pid " + std::to_string(::getpid())),
              std::string::npos)
        << r.err;
  }
  const Result report = Run("report " + out.string());
  EXPECT_EQ(report.exit_code, 2) << report.err;
  EXPECT_NE(report.err.find("in use by another rotorlab command"), std::string::npos);
  ::close(fd);
  EXPECT_EQ(RunInto(out, "--resume").exit_code, 0);
}

// The same with two real processes: the second run, started while the first runs, is refused and
// the first completes to the metrics.csv of a clean run.
TEST_F(OutputFolderCli, TwoConcurrentRunsDoNotMix) {
  const fs::path exp = Experiment(6, 20.0);
  const fs::path clean = dir_ / "clean", out = dir_ / "out";
  ASSERT_EQ(Run("run " + exp.string() + " --quiet --out " + clean.string()).exit_code, 0);
  const std::string cli = ROTORLAB_CLI;
  std::vector<std::string> args = {cli,      "run", exp.string(), "--quiet",
                                   "--jobs", "1",   "--out",      out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, cli.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (CountFiles(out / "runs", "result.json") < 1 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const Result second = Run("run " + exp.string() + " --quiet --overwrite --out " + out.string());
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  if (second.exit_code == 0) {
    // The first had finished before the second started: then the second replaced it whole.
    GTEST_SKIP() << "the first run ended before the second started; nothing ran concurrently";
  }
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find("pid " + std::to_string(pid)), std::string::npos) << second.err;
  EXPECT_EQ(ReadFile(out / "metrics.csv"), ReadFile(clean / "metrics.csv"));
}

// --resume without a mark reused any result.json; --resume --overwrite was accepted.
TEST_F(OutputFolderCli, ResumeNeedsAMatchingMark) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunInto(out).exit_code, 0);
  // Results copied without the folder's mark (another configuration's, say).
  const fs::path copy = dir_ / "copy";
  fs::create_directories(copy);
  fs::copy(out / "runs", copy / "runs", fs::copy_options::recursive);
  Result r = RunInto(copy, "--resume");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("not a rotorlab output folder"), std::string::npos) << r.err;
  r = RunInto(out, "--resume --overwrite");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("exclude each other"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "metrics.csv"));
}

// A corrupt result.json blocked --resume (exit 2), an edited one was trusted: now both are run
// again, each with one warning line, and the folder ends as a clean run's.
TEST_F(OutputFolderCli, ResumeRerunsCorruptEditedAndForeignResults) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunInto(out).exit_code, 0);
  const std::string clean = ReadFile(out / "metrics.csv");
  const fs::path runs = out / "runs";
  const fs::path truncated = runs / "s1-paper" / "fsmc" / "seed-1" / "result.json";
  const fs::path edited = runs / "s7-step" / "dlsdf" / "seed-2" / "result.json";
  const fs::path swapped = runs / "s7-step" / "fsmc" / "seed-1" / "result.json";
  const std::string text = ReadFile(truncated);
  std::ofstream(truncated) << text.substr(0, text.size() / 3);
  std::string e = ReadFile(edited);
  const std::size_t at = e.find("\"end_time_s\": ");
  ASSERT_NE(at, std::string::npos);
  e.insert(at + 14, "1");  // a different number, still valid JSON
  std::ofstream(edited) << e;
  fs::copy_file(runs / "s7-step" / "fsmc" / "seed-2" / "result.json", swapped,
                fs::copy_options::overwrite_existing);  // checksum fine, another run's
  const Result r = RunInto(out, "--resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Lines(r.err), 3) << r.err;
  EXPECT_NE(r.err.find(truncated.string() + ": truncated"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(edited.string() + ": edited since it was written"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(swapped.string() + ": belongs to another run"), std::string::npos) << r.err;
  EXPECT_EQ(ReadFile(out / "metrics.csv"), clean);
  const auto manifest = nlohmann::json::parse(ReadFile(out / "manifest.json"));
  EXPECT_EQ(manifest["runs_resumed"], 5);
}

// report accepted a truncated metrics.csv (59 of 123 rows) silently.
TEST_F(OutputFolderCli, ReportRefusesATruncatedOrEditedResultFile) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(RunInto(out).exit_code, 0);
  const auto manifest = nlohmann::json::parse(ReadFile(out / "manifest.json"));
  EXPECT_EQ(manifest["files"]["metrics.csv"]["rows"], 8);
  const std::string metrics = ReadFile(out / "metrics.csv");
  std::size_t cut = 0;
  for (int line = 0; line < 5; ++line) cut = metrics.find('\n', cut) + 1;  // header + 4 rows
  std::ofstream(out / "metrics.csv") << metrics.substr(0, cut);
  Result r = Run("report " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find((out / "metrics.csv").string() + ": 4 data rows, manifest.json records 8"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out / "report.html"));
  std::ofstream(out / "metrics.csv") << metrics;
  std::ofstream(out / "summary.md", std::ios::app) << "edited\n";
  r = Run("report " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("summary.md: checksum"), std::string::npos) << r.err;
}

}  // namespace
