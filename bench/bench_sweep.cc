// Sweep benchmarks (issue 8): a 200-run plan (S1 x dlsdf x 200 seeds) through RunPlan with one and
// two worker threads (target: --jobs 2 at least 1.8x faster), and the peak memory of a 2,000-run
// sweep of the CLI, read from the child's rusage (target under 200 MB).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "bench_support.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/experiment/runner.h"

extern char** environ;

namespace rotorlab::bench {
namespace {

namespace fs = std::filesystem;

constexpr int kSweepRuns = 200;
// Shortened: 200 whole 100-s runs (simulate + score) take about 40 s per repetition at --jobs 1.
constexpr double kSweepHorizonS = 10.0;
constexpr int kMemorySweepRuns = 2000;
// The full 100-s horizon (about 90 s on two cores): each worker's reused log grows with the horizon
// (62 columns at 1 kHz: 50 MB at 100 s), what the CLI keeps per run does not, so a shortened
// horizon would understate the peak.
constexpr double kMemorySweepHorizonS = 100.0;
constexpr int kMemorySweepJobs = 2;

// S1 x dlsdf on seeds 1..runs, every run cut to horizon_s (S1's disturbance starts at 25 s).
std::string SweepExperimentYaml(std::string_view name, int runs, double horizon_s) {
  return fmt::format(
      "name: {0}\n"
      "description: \"benchmark sweep: S1 x dlsdf x {1} seeds, {2} s horizon\"\n"
      "seeds: {{first: 1, count: {1}}}\n"
      "set: [horizon_s={2}]\n"
      "scenarios: [s1-paper]\n"
      "controllers: [dlsdf]\n",
      name, runs, horizon_s);
}

const ExperimentPlan& SweepPlan() {
  static const ExperimentPlan plan =
      ParseExperiment(SweepExperimentYaml("bench-sweep", kSweepRuns, kSweepHorizonS),
                      "bench-sweep.yaml", fs::current_path());
  return plan;
}

// User + system CPU seconds of every thread of this process so far.
struct ProcessCpu {
  double user_s = 0.0;
  double system_s = 0.0;
};
ProcessCpu ProcessCpuNow() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  auto seconds = [](const timeval& tv) {
    return static_cast<double>(tv.tv_sec) + 1e-6 * tv.tv_usec;
  };
  return {seconds(ru.ru_utime), seconds(ru.ru_stime)};
}

// One iteration per repetition: a sweep is long enough to time on its own. Wall time, since the
// work runs on the pool's threads, not the benchmark's. `cores_used` (process CPU seconds per wall
// second) tells a busy machine (jobs 2 below 2 cores: the threads waited for a core) from
// contention inside the process (2 cores used, yet no faster); `system_share` is the kernel's part
// of that CPU time (page faults of fresh allocations, mostly).
void BM_Sweep200(benchmark::State& state) {
  const ExperimentPlan& plan = SweepPlan();
  RunnerOptions options;
  options.jobs = static_cast<int>(state.range(0));
  double simulated_s = 0.0;
  double wall_s = 0.0;
  ProcessCpu cpu;
  std::size_t diverged = 0;
  for (auto _ : state) {
    const ProcessCpu cpu0 = ProcessCpuNow();
    const auto start = std::chrono::steady_clock::now();
    std::vector<RunRecord> records = RunPlan(plan, options, {}, nullptr);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const ProcessCpu cpu1 = ProcessCpuNow();
    cpu.user_s += cpu1.user_s - cpu0.user_s;
    cpu.system_s += cpu1.system_s - cpu0.system_s;
    benchmark::DoNotOptimize(records);
    diverged = 0;
    for (const RunRecord& r : records) {
      simulated_s += r.end_time_s;
      if (r.diverged()) ++diverged;
    }
  }
  const double cpu_s = cpu.user_s + cpu.system_s;
  state.counters["runs"] = static_cast<double>(plan.runs.size());
  state.counters["horizon_s"] = kSweepHorizonS;
  state.counters["diverged"] = static_cast<double>(diverged);
  state.counters["cores_used"] = wall_s > 0.0 ? cpu_s / wall_s : 0.0;
  state.counters["system_share"] = cpu_s > 0.0 ? cpu.system_s / cpu_s : 0.0;
  state.counters["real_time_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sweep200)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// The command the memory bound is about: a 2,000-run `rotorlab sweep`.
std::vector<std::string> MemorySweepCommand(const fs::path& cli, const fs::path& experiment,
                                            const fs::path& out_dir) {
  return {cli.string(),
          "sweep",
          experiment.string(),
          "--seeds",
          std::to_string(kMemorySweepRuns),
          "--out",
          out_dir.string(),
          "--quiet",
          "--jobs",
          std::to_string(kMemorySweepJobs)};
}

struct ChildUsage {
  int exit_code = -1;  // 128 + signal when it was killed
  long max_rss_kib = 0;
  std::string error;  // set when it could not be started
};

// Runs argv[0] with stdout discarded (stderr kept, so a failure explains itself) and returns its
// own rusage: wait4 reports this child alone, whatever else the suite ran before.
ChildUsage RunChild(const std::vector<std::string>& argv) {
  ChildUsage usage;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    usage.error = fmt::format("cannot start {}: {}", argv[0], std::strerror(rc));
    return usage;
  }
  int status = 0;
  rusage ru{};
  while (wait4(pid, &status, 0, &ru) < 0) {
    if (errno != EINTR) {
      usage.error = fmt::format("wait4: {}", std::strerror(errno));
      return usage;
    }
  }
  usage.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  usage.max_rss_kib = ru.ru_maxrss;  // Linux: kibibytes
  return usage;
}

// A fresh folder under the system's temporary directory, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "rotorlab-bench-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::system_error(errno, std::generic_category(), "mkdtemp " + pattern);
    }
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void BM_Sweep2000PeakMemory(benchmark::State& state) {
  const fs::path& cli = CliPath();
  if (cli.empty() || !fs::exists(cli)) {
    state.SkipWithError(
        fmt::format("no rotorlab CLI at '{}' (--rotorlab_cli=PATH)", cli.string()).c_str());
    return;
  }
  // One iteration (set below), so the experiment file is written before the timed loop.
  const TempDir dir;
  const fs::path experiment = dir.path() / "bench-memory.yaml";
  std::ofstream(experiment) << SweepExperimentYaml("bench-memory", kMemorySweepRuns,
                                                   kMemorySweepHorizonS);
  const auto command = MemorySweepCommand(cli, experiment, dir.path() / "out");
  ChildUsage usage;
  for (auto _ : state) {
    usage = RunChild(command);
  }
  if (!usage.error.empty()) {
    state.SkipWithError(usage.error.c_str());
    return;
  }
  if (usage.exit_code != 0) {
    state.SkipWithError(fmt::format("rotorlab exited with {}", usage.exit_code).c_str());
    return;
  }
  state.counters["peak_rss_MB"] = static_cast<double>(usage.max_rss_kib) * 1024.0 / 1e6;
  state.counters["runs"] = kMemorySweepRuns;
  state.counters["horizon_s"] = kMemorySweepHorizonS;
  state.counters["jobs"] = kMemorySweepJobs;
}
BENCHMARK(BM_Sweep2000PeakMemory)
    ->Iterations(1)
    ->Repetitions(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace rotorlab::bench
