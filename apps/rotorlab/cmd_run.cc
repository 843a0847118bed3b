// `rotorlab run EXPERIMENT --out DIR [--jobs N] [--logs] [--resume] [--overwrite] [--quiet]
//                         [--seeds N] [--set key=value]...`
// `rotorlab reproduce --out DIR [...the same options]`: the built-in `reproduce` experiment.
//
// Output folder (docs/experiment-output.md):
//   manifest.json            code version, config hash, seeds, compiler and flags, times, machine
//   runs/<scenario>/<controller>/seed-<n>/result.json   one finished run (written last, atomically)
//   runs/.../log.csv         with --logs
//   metrics.csv, summary.json, summary.md   when every run is done
// Each run's result is written as soon as it finishes, so an interrupted experiment (Ctrl-C, kill)
// keeps every finished run; --resume reuses them (same config hash only) and runs the rest, ending
// with the same metrics.csv as an uninterrupted run.

#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "progress.h"
#include "rotorlab/config/builtin.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/experiment/runner.h"
#include "rotorlab/experiment/summary.h"
#include "rotorlab/io/csv_writer.h"
#include "rotorlab/io/experiment_writer.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/trace_writer.h"
#include "rotorlab_version.h"

namespace rotorlab::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitInterrupted = 130;

struct RunOptions {
  std::string experiment;  // file or built-in name; empty for reproduce
  std::string out_dir;
  int jobs = 0;
  std::optional<int> seeds;
  std::vector<std::string> overrides;
  bool logs = false;
  bool resume = false;
  bool overwrite = false;
  bool quiet = false;
  bool report = false;  // draw the figures and report.html at the end (cmd_report.cc)
};

std::atomic<bool> g_stop{false};

extern "C" void HandleStopSignal(int /*signal*/) {
  g_stop.store(true);
  // A second signal ends the process the usual way.
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

nlohmann::json MachineJson() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  utsname u{};
  uname(&u);
  return {{"hostname", host},
          {"cores", std::thread::hardware_concurrency()},
          {"os", fmt::format("{} {} {}", u.sysname, u.release, u.machine)}};
}

// Labels become folder names; anything but [A-Za-z0-9._-] becomes '_'.
std::string SafeName(const std::string& label) {
  std::string out = label;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) c = '_';
  }
  return out;
}

fs::path RunDir(const fs::path& out, const RunSpec& run) {
  return out / "runs" / SafeName(run.scenario) / SafeName(run.controller) /
         fmt::format("seed-{}", run.seed);
}

nlohmann::json ManifestJson(const ExperimentPlan& plan, const RunOptions& opt,
                            const std::string& started, const std::string& status, int jobs) {
  nlohmann::json studies = nlohmann::json::array();
  for (const auto& s : plan.studies) studies.push_back(s.name);
  return {{"experiment", plan.name},
          {"source", opt.experiment.empty() ? "builtin:reproduce" : opt.experiment},
          {"config_hash", plan.config_hash},
          {"seeds", plan.seeds},
          {"runs", plan.runs.size()},
          {"groups", plan.groups.size()},
          {"studies", studies},
          {"overrides", opt.overrides},
          {"rotorlab_version", ROTORLAB_VERSION},
          {"git", ROTORLAB_GIT_DESCRIBE},
          {"compiler", ROTORLAB_COMPILER},
          {"build_type", ROTORLAB_BUILD_TYPE},
          {"cxx_flags", ROTORLAB_CXX_FLAGS},
          {"jobs", jobs},
          {"started_utc", started},
          {"status", status},
          {"machine", MachineJson()}};
}

ExperimentPlan LoadPlan(const RunOptions& opt) {
  ExperimentLoadOptions load;
  load.seed_count = opt.seeds;
  load.overrides = opt.overrides;
  if (opt.experiment.empty()) return LoadBuiltinExperiment("reproduce", load);
  if (!fs::exists(opt.experiment) && FindBuiltinExperiment(opt.experiment)) {
    return LoadBuiltinExperiment(opt.experiment, load);
  }
  return LoadExperimentFile(opt.experiment, load);
}

// Bad input found before anything runs: one line, exit 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int RunExperimentCommand(const RunOptions& opt, const char* command) {
  ExperimentPlan plan;
  try {
    if (opt.seeds && *opt.seeds < 1) {
      throw ConfigError(ConfigError::Location{"--seeds", 0, "seeds"},
                        fmt::format("{} must be at least 1", *opt.seeds));
    }
    if (opt.jobs < 0) {
      throw ConfigError(ConfigError::Location{"--jobs", 0, "jobs"},
                        fmt::format("{} must be at least 1 (0 = all cores)", opt.jobs));
    }
    plan = LoadPlan(opt);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  }

  const fs::path out(opt.out_dir);
  const fs::path manifest_path = out / "manifest.json";
  std::vector<RunRecord> done;
  std::vector<bool> skip(plan.runs.size(), false);
  try {
    // Distinct labels must not share a folder.
    std::set<fs::path> dirs;
    for (const RunSpec& run : plan.runs) {
      if (!dirs.insert(RunDir(out, run)).second) {
        throw BadInput(
            fmt::format("{}: labels '{}' / '{}' map to a folder another run uses; "
                        "rename one",
                        opt.experiment, run.scenario, run.controller));
      }
    }
    if (fs::exists(manifest_path)) {
      if (opt.overwrite) {
        fs::remove_all(out / "runs");
        fs::remove_all(out / "figures");
        for (const char* f :
             {"manifest.json", "metrics.csv", "summary.json", "summary.md", "report.html"}) {
          fs::remove(out / f);
        }
      } else if (!opt.resume) {
        throw BadInput(
            fmt::format("{}: already holds an experiment (manifest.json); use --resume "
                        "to complete it, --overwrite to replace it, or another --out",
                        out.string()));
      } else {
        const nlohmann::json old = io::ReadJsonFile(manifest_path);
        const std::string old_hash = old.value("config_hash", "");
        if (old_hash != plan.config_hash) {
          throw BadInput(fmt::format(
              "{}: --resume: the folder holds experiment '{}' with config hash {}, this one is "
              "{}; the resolved runs differ (use --overwrite or another --out)",
              manifest_path.string(), old.value("experiment", "?"), old_hash, plan.config_hash));
        }
      }
    }
    if (opt.resume) {
      for (const RunSpec& run : plan.runs) {
        const fs::path result = RunDir(out, run) / "result.json";
        if (!fs::exists(result)) continue;
        if (opt.logs && !fs::exists(RunDir(out, run) / "log.csv")) continue;  // rerun for its log
        RunRecord record = io::RunRecordFromJson(io::ReadJsonFile(result));
        if (record.index != run.index || record.scenario != run.scenario ||
            record.controller != run.controller || record.seed != run.seed) {
          throw BadInput(fmt::format("{}: belongs to another run (index {}), not to run {}",
                                     result.string(), record.index, run.index));
        }
        skip[run.index] = true;
        done.push_back(std::move(record));
      }
    }
  } catch (const BadInput& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    return kExitBadInput;
  }

  const int jobs = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency());
  const std::string started = UtcNow();
  try {
    fs::create_directories(out);
    io::WriteJsonAtomic(manifest_path, ManifestJson(plan, opt, started, "running", jobs));
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    return kExitFailure;
  }

  std::map<std::string, std::size_t> per_scenario, already;
  for (const RunSpec& run : plan.runs) ++per_scenario[run.scenario];
  for (const RunRecord& r : done) ++already[r.scenario];
  ExperimentProgress progress(ExperimentProgress::DefaultMode(opt.quiet), plan.runs.size(),
                              per_scenario, already);

  g_stop.store(false);
  auto* old_int = std::signal(SIGINT, HandleStopSignal);
  auto* old_term = std::signal(SIGTERM, HandleStopSignal);
  RunnerOptions runner;
  runner.jobs = jobs;
  runner.stop = &g_stop;
  std::string write_error;
  std::vector<RunRecord> fresh;
  try {
    fresh = RunPlan(plan, runner, skip, [&](const RunRecord& record, const SimLog& log) {
      const RunSpec& run = plan.runs[record.index];
      const fs::path dir = RunDir(out, run);
      fs::create_directories(dir);
      if (opt.logs) io::WriteLogCsv(log, dir / "log.csv");
      if (run.seed == plan.seeds.front()) io::WriteRunTraces(dir, run.params, log);  // figures
      io::WriteFileAtomic(dir / "scenario.yaml", DumpScenarioYaml(run.params));
      io::WriteJsonAtomic(dir / "result.json", io::RunRecordToJson(record));  // completion mark
      progress.RunFinished(record.scenario);
    });
  } catch (const std::exception& e) {
    write_error = e.what();
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  progress.Finish();

  for (auto& r : fresh) done.push_back(std::move(r));
  std::sort(done.begin(), done.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  const bool complete = done.size() == plan.runs.size();

  if (!write_error.empty()) {
    io::WriteJsonAtomic(manifest_path, ManifestJson(plan, opt, started, "failed", jobs));
    fmt::print(stderr, "rotorlab {}: {} ({} of {} runs kept in {})\n", command, write_error,
               done.size(), plan.runs.size(), (out / "runs").string());
    return kExitFailure;
  }
  if (!complete) {
    nlohmann::json m = ManifestJson(plan, opt, started, "interrupted", jobs);
    m["runs_done"] = done.size();
    m["ended_utc"] = UtcNow();
    io::WriteJsonAtomic(manifest_path, m);
    fmt::print(stderr,
               "rotorlab {}: interrupted: {} of {} runs done and kept; rerun with --resume to "
               "finish\n",
               command, done.size(), plan.runs.size());
    return kExitInterrupted;
  }

  try {
    const ExperimentSummary summary = SummarizeExperiment(plan, done);
    io::WriteFileAtomic(out / "metrics.csv", io::FormatMetricsCsv(done));
    io::WriteJsonAtomic(out / "summary.json", io::SummaryToJson(plan, summary));
    io::WriteFileAtomic(out / "summary.md", io::FormatSummaryMarkdown(plan, summary));
    nlohmann::json m = ManifestJson(plan, opt, started, "complete", jobs);
    m["runs_done"] = done.size();
    m["runs_resumed"] = done.size() - fresh.size();
    m["ended_utc"] = UtcNow();
    io::WriteJsonAtomic(manifest_path, m);
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    return kExitFailure;
  }
  std::size_t diverged = 0;
  for (const auto& r : done) diverged += r.diverged() ? 1 : 0;
  if (!opt.quiet) {
    fmt::print("{}: {} runs ({} groups x {} seeds), {} diverged -> {}\n", plan.name, done.size(),
               plan.groups.size(), plan.seeds.size(), diverged, (out / "summary.md").string());
  }
  if (opt.report) return WriteExperimentReport(out.string(), opt.jobs, "gnuplot", opt.quiet);
  return kExitOk;
}

void AddCommonOptions(CLI::App* cmd, RunOptions& opt) {
  cmd->add_option("--out", opt.out_dir, "output directory")->required();
  cmd->add_option("--jobs", opt.jobs, "worker threads (default: all cores)");
  cmd->add_option("--seeds", opt.seeds, "use seeds 1..N instead of the experiment's");
  cmd->add_option("--set", opt.overrides,
                  "override a scenario key in every run: dotted.key=value (repeatable)");
  cmd->add_flag("--logs", opt.logs, "also write each run's log.csv under DIR/runs/");
  cmd->add_flag("--resume", opt.resume, "keep the finished runs in DIR and run the rest");
  cmd->add_flag("--overwrite", opt.overwrite, "replace an experiment already in DIR");
  cmd->add_flag("--quiet", opt.quiet, "no progress output");
}

}  // namespace

void RegisterRun(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run an experiment (scenarios x controllers x seeds); write metrics.csv and summaries");
  cmd->add_option("experiment", opt->experiment,
                  "experiment YAML file (docs/experiment-format.md) or a built-in name")
      ->required();
  AddCommonOptions(cmd, *opt);
  cmd->add_flag("--report", opt->report, "also draw the figures and DIR/report.html at the end");
  cmd->callback([opt, &exit_code] { exit_code = RunExperimentCommand(*opt, "run"); });
}

void RegisterReproduce(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand(
      "reproduce", "Run the paper's experiments (the built-in `reproduce` experiment)");
  AddCommonOptions(cmd, *opt);
  opt->report = true;
  cmd->add_flag_callback(
      "--no-report", [opt] { opt->report = false; }, "skip the figures and DIR/report.html");
  cmd->callback([opt, &exit_code] {
    opt->experiment.clear();
    exit_code = RunExperimentCommand(*opt, "reproduce");
  });
}

}  // namespace rotorlab::cli
