#pragma once
// What `rotorlab run`, `reproduce` and `sweep` share (docs/experiment-output.md, docs/sweeps.md):
// the output folder (manifest.json, runs/.../result.json, --resume, --overwrite), the execution of
// the plan with progress and Ctrl-C, and the result files written when every run is done.
//
//   manifest.json            code version, config hash, seeds, compiler and flags, times, machine
//   runs/<scenario>/<controller>/seed-<n>/result.json   one finished run (written last, atomically)
//   runs/grid-<p>/<scenario>/...                        the same for a sweep's grid point p
//   runs/.../log.csv         with --logs
//   runs/.../trace.csv, trace_window.csv   the first seed's figure traces (run, reproduce)
//   plan.json                a sweep's plan (what `rotorlab merge` needs), written at the start
//   metrics.csv, summary.json, summary.md   when every run is done (a shard writes none of them)
//
// The folder is opened through io::OutputFolder (locked for the whole command, refused unless
// rotorlab made it; --overwrite removes only the files its journal lists). Each run's result is
// written as soon as it finishes, so an interrupted experiment (Ctrl-C, kill) keeps every finished
// run; --resume reuses them (same config hash only, each result.json checked: one that is
// truncated, edited or another run's is run again with a warning) and runs the rest, ending with
// the same metrics.csv as an uninterrupted run. Under MPI rank 0 does all of this and the
// other ranks only compute (and write their runs' log.csv with --logs).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

#include "mpi_world.h"
#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/experiment/sweep.h"

namespace rotorlab::cli {

inline constexpr int kExitInterrupted = 130;

struct SessionOptions {
  std::string command;  // "run", "reproduce", "sweep": the prefix of messages
  std::string source;   // the manifest's "source": the experiment file or builtin:NAME
  std::string out_dir;
  int jobs = 0;                        // 0: all cores
  std::vector<std::string> overrides;  // --set, for the manifest
  bool logs = false;
  bool resume = false;
  bool overwrite = false;
  bool quiet = false;
  // The first seed of every group writes the figure traces (trace.csv, trace_window.csv) that
  // `rotorlab report` draws from; run and reproduce do, a sweep does not.
  bool traces = false;
};

// Binds the options every experiment-running command shares to `session`: --out (required),
// --jobs (`jobs_help`), --set, --logs, --resume, --overwrite, --quiet.
void AddSessionOptions(CLI::App* cmd, SessionOptions& session, const std::string& jobs_help);

// A sweep's extras. `shard` and `mpi` are optional.
struct SweepSession {
  const SweepPlan* sweep = nullptr;
  std::optional<Shard> shard;  // --shard I/N: only its runs, no metrics.csv or summaries
  const MpiWorld* mpi = nullptr;
};

// Executes `plan` (for a sweep: sweep->sweep->plan) into opt.out_dir and returns the exit code:
// 0, 1 (I/O failure), 2 (bad input: one line on stderr, nothing written), 130 (interrupted). Under
// MPI it is collective and every rank returns rank 0's code.
int RunExperimentSession(const ExperimentPlan& plan, const SessionOptions& opt,
                         const SweepSession* sweep = nullptr);

// The run's folder under `out`: runs/<scenario>/<controller>/seed-<n>, with grid-<p>/ after runs/
// in a sweep.
std::filesystem::path RunDir(const std::filesystem::path& out, const RunSpec& run, bool sweep);

// The manifest's description of the build and the machine (rotorlab_version, git, compiler,
// build_type, cxx_flags, machine), and the current UTC time in ISO 8601.
nlohmann::json BuildAndMachineJson();
// The plugins loaded into this process: path, content hash and the kinds each registered.
nlohmann::json PluginsJson();
// Throws BadInput unless every plugin `manifest` records is loaded now with the same content
// (--resume, merge): results made with another build of a plugin are not mixed with new ones.
void CheckPluginsMatch(const nlohmann::json& manifest, const std::string& where,
                       const std::string& what);
std::string UtcNow();

}  // namespace rotorlab::cli
