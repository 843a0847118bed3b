#include "experiment_session.h"

#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <ctime>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

#include "cli_support.h"
#include "commands.h"
#include "integer_options.h"
#include "progress.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/experiment/runner.h"
#include "rotorlab/experiment/summary.h"
#include "rotorlab/experiment/timing.h"
#include "rotorlab/io/csv_writer.h"
#include "rotorlab/io/experiment_writer.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/trace_writer.h"
#include "rotorlab/plugin/plugin_loader.h"
#include "rotorlab_version.h"
#include "study_tuning.h"

namespace rotorlab::cli {
namespace {

namespace fs = std::filesystem;

nlohmann::json MachineJson() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  utsname u{};
  uname(&u);
  return {{"hostname", host},
          {"cores", std::thread::hardware_concurrency()},
          {"os", fmt::format("{} {} {}", u.sysname, u.release, u.machine)}};
}

// Everything one execution needs, in one place for its steps.
class Session {
 public:
  Session(const ExperimentPlan& plan, const SessionOptions& opt, const SweepSession* sweep)
      : plan_(plan),
        opt_(opt),
        sweep_(sweep != nullptr ? sweep->sweep : nullptr),
        shard_(sweep != nullptr ? sweep->shard : std::nullopt),
        mpi_(sweep != nullptr ? sweep->mpi : nullptr),
        writer_(mpi_ == nullptr || mpi_->root()),
        out_(opt.out_dir),
        manifest_path_(out_ / "manifest.json"),
        jobs_(opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency())) {
    const Shard shard = shard_.value_or(Shard{});
    for (const RunSpec& run : plan_.runs) {
      if (!InShard(run.index, shard)) continue;
      ++slice_runs_;
      ++per_scenario_[run.scenario];
    }
  }

  int Execute();

 private:
  bool sweep() const { return sweep_ != nullptr; }
  fs::path Dir(const RunSpec& run) const { return RunDir(out_, run, sweep()); }
  int Prepare();
  nlohmann::json Manifest(const std::string& status) const;
  void OnRunDone(const RunRecord& record, const SimLog* log);
  void WriteResults();
  void RunTimingPass(ExperimentSummary& summary) const;
  int Collective(int code) const { return mpi_ != nullptr ? mpi_->BroadcastInt(code) : code; }

  ExperimentPlan plan_;  // a copy: a tuned study's runs get their tuned values (study_tuning.h)
  const SessionOptions& opt_;
  const SweepPlan* sweep_;
  std::optional<Shard> shard_;
  const MpiWorld* mpi_;
  bool writer_;  // this process writes the result files (rank 0 under MPI)
  fs::path out_;
  fs::path manifest_path_;
  int jobs_;
  std::size_t slice_runs_ = 0;  // runs of this shard (all without --shard)
  std::map<std::string, std::size_t> per_scenario_;
  std::vector<RunRecord> done_;
  std::vector<bool> resumed_;
  std::string started_;
  std::unique_ptr<ExperimentProgress> progress_;
};

nlohmann::json Session::Manifest(const std::string& status) const {
  nlohmann::json studies = nlohmann::json::array();
  for (const auto& s : plan_.studies) studies.push_back(s.name);
  nlohmann::json m = {{"experiment", plan_.name},
                      {"source", opt_.source},
                      {"config_hash", plan_.config_hash},
                      {"seeds", plan_.seeds},
                      {"runs", plan_.runs.size()},
                      {"groups", plan_.groups.size()},
                      {"studies", studies},
                      {"overrides", opt_.overrides},
                      {"jobs", jobs_},
                      {"started_utc", started_},
                      {"status", status}};
  m.update(BuildAndMachineJson());
  if (sweep()) {
    nlohmann::json grid = nlohmann::json::array();
    for (const GridAxis& axis : sweep_->grid) {
      grid.push_back({{"key", axis.key}, {"values", axis.values}});
    }
    m["command"] = "sweep";
    m["grid"] = std::move(grid);
    m["grid_points"] = sweep_->points();
    m["shard"] = shard_ ? nlohmann::json{{"index", shard_->index}, {"count", shard_->count}}
                        : nlohmann::json(nullptr);
    m["shard_runs"] = slice_runs_;
    m["mpi_ranks"] = mpi_ != nullptr ? mpi_->size() : 1;
  }
  return m;
}

// The folder, on the writing process only: refuse what would lose results, collect what --resume
// reuses, then write the manifest. Returns an exit code; prints its own message.
int Session::Prepare() {
  resumed_.assign(plan_.runs.size(), false);
  const char* command = opt_.command.c_str();
  try {
    // Distinct labels must not share a folder.
    std::set<fs::path> dirs;
    for (const RunSpec& run : plan_.runs) {
      if (!dirs.insert(Dir(run)).second) {
        throw BadInput(
            fmt::format("{}: labels '{}' / '{}' map to a folder another run uses; "
                        "rename one",
                        opt_.source, run.scenario, run.controller));
      }
    }
    if (fs::exists(manifest_path_)) {
      if (opt_.overwrite) {
        fs::remove_all(out_ / "runs");
        fs::remove_all(out_ / "figures");  // no stale report beside new results
        fs::remove_all(out_ / "tuned");
        for (const char* f : {"manifest.json", "metrics.csv", "summary.json", "summary.md",
                              "plan.json", "report.html"}) {
          fs::remove(out_ / f);
        }
      } else if (!opt_.resume) {
        throw BadInput(
            fmt::format("{}: already holds an experiment (manifest.json); use --resume "
                        "to complete it, --overwrite to replace it, or another --out",
                        out_.string()));
      } else {
        const nlohmann::json old = io::ReadJsonFile(manifest_path_);
        const std::string old_hash = old.value("config_hash", "");
        if (old_hash != plan_.config_hash) {
          throw BadInput(fmt::format(
              "{}: --resume: the folder holds experiment '{}' with config hash {}, this one is "
              "{}; the resolved runs differ (use --overwrite or another --out)",
              manifest_path_.string(), old.value("experiment", "?"), old_hash, plan_.config_hash));
        }
        CheckPluginsMatch(old, manifest_path_.string(), "--resume");
        const nlohmann::json no_shard(nullptr);
        const nlohmann::json& old_shard = old.contains("shard") ? old["shard"] : no_shard;
        const nlohmann::json new_shard = Manifest("")["shard"];
        if (sweep() && old_shard != new_shard) {
          const auto name = [](const nlohmann::json& s) {
            return s.is_object()
                       ? fmt::format("shard {}/{}", s.value("index", 0), s.value("count", 0))
                       : std::string("the whole sweep");
          };
          throw BadInput(
              fmt::format("{}: --resume: the folder holds {} of this sweep, not {} "
                          "(use another --out)",
                          manifest_path_.string(), name(old_shard), name(new_shard)));
        }
      }
    }
    if (opt_.resume) {
      const Shard shard = shard_.value_or(Shard{});
      for (const RunSpec& run : plan_.runs) {
        if (!InShard(run.index, shard)) continue;
        const fs::path result = Dir(run) / "result.json";
        if (!fs::exists(result)) continue;
        if (opt_.logs && !fs::exists(Dir(run) / "log.csv")) continue;  // rerun for its log
        RunRecord record = io::RunRecordFromJson(io::ReadJsonFile(result));
        if (record.index != run.index || record.scenario != run.scenario ||
            record.controller != run.controller || record.seed != run.seed) {
          throw BadInput(fmt::format("{}: belongs to another run (index {}), not to run {}",
                                     result.string(), record.index, run.index));
        }
        resumed_[run.index] = true;
        done_.push_back(std::move(record));
      }
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    return kExitBadInput;
  }

  started_ = UtcNow();
  try {
    fs::create_directories(out_);
    // plan.json before the manifest: a folder with a manifest always has its plan.
    if (sweep()) io::WriteJsonAtomic(out_ / "plan.json", io::SweepPlanToJson(*sweep_));
    io::WriteJsonAtomic(manifest_path_, Manifest("running"));
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    return kExitFailure;
  }
  return kExitOk;
}

// Called once per finished run, serialised: the runner's callback, or under MPI rank 0's for every
// rank's runs (log null for the other ranks' runs: they wrote their own log.csv). The one place a
// finished run is handled, for run, reproduce and sweep alike: per-run additions go here.
void Session::OnRunDone(const RunRecord& record, const SimLog* log) {
  const RunSpec& run = plan_.runs[record.index];
  const fs::path dir = Dir(run);
  if (log != nullptr && opt_.logs) {
    fs::create_directories(dir);
    io::WriteLogCsv(*log, dir / "log.csv");
  }
  if (log != nullptr && opt_.traces && run.seed == plan_.seeds.front()) {
    fs::create_directories(dir);
    io::WriteRunTraces(dir, run.params, *log);  // what `rotorlab report` draws
  }
  if (!writer_) return;
  fs::create_directories(dir);
  io::WriteFileAtomic(dir / "scenario.yaml", DumpScenarioYaml(run.params));
  io::WriteJsonAtomic(dir / "result.json", io::RunRecordToJson(record));  // completion mark
  progress_->RunFinished(record.scenario);
}

// The end of a complete experiment, for run, reproduce and sweep alike: the result files (then
// Execute writes the manifest that says so). End-of-experiment additions go here.
void Session::WriteResults() {
  if (!sweep()) {
    ExperimentSummary summary = SummarizeExperiment(plan_, done_);
    RunTimingPass(summary);
    io::WriteFileAtomic(out_ / "metrics.csv", io::FormatMetricsCsv(done_));
    io::WriteJsonAtomic(out_ / "summary.json", io::SummaryToJson(plan_, summary));
    io::WriteFileAtomic(out_ / "summary.md", io::FormatSummaryMarkdown(plan_, summary));
  } else if (!shard_) {
    const SweepSummary summary = SummarizeSweep(*sweep_, done_);
    io::WriteFileAtomic(out_ / "metrics.csv", io::FormatSweepMetricsCsv(*sweep_, done_));
    io::WriteJsonAtomic(out_ / "summary.json", io::SweepSummaryToJson(*sweep_, summary));
    io::WriteFileAtomic(out_ / "summary.md", io::FormatSweepSummaryMarkdown(*sweep_, summary));
  }
  // A shard writes no table: its runs alone would summarise a slice (rotorlab merge combines).
}

// The Table 6 execution time (experiment/timing.h): every group's controller replayed on its own
// recorded inputs on this thread, in interleaved rounds (repetition r of every group, then r + 1),
// after every run has finished (so no other run competes for the machine).
void Session::RunTimingPass(ExperimentSummary& summary) const {
  if (!opt_.quiet) {
    fmt::print(stderr, "{}: timing pass: {} controllers replayed on recorded inputs\n", plan_.name,
               plan_.groups.size());
  }
  rotorlab::RunTimingPass(plan_, summary);
}

int Session::Execute() {
  const char* command = opt_.command.c_str();
  int code = writer_ ? Prepare() : kExitOk;
  code = Collective(code);
  if (code != kExitOk) return code;
  // Tuned studies are tuned first (never in a sweep: cmd_sweep refuses them).
  if (writer_ && !sweep() && HasTunedStudies(plan_)) {
    code = TuneStudies(plan_, out_, jobs_, opt_.quiet, opt_.resume);
    if (code != kExitOk) {
      try {
        nlohmann::json m = Manifest(code == kExitInterrupted ? "interrupted" : "failed");
        m["runs_done"] = 0;
        io::WriteJsonAtomic(manifest_path_, m);
      } catch (const std::exception&) {
        // The message TuneStudies printed matters more.
      }
      return code;
    }
  }
  if (mpi_ != nullptr) mpi_->Broadcast(resumed_);
  if (resumed_.size() != plan_.runs.size()) resumed_.assign(plan_.runs.size(), false);

  std::vector<bool> skip =
      SliceSkipMask(plan_.runs.size(), shard_.value_or(Shard{}), mpi_ != nullptr ? mpi_->rank() : 0,
                    mpi_ != nullptr ? mpi_->size() : 1);
  for (std::size_t i = 0; i < skip.size(); ++i) skip[i] = skip[i] || resumed_[i];

  std::map<std::string, std::size_t> already;
  for (const RunRecord& r : done_) ++already[r.scenario];
  progress_ = std::make_unique<ExperimentProgress>(
      writer_ ? ExperimentProgress::DefaultMode(opt_.quiet) : ExperimentProgress::Mode::kQuiet,
      slice_runs_, per_scenario_, already);

  StopOnSignal stop_on_signal;
  std::atomic<bool>* const stop = &StopOnSignal::Flag();
  std::string error;
  std::vector<RunRecord> fresh;
  const auto on_run_done = [this](const RunRecord& record, const SimLog* log) {
    OnRunDone(record, log);
  };
  if (mpi_ != nullptr) {
    MpiWorld::Outcome outcome = mpi_->Run(plan_, jobs_, stop, skip, on_run_done);
    fresh = std::move(outcome.records);
    error = std::move(outcome.error);
  } else {
    RunnerOptions runner;
    runner.jobs = jobs_;
    runner.stop = stop;
    try {
      fresh = RunPlan(plan_, runner, skip, [&](const RunRecord& record, const SimLog& log) {
        on_run_done(record, &log);
      });
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  stop_on_signal.Restore();
  progress_->Finish();
  if (!writer_) {
    // Rank 0 reports a failure (this rank's included) and aborts every rank.
    return Collective(kExitOk);
  }

  const std::size_t resumed_runs = done_.size();
  for (auto& r : fresh) done_.push_back(std::move(r));
  std::sort(done_.begin(), done_.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  const bool complete = done_.size() == slice_runs_;

  if (!error.empty()) {
    try {
      nlohmann::json m = Manifest("failed");
      m["runs_done"] = done_.size();
      io::WriteJsonAtomic(manifest_path_, m);
    } catch (const std::exception&) {
      // The message below matters more; the runs are kept either way.
    }
    const std::string message =
        fmt::format("rotorlab {}: {} ({} of {} runs kept in {})", command, error, done_.size(),
                    slice_runs_, (out_ / "runs").string());
    if (mpi_ != nullptr) mpi_->Abort(message);
    fmt::print(stderr, "{}\n", message);
    return kExitFailure;
  }
  if (!complete) {
    try {
      nlohmann::json m = Manifest("interrupted");
      m["runs_done"] = done_.size();
      m["ended_utc"] = UtcNow();
      io::WriteJsonAtomic(manifest_path_, m);
    } catch (const std::exception& e) {
      // Caught here so that under MPI every rank still reaches the last collective.
      fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
      return Collective(kExitFailure);
    }
    fmt::print(stderr,
               "rotorlab {}: interrupted: {} of {} runs done and kept; rerun with --resume to "
               "finish\n",
               command, done_.size(), slice_runs_);
    return Collective(kExitInterrupted);
  }

  try {
    WriteResults();
    nlohmann::json m = Manifest("complete");
    m["runs_done"] = done_.size();
    m["runs_resumed"] = resumed_runs;
    m["ended_utc"] = UtcNow();
    io::WriteJsonAtomic(manifest_path_, m);
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    return Collective(kExitFailure);
  }
  std::size_t diverged = 0;
  for (const auto& r : done_) diverged += r.diverged() ? 1 : 0;
  if (!opt_.quiet) {
    if (!sweep()) {
      fmt::print("{}: {} runs ({} groups x {} seeds), {} diverged -> {}\n", plan_.name,
                 done_.size(), plan_.groups.size(), plan_.seeds.size(), diverged,
                 (out_ / "summary.md").string());
    } else if (!shard_) {
      fmt::print("{}: {} runs ({} grid points x {} groups x {} seeds), {} diverged -> {}\n",
                 plan_.name, done_.size(), sweep_->points(), plan_.groups.size(),
                 plan_.seeds.size(), diverged, (out_ / "summary.md").string());
    } else {
      fmt::print(
          "{}: shard {}/{}: {} of {} runs, {} diverged -> {} (combine the shards with "
          "rotorlab merge)\n",
          plan_.name, shard_->index, shard_->count, done_.size(), plan_.runs.size(), diverged,
          out_.string());
    }
  }
  return Collective(kExitOk);
}

}  // namespace

std::string UtcNow() {
  return io::UtcNow();
}

nlohmann::json PluginsJson() {
  nlohmann::json plugins = nlohmann::json::array();
  for (const LoadedPlugin* p : LoadedPlugins()) {
    plugins.push_back({{"path", p->path}, {"content_hash", p->content_hash}, {"kinds", p->kinds}});
  }
  return plugins;
}

nlohmann::json BuildAndMachineJson() {
  return {{"rotorlab_version", ROTORLAB_VERSION},
          {"git", ROTORLAB_GIT_DESCRIBE},
          {"compiler", ROTORLAB_COMPILER},
          {"build_type", ROTORLAB_BUILD_TYPE},
          {"cxx_flags", ROTORLAB_CXX_FLAGS},
          {"machine", MachineJson()},
          {"plugins", PluginsJson()}};
}

void CheckPluginsMatch(const nlohmann::json& manifest, const std::string& where,
                       const std::string& what) {
  if (!manifest.contains("plugins") || !manifest["plugins"].is_array()) return;
  const std::vector<const LoadedPlugin*> loaded = LoadedPlugins();
  for (const nlohmann::json& p : manifest["plugins"]) {
    const std::string path = p.value("path", "");
    const std::string hash = p.value("content_hash", "");
    const auto now = std::find_if(loaded.begin(), loaded.end(),
                                  [&](const LoadedPlugin* l) { return l->path == path; });
    if (now == loaded.end()) {
      throw BadInput(
          fmt::format("{}: {}: the runs there used plugin {}, which is not loaded now "
                      "(give it with --plugin)",
                      where, what, path));
    }
    if ((*now)->content_hash != hash) {
      throw BadInput(
          fmt::format("{}: {}: plugin {} changed since the runs there were made "
                      "(content hash {}, now {}); use --overwrite or another --out",
                      where, what, path, hash, (*now)->content_hash));
    }
  }
}

fs::path RunDir(const fs::path& out, const RunSpec& run, bool sweep) {
  return io::RunDirectory(out, run, sweep);
}

int RunExperimentSession(const ExperimentPlan& plan, const SessionOptions& opt,
                         const SweepSession* sweep) {
  return Session(plan, opt, sweep).Execute();
}

void AddSessionOptions(CLI::App* cmd, SessionOptions& session, const std::string& jobs_help) {
  cmd->add_option("--out", session.out_dir, "output directory")->required();
  AddDecimalOption(cmd, "--jobs", session.jobs, jobs_help, 0, MaxOf<int>());
  cmd->add_option("--set", session.overrides,
                  "override a scenario key in every run: dotted.key=value (repeatable)");
  cmd->add_flag("--logs", session.logs, "also write each run's log.csv under DIR/runs/");
  cmd->add_flag("--resume", session.resume, "keep the finished runs in DIR and run the rest");
  cmd->add_flag("--overwrite", session.overwrite, "replace an experiment already in DIR");
  cmd->add_flag("--quiet", session.quiet, "no progress output");
}

}  // namespace rotorlab::cli
