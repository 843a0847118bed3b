// Issue 18, sections 5, 6 and 8: bounded memory and threads, MPI that cannot hang, I/O errors said
// plainly. Each test injects the fault the finding reproduced: an address-space limit in the child
// (`ulimit -v`), a stopped MPI rank (SIGSTOP), MPMD ranks given different arguments, SIGHUP, a full
// file system (a small tmpfs) and a read-only one (a read-only bind mount), the last two in a user
// and mount namespace (`unshare -rm`), skipped with the reason where the machine does not allow it.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "cli_runner.h"

namespace fs = std::filesystem;

extern char** environ;

namespace {

using rotorlab::cli_test::CountFiles;
using rotorlab::cli_test::ReadFile;
using rotorlab::cli_test::Result;

// The finding's limit: 4 GB of address space, too little for 1000 thread stacks of 8 MB (the
// stack limit set too, since glibc's thread stacks take their size from it).
constexpr const char* kUlimit = "ulimit -s 8192; ulimit -v 4000000";

// AddressSanitizer reserves terabytes of shadow address space: no `ulimit -v` leaves it room.
#if defined(__SANITIZE_ADDRESS__)
#define SKIP_UNDER_ASAN() GTEST_SKIP() << "ulimit -v cannot be combined with AddressSanitizer"
#else
#define SKIP_UNDER_ASAN() static_cast<void>(0)
#endif

class ReliabilityCli : public rotorlab::cli_test::CliTest {
 protected:
  // One scenario, one controller: its runs are its seeds.
  fs::path OneGroup(double horizon_s) {
    return Write("one.yaml", fmt::format("name: one\n"
                                         "seeds: [1]\n"
                                         "baseline: fsmc\n"
                                         "set: [horizon_s={}, rates.log_hz=100]\n"
                                         "scenarios: [s7-step]\n"
                                         "controllers: [fsmc]\n",
                                         horizon_s));
  }
  // Two scenarios, two controllers.
  fs::path Small(double horizon_s) {
    return Write("small.yaml", fmt::format("name: small\n"
                                           "seeds: [1]\n"
                                           "baseline: fsmc\n"
                                           "set: [horizon_s={}, rates.log_hz=100]\n"
                                           "scenarios: [s1-paper, s7-step]\n"
                                           "controllers: [fsmc, dlsdf]\n",
                                           horizon_s));
  }

  nlohmann::json Manifest(const fs::path& out) {
    return nlohmann::json::parse(ReadFile(out / "manifest.json"));
  }

  // `script` run by bash inside a new user and mount namespace (root there, so it may mount), or
  // nullopt when this machine does not allow one (no unprivileged user namespaces, no unshare).
  std::optional<Result> InNamespace(const std::string& script, const std::string& name) {
    const Result probe = RunShell("unshare -rm sh -c 'mount -t tmpfs -o size=64k none " +
                                      dir_.string() + " && umount " + dir_.string() + "'",
                                  name + "-probe");
    if (probe.exit_code != 0) return std::nullopt;
    const fs::path file = Write(name + ".sh", script);
    return RunShell("unshare -rm bash " + file.string(), name);
  }

  static std::string Cli() { return ROTORLAB_CLI; }
};

// The number N in "(N of M runs kept", or -1.
int KeptCount(const std::string& err) {
  std::smatch m;
  if (!std::regex_search(err, m, std::regex(R"(\((\d+) of (\d+) runs kept)"))) return -1;
  return std::stoi(m[1]);
}

// ---- section 5: bounded threads ----

TEST_F(ReliabilityCli, JobsAboveTheMaximumAreRefused) {
  const fs::path exp = OneGroup(1.0);
  for (const std::string command : {"run", "sweep --seeds 1"}) {
    const Result r =
        Run(command + " " + exp.string() + " --jobs 1025 --quiet --out " + (dir_ / "out").string());
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("--jobs"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1024"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << command;
  }
  // The maximum itself is accepted (clamped to the runs there are).
  const Result ok =
      Run("run " + exp.string() + " --jobs 1024 --quiet --out " + (dir_ / "max").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

// Finding: `--jobs 1000` under `ulimit -v 4000000` aborted (signal 6) and left the manifest
// `running`, in run and sweep. Now: exit 1, one message naming the thread and --jobs, the manifest
// `interrupted` with the true count of kept runs, and --resume finishes the experiment.
TEST_F(ReliabilityCli, AThreadThatCannotStartEndsTheCommandWithExit1) {
  SKIP_UNDER_ASAN();
  const fs::path exp = OneGroup(0.5);
  for (const std::string command : {"run", "sweep"}) {
    const fs::path out = dir_ / ("out-" + command);
    const std::string args = command + " " + exp.string() + " --seeds 1000 --quiet";
    const Result r = RunShell(std::string(kUlimit) + "; exec " + Cli() + " " + args +
                                  " --jobs 1000 --out " + out.string(),
                              command);
    ASSERT_EQ(r.exit_code, 1) << command << ": " << r.err;
    EXPECT_NE(r.err.find("cannot start worker thread"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("lower --jobs"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
    const nlohmann::json m = Manifest(out);
    EXPECT_EQ(m["status"], "interrupted") << command;
    const int on_disk = CountFiles(out / "runs", "result.json");
    EXPECT_EQ(KeptCount(r.err), on_disk) << r.err;
    EXPECT_EQ(m["runs_done"].get<int>(), on_disk);
    // Resumable: without the limit, --resume runs the rest.
    const Result resumed = Run(args + " --jobs 2 --resume --out " + out.string());
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_EQ(CountFiles(out / "runs", "result.json"), 1000);
    EXPECT_EQ(Manifest(out)["status"], "complete");
  }
}

// ---- section 5: bounded memory ----

// Finding: `simulate --set horizon_s=100000` (inside the documented range) allocated the whole
// ~50 GB log and died in std::bad_alloc. Now it is refused before anything is allocated or written,
// with the bytes needed and the two keys that set them. (The limit is the address-space limit here,
// so the test does not depend on the machine's memory.)
TEST_F(ReliabilityCli, SimulateRefusesALogThatCannotFit) {
  SKIP_UNDER_ASAN();
  const fs::path out = dir_ / "sim";
  const Result r = RunShell(std::string(kUlimit) + "; exec " + Cli() +
                                " simulate s1-paper --set horizon_s=100000 --out " + out.string(),
                            "sim");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("horizon_s = 100000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rates.log_hz = 1000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("100000002 rows x 62 columns"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("49.6 GB"), std::string::npos)
      << r.err;  // the log: 100000008 x 62 x 8 bytes
  EXPECT_NE(r.err.find("ulimit -v"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // replay holds the same log: refused the same way.
  const fs::path commands =
      Write("commands.csv", "t,cmd1,cmd2,cmd3,cmd4\n0,400,400,400,400\n100000,400,400,400,400\n");
  const Result rp =
      RunShell(std::string(kUlimit) + "; exec " + Cli() + " replay s1-paper --commands " +
                   commands.string() + " --set horizon_s=100000 --out " + out.string(),
               "replay");
  EXPECT_EQ(rp.exit_code, 2) << rp.err;
  EXPECT_NE(rp.err.find("rotorlab replay: s1-paper: the run needs"), std::string::npos) << rp.err;
  EXPECT_FALSE(fs::exists(out));
  // A horizon that fits runs as before under the same limit.
  const Result ok = RunShell(std::string(kUlimit) + "; exec " + Cli() +
                                 " simulate s7-step --set horizon_s=20 --out " + out.string(),
                             "sim-ok");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

// `run` holds one log per worker thread (never all of them, with or without --logs): --jobs
// times the largest run's log is checked before anything is written, naming --jobs.
TEST_F(ReliabilityCli, RunRefusesLogsThatCannotFitPerThread) {
  SKIP_UNDER_ASAN();
  const fs::path exp = Small(1.0);
  const fs::path out = dir_ / "out";
  // 3000 s at 1 kHz: a 1.5 GB log per run, four at once.
  const Result r = RunShell(std::string(kUlimit) + "; exec " + Cli() + " run " + exp.string() +
                                " --jobs 4 --quiet --set horizon_s=3000 --set rates.log_hz=1000 "
                                "--out " +
                                out.string(),
                            "run");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("4 runs at once"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("horizon_s = 3000"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--jobs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Finding: an experiment of 300 x 300 labels x 100 seeds allocated its 9 million resolved runs and
// died in std::bad_alloc without naming anything. Now the reader refuses it before expanding.
TEST_F(ReliabilityCli, AnExperimentOfTooManyRunsIsRefused) {
  SKIP_UNDER_ASAN();
  std::string yaml = "name: huge\nseeds: {first: 1, count: 100}\nbaseline: c0\nscenarios:\n";
  for (int i = 0; i < 300; ++i) yaml += fmt::format("  - {{builtin: s7-step, label: s{}}}\n", i);
  yaml += "controllers:\n";
  for (int i = 0; i < 300; ++i) yaml += fmt::format("  - {{label: c{}, controller: fsmc}}\n", i);
  const fs::path exp = Write("huge.yaml", yaml);
  const Result r = RunShell(std::string(kUlimit) + "; exec " + Cli() + " run " + exp.string() +
                                " --quiet --out " + (dir_ / "out").string(),
                            "huge");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("90000 scenario x controller pairs x 100 seeds"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("1000000 runs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // A sweep's grid multiplies the runs: refused the same way, naming --grid.
  const Result s =
      RunShell(std::string(kUlimit) + "; exec " + Cli() + " sweep " + OneGroup(1.0).string() +
                   " --seeds 100000 --grid horizon_s=1,2,3,4,5,6,7,8,9,10,11 "
                   "--quiet --out " +
                   (dir_ / "sw").string(),
               "sweep");
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_NE(s.err.find("--grid"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("11 grid points x 100000 runs"), std::string::npos) << s.err;
}

// ---- section 6: signals ----

// Finding: SIGHUP (a closed terminal or ssh session) left the manifest `running`. Now it stops the
// runs like SIGTERM: exit 130, the manifest `interrupted`, the finished runs kept.
TEST_F(ReliabilityCli, SighupInterruptsLikeSigterm) {
  const fs::path exp = Small(30.0);
  const fs::path out = dir_ / "out";
  std::vector<std::string> args = {Cli(),     "run",    exp.string(), "--seeds", "12",
                                   "--quiet", "--jobs", "1",          "--out",   out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, args[0].c_str(), nullptr, nullptr, argv.data(), environ), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (CountFiles(out / "runs", "result.json") < 2 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGHUP);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  if (WEXITSTATUS(status) == 0) GTEST_SKIP() << "all 48 runs finished before SIGHUP landed";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const nlohmann::json m = Manifest(out);
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_EQ(m["runs_done"].get<int>(), CountFiles(out / "runs", "result.json"));
}

// ---- section 8: I/O errors said plainly ----

// Finding: a full disk reported `write failed: failed` and "(0 of 82 runs kept)" while 29 results
// were on disk. Now the message has the OS reason and the file, exit 1, and the true count.
TEST_F(ReliabilityCli, AFullDiskSaysSoAndCountsTheKeptRuns) {
  const fs::path exp = Small(2.0);
  const fs::path mnt = dir_ / "mnt";
  fs::create_directories(mnt);
  // 64 KB of tmpfs (16 pages): the manifest and a few runs' scenario.yaml and result.json fit, not
  // the 32 runs.
  const std::string script = fmt::format(
      "mount -t tmpfs -o size=64k none {mnt} || exit 99\n"
      "{cli} run {exp} --seeds 8 --jobs 1 --quiet --out {mnt}/out\n"
      "code=$?\n"
      "echo \"results=$(find {mnt}/out/runs -name result.json | wc -l)\"\n"
      "exit $code\n",
      fmt::arg("mnt", mnt.string()), fmt::arg("cli", Cli()), fmt::arg("exp", exp.string()));
  const std::optional<Result> r = InNamespace(script, "full");
  if (!r) GTEST_SKIP() << "this machine does not allow `unshare -rm` with a tmpfs mount";
  ASSERT_NE(r->exit_code, 99) << r->err;
  EXPECT_EQ(r->exit_code, 1) << r->err;
  EXPECT_NE(r->err.find("No space left on device"), std::string::npos) << r->err;
  EXPECT_EQ(r->err.find(": failed"), std::string::npos) << r->err;
  EXPECT_NE(r->err.find(mnt.string() + "/out/runs/"), std::string::npos) << r->err;  // the file
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r->out, m, std::regex(R"(results=(\d+))"))) << r->out;
  const int on_disk = std::stoi(m[1]);
  EXPECT_GT(on_disk, 0) << r->out;
  EXPECT_LT(on_disk, 32) << r->out;
  EXPECT_EQ(KeptCount(r->err), on_disk) << r->err;
}

// A full disk under `simulate`: the log's file and the OS reason, exit 1.
TEST_F(ReliabilityCli, AFullDiskUnderSimulateNamesTheFile) {
  const fs::path mnt = dir_ / "mnt";
  fs::create_directories(mnt);
  const std::string script = fmt::format(
      "mount -t tmpfs -o size=64k none {mnt} || exit 99\n"
      "exec {cli} simulate s7-step --set horizon_s=10 --out {mnt}/sim\n",
      fmt::arg("mnt", mnt.string()), fmt::arg("cli", Cli()));
  const std::optional<Result> r = InNamespace(script, "simfull");
  if (!r) GTEST_SKIP() << "this machine does not allow `unshare -rm` with a tmpfs mount";
  ASSERT_NE(r->exit_code, 99) << r->err;
  EXPECT_EQ(r->exit_code, 1) << r->err;
  EXPECT_NE(r->err.find(mnt.string() + "/sim/log.csv: write failed: No space left on device"),
            std::string::npos)
      << r->err;
}

// Finding: `--overwrite` on a read-only file system exited 2 (bad input); an I/O failure is 1,
// with the OS reason and the path.
TEST_F(ReliabilityCli, OverwriteOnAReadOnlyFileSystemIsAnIoFailure) {
  const fs::path exp = Small(2.0);
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Run("run " + exp.string() + " --quiet --out " + out.string()).exit_code, 0);
  const std::string script = fmt::format(
      "mount --bind {out} {out} && mount -o remount,bind,ro {out} || exit 99\n"
      "exec {cli} run {exp} --quiet --overwrite --out {out}\n",
      fmt::arg("out", out.string()), fmt::arg("cli", Cli()), fmt::arg("exp", exp.string()));
  const std::optional<Result> r = InNamespace(script, "ro");
  if (!r) GTEST_SKIP() << "this machine does not allow `unshare -rm` with a bind mount";
  if (r->exit_code == 99) GTEST_SKIP() << "no read-only bind mount here: " << r->err;
  EXPECT_EQ(r->exit_code, 1) << r->err;
  EXPECT_NE(r->err.find("Read-only file system"), std::string::npos) << r->err;
  EXPECT_NE(r->err.find(out.string()), std::string::npos) << r->err;
  EXPECT_TRUE(fs::exists(out / "metrics.csv"));  // nothing lost
}

// ---- section 6: MPI that cannot hang ----

class MpiReliabilityCli : public ReliabilityCli {
 protected:
  void SetUp() override {
    ReliabilityCli::SetUp();
    if (std::string(ROTORLAB_MPIEXEC).empty()) GTEST_SKIP() << "no mpirun found at configure time";
  }
  static std::string Mpirun() {
    return std::string(ROTORLAB_MPIEXEC) + " --allow-run-as-root --oversubscribe";
  }

  // `mpirun -np 2 rotorlab sweep` of 400 runs of 20 s in the background, its stderr in
  // dir_/NAME-stderr.txt; returns mpirun's pid once `results` runs are done (0 on a timeout).
  pid_t StartSweep(const std::string& name, const std::string& extra, int results) {
    const fs::path exp = OneGroup(20.0);
    const std::string line = "exec " + Mpirun() + " -np 2 " + Cli() + " sweep " + exp.string() +
                             " --seeds 400 --jobs 1 --quiet --mpi " + extra + " --out " +
                             (dir_ / name).string() + " >/dev/null 2>" +
                             (dir_ / (name + "-stderr.txt")).string() + " </dev/null";
    std::vector<std::string> args = {"/bin/sh", "-c", line};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, argv.data(), environ) != 0) return 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (CountFiles(dir_ / name / "runs", "result.json") < results) {
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        return 0;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return pid;
  }

  // mpirun's wait status, or nullopt (after killing it) when it is still running after `seconds`.
  static std::optional<int> WaitFor(pid_t pid, int seconds) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      if (waitpid(pid, &status, WNOHANG) == pid) return status;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return std::nullopt;
  }
};

// The rotorlab processes mpirun `parent` started, by rank (OMPI_COMM_WORLD_RANK in their
// environment).
std::vector<std::pair<int, pid_t>> RanksOf(pid_t parent) {
  std::vector<std::pair<int, pid_t>> ranks;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = ReadFile(e.path() / "stat");
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    int ppid = 0;
    char state = 0;
    if (std::sscanf(stat.c_str() + close + 1, " %c %d", &state, &ppid) != 2) continue;
    if (ppid != parent) continue;
    const std::string env = ReadFile(e.path() / "environ");
    const std::string key = std::string("OMPI_COMM_WORLD_RANK=");
    const std::size_t at = env.find(key);
    if (at == std::string::npos) continue;
    ranks.emplace_back(std::atoi(env.c_str() + at + key.size()), std::stoi(name));
  }
  return ranks;
}

// Finding: under --mpi a stopped rank (SIGSTOP) hung rank 0 for ever. Now rank 0 ends the job once
// the rank has been silent for --mpi-timeout seconds: exit 1, a message naming the rank, the
// finished runs kept.
TEST_F(MpiReliabilityCli, AStoppedRankEndsTheJobAfterTheTimeout) {
  const fs::path out = dir_ / "out";
  const pid_t mpirun = StartSweep("out", "--mpi-timeout 5", 4);
  ASSERT_NE(mpirun, 0) << ReadFile(dir_ / "out-stderr.txt");
  pid_t rank1 = 0;
  for (const auto& [rank, pid] : RanksOf(mpirun)) {
    if (rank == 1) rank1 = pid;
  }
  if (rank1 == 0) {
    kill(mpirun, SIGKILL);
    waitpid(mpirun, nullptr, 0);
    FAIL() << "no rank 1 among mpirun's children";
  }
  ASSERT_EQ(kill(rank1, SIGSTOP), 0);
  // Without the timeout this waits for ever: give up after 90 s.
  const std::optional<int> status = WaitFor(mpirun, 90);
  kill(rank1, SIGKILL);  // mpirun has normally done so already
  const std::string err = ReadFile(dir_ / "out-stderr.txt");
  ASSERT_TRUE(status) << "mpirun still running 90 s after rank 1 stopped: " << err;
  ASSERT_TRUE(WIFEXITED(*status)) << "mpirun killed by signal " << WTERMSIG(*status);
  EXPECT_EQ(WEXITSTATUS(*status), 1) << err;
  EXPECT_NE(err.find("rank 1: silent for"), std::string::npos) << err;
  EXPECT_NE(err.find("--mpi-timeout 5"), std::string::npos) << err;
  EXPECT_EQ(Manifest(out)["status"], "failed");
  EXPECT_GE(CountFiles(out / "runs", "result.json"), 4);
  EXPECT_EQ(KeptCount(err), CountFiles(out / "runs", "result.json")) << err;
}

// Ctrl-C (SIGINT) or SIGTERM to mpirun: mpirun sends SIGTERM to every rank, which stop after their
// runs in flight and leave an `interrupted` folder that --resume completes. mpirun itself then
// exits 1 whatever the ranks return (Open MPI sets its own status once it is signalled, and
// refuses to forward SIGINT or SIGTERM as they are). SIGUSR1, which mpirun forwards, is handled
// like SIGTERM: the ranks' 130 is mpirun's exit code (docs/sweeps.md#mpi).
TEST_F(MpiReliabilityCli, InterruptingMpirunLeavesAResumableFolder) {
  for (const int signal : {SIGINT, SIGUSR1}) {
    const std::string name = signal == SIGINT ? "int" : "usr1";
    SCOPED_TRACE(name);
    const pid_t mpirun = StartSweep(name, "", 4);
    ASSERT_NE(mpirun, 0) << ReadFile(dir_ / (name + "-stderr.txt"));
    kill(mpirun, signal);
    const std::optional<int> status = WaitFor(mpirun, 60);
    const std::string err = ReadFile(dir_ / (name + "-stderr.txt"));
    ASSERT_TRUE(status) << "mpirun still running 60 s after the signal: " << err;
    ASSERT_TRUE(WIFEXITED(*status)) << "mpirun killed by signal " << WTERMSIG(*status);
    const int done = CountFiles(dir_ / name / "runs", "result.json");
    if (done == 400) continue;  // finished before the signal landed
    if (signal == SIGUSR1) {
      EXPECT_EQ(WEXITSTATUS(*status), 130) << err;
    }
    EXPECT_NE(WEXITSTATUS(*status), 0) << err;
    const nlohmann::json m = Manifest(dir_ / name);
    EXPECT_EQ(m["status"], "interrupted") << err;
    EXPECT_EQ(m["runs_done"].get<int>(), done);
    const Result resumed =
        Run("sweep " + OneGroup(20.0).string() + " --seeds 400 --jobs 2 --quiet --resume --out " +
            (dir_ / name).string());
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_EQ(CountFiles(dir_ / name / "runs", "result.json"), 400);
  }
}

// Finding: MPI ranks given different --shard values produced a folder marked complete. Now every
// rank compares its arguments with rank 0's at the start: exit 2, naming the argument and the rank,
// nothing written.
TEST_F(MpiReliabilityCli, RanksWithDifferentArgumentsAreRefused) {
  const fs::path exp = OneGroup(1.0);
  const fs::path out = dir_ / "out";
  const std::string common =
      Cli() + " sweep " + exp.string() + " --seeds 4 --quiet --mpi --out " + out.string();
  const Result r = RunShell("timeout 120 " + Mpirun() + " -np 1 " + common +
                                " --shard 1/2 : -np 1 " + common + " --shard 2/2",
                            "mpmd");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("rank 1: --shard 2/2, rank 0 has 1/2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "manifest.json"));
  // --jobs alone may differ (each node has its own cores).
  const Result ok = RunShell(
      "timeout 120 " + Mpirun() + " -np 1 " + common + " --jobs 1 : -np 1 " + common + " --jobs 2",
      "jobs");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(Manifest(out)["status"], "complete");
}

// --mpi-timeout is checked like any option: at least 1 s, at most a day.
TEST_F(MpiReliabilityCli, MpiTimeoutOutOfRangeIsRefused) {
  const Result r = Run("sweep " + OneGroup(1.0).string() +
                       " --seeds 1 --mpi --mpi-timeout 0 --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--mpi-timeout"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("86400"), std::string::npos) << r.err;  // the range
}

}  // namespace
