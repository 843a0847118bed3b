#include "experiment_session.h"

#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <ctime>
#include <map>
#include <new>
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
#include "rotorlab/io/output_folder.h"
#include "rotorlab/io/run_record_reader.h"
#include "rotorlab/io/trace_writer.h"
#include "rotorlab/plugin/plugin_loader.h"
#include "rotorlab/sim/run_memory.h"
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
  int CheckMemory();
  int Prepare();
  nlohmann::json Manifest(const std::string& status) const;
  void OnRunDone(const RunRecord& record, const SimLog* log);
  void WriteResults();
  void WriteResultFiles(const std::string& metrics, const nlohmann::json& summary,
                        const std::string& markdown);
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
  std::size_t slice_runs_ = 0;           // runs of this shard (all without --shard)
  std::uint64_t largest_run_bytes_ = 0;  // RunMemoryOf's largest total over the slice
  std::map<std::string, std::size_t> per_scenario_;
  std::vector<RunRecord> done_;
  std::size_t written_ = 0;  // result.json files this execution wrote (all ranks' under MPI)
  std::vector<bool> resumed_;
  std::string started_;
  std::unique_ptr<ExperimentProgress> progress_;
  std::unique_ptr<io::OutputFolder> folder_;  // the lock and the journal, for the whole command
  nlohmann::json files_ = nlohmann::json::object();  // the manifest's "files" (ResultFilesJson)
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
  if (!files_.empty()) m["files"] = files_;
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

// Before anything is written: every worker thread holds one run's log at a time (and only that:
// a run's log is dropped once it is scored and its files written, with or without --logs), so the
// command needs min(jobs, runs) times the largest run's memory (docs/log-format.md#memory).
int Session::CheckMemory() {
  const Shard shard = shard_.value_or(Shard{});
  const RunSpec* largest = nullptr;
  std::uint64_t largest_bytes = 0;
  for (const RunSpec& run : plan_.runs) {
    if (!InShard(run.index, shard)) continue;
    const std::uint64_t bytes = RunMemoryOf(run.params).total();
    if (largest == nullptr || bytes > largest_bytes) {
      largest = &run;
      largest_bytes = bytes;
    }
  }
  if (largest == nullptr) return kExitOk;
  largest_run_bytes_ = largest_bytes;
  const int ranks_here = mpi_ != nullptr ? mpi_->size() : 1;
  const std::size_t per_rank = (slice_runs_ + static_cast<std::size_t>(ranks_here) - 1) /
                               static_cast<std::size_t>(ranks_here);
  const std::uint64_t at_once = std::max<std::uint64_t>(
      1, std::min<std::uint64_t>(static_cast<std::uint64_t>(jobs_), per_rank));
  const std::string shortfall = RunMemoryShortfall(largest->params, at_once);
  if (shortfall.empty()) return kExitOk;
  fmt::print(stderr, "rotorlab {}: {}: {} / {}: {}\n", opt_.command, opt_.source, largest->scenario,
             largest->controller, shortfall);
  return kExitBadInput;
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
    // The folder: locked for the whole command, refused unless rotorlab made it
    // (io/output_folder.h).
    io::FolderRequest request;
    request.kind = "experiment";
    request.config_hash = plan_.config_hash;
    request.overwrite = opt_.overwrite;
    request.resume = opt_.resume;
    request.resumable = true;
    if (!opt_.source.starts_with("builtin:")) request.inputs.push_back(opt_.source);
    try {
      folder_ = io::OutputFolder::Open(out_, request);
    } catch (const io::FolderRefused&) {
      throw;
    } catch (const std::exception& e) {
      fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
      return kExitFailure;
    }
    if (opt_.resume && fs::exists(manifest_path_)) {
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
    if (opt_.resume) {
      // Every result is checked before it is trusted (io/run_record_reader.h); one that is
      // truncated, corrupt, edited, from another configuration or another run is run again.
      const Shard shard = shard_.value_or(Shard{});
      for (const RunSpec& run : plan_.runs) {
        if (!InShard(run.index, shard)) continue;
        const fs::path result = Dir(run) / "result.json";
        if (!fs::exists(result)) continue;
        if (opt_.logs && !fs::exists(Dir(run) / "log.csv")) continue;  // rerun for its log
        io::CheckedRunResult checked = io::ReadRunResult(result, plan_.config_hash);
        if (checked.record) {
          const RunRecord& record = *checked.record;
          if (record.index != run.index || record.scenario != run.scenario ||
              record.controller != run.controller || record.seed != run.seed()) {
            checked.problem = fmt::format("belongs to another run (index {}), not to run {}",
                                          record.index, run.index);
            checked.record.reset();
          }
        }
        if (!checked.record) {
          fmt::print(stderr, "rotorlab {}: warning: {}: {}; running it again\n", command,
                     result.string(), checked.problem);
          continue;
        }
        resumed_[run.index] = true;
        done_.push_back(std::move(*checked.record));
      }
    }
  } catch (const fs::filesystem_error& e) {
    // Removing or reading the folder failed (a read-only file system, permissions): an I/O
    // failure, not bad input.
    fmt::print(stderr, "rotorlab {}: {}\n", command, DescribeIoError(e));
    return kExitFailure;
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    return kExitBadInput;
  }

  started_ = UtcNow();
  try {
    fs::create_directories(out_);
    // plan.json before the manifest: a folder with a manifest always has its plan.
    if (sweep()) {
      const std::string plan_text = io::FormatJson(io::SweepPlanToJson(*sweep_));
      io::WriteFileAtomic(out_ / "plan.json", plan_text);
      files_["plan.json"] = {{"checksum", io::ContentChecksum(plan_text)}};
    }
    io::WriteJsonAtomic(manifest_path_, Manifest("running"));
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, DescribeIoError(e));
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
  // Another MPI rank wrote this run's log.csv: the journal lists it all the same.
  if (log == nullptr && opt_.logs && folder_) folder_->NoteWritten(dir / "log.csv");
  if (log != nullptr && opt_.logs) {
    fs::create_directories(dir);
    io::WriteLogCsv(*log, dir / "log.csv");
  }
  if (log != nullptr && opt_.traces && run.seed() == plan_.seeds.front()) {
    fs::create_directories(dir);
    io::WriteRunTraces(dir, run.params, *log);  // what `rotorlab report` draws
  }
  if (!writer_) return;
  fs::create_directories(dir);
  io::WriteFileAtomic(dir / "scenario.yaml", DumpScenarioYaml(run.params));
  io::WriteJsonAtomic(dir / "result.json",
                      io::RunResultJson(record, plan_.config_hash));  // completion mark
  ++written_;
  progress_->RunFinished(record.scenario);
}

// The end of a complete experiment, for run, reproduce and sweep alike: the result files (then
// Execute writes the manifest that says so). End-of-experiment additions go here.
void Session::WriteResults() {
  if (!sweep()) {
    ExperimentSummary summary = SummarizeExperiment(plan_, done_);
    RunTimingPass(summary);
    WriteResultFiles(io::FormatMetricsCsv(done_), io::SummaryToJson(plan_, summary),
                     io::FormatSummaryMarkdown(plan_, summary));
  } else if (!shard_) {
    const SweepSummary summary = SummarizeSweep(*sweep_, done_);
    WriteResultFiles(io::FormatSweepMetricsCsv(*sweep_, done_),
                     io::SweepSummaryToJson(*sweep_, summary),
                     io::FormatSweepSummaryMarkdown(*sweep_, summary));
  }
  // A shard writes no table: its runs alone would summarise a slice (rotorlab merge combines).
}

// metrics.csv, summary.json, summary.md, and their row count and checksums for the manifest, which
// `rotorlab report` and `merge` check before they trust the files.
void Session::WriteResultFiles(const std::string& metrics, const nlohmann::json& summary,
                               const std::string& markdown) {
  const std::string summary_text = io::FormatJson(summary);
  io::WriteFileAtomic(out_ / "metrics.csv", metrics);
  io::WriteFileAtomic(out_ / "summary.json", summary_text);
  io::WriteFileAtomic(out_ / "summary.md", markdown);
  const nlohmann::json checks = io::ResultFilesJson(metrics, summary_text, markdown);
  for (const auto& [name, check] : checks.items()) files_[name] = check;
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
  int code = CheckMemory();
  if (mpi_ != nullptr) code = mpi_->AgreeOnCode(code);  // each rank checks its own machine
  if (code != kExitOk) return code;
  code = writer_ ? Prepare() : kExitOk;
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
  bool threads_failed = false;  // every finished run was kept: interrupted, resumable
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
    } catch (const ThreadStartError& e) {
      error = e.what();
      threads_failed = true;
    } catch (const std::bad_alloc&) {
      // Past CheckMemory: other processes took the memory, or the plan itself is large.
      error = fmt::format(
          "out of memory while running (each of the {} worker threads holds one run's log, "
          "up to {}); lower --jobs, or shorten horizon_s or lower rates.log_hz",
          jobs_, FormatBytes(largest_run_bytes_));
    } catch (const std::exception& e) {
      error = DescribeIoError(e);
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
    // RunPlan's records are lost when it throws: count the results on disk, the resumed ones and
    // those written here.
    const std::size_t kept = resumed_runs + written_;
    try {
      nlohmann::json m = Manifest(threads_failed ? "interrupted" : "failed");
      m["runs_done"] = kept;
      m["ended_utc"] = UtcNow();
      io::WriteJsonAtomic(manifest_path_, m);
    } catch (const std::exception&) {
      // The message below matters more; the runs are kept either way.
    }
    const std::string message =
        threads_failed ? fmt::format(
                             "rotorlab {}: {}; lower --jobs ({} of {} runs kept in {}; rerun with "
                             "--resume to finish)",
                             command, error, kept, slice_runs_, (out_ / "runs").string())
                       : fmt::format("rotorlab {}: {} ({} of {} runs kept in {})", command, error,
                                     kept, slice_runs_, (out_ / "runs").string());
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
      fmt::print(stderr, "rotorlab {}: {}\n", command, DescribeIoError(e));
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
    fmt::print(stderr, "rotorlab {}: {}\n", command, DescribeIoError(e));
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
