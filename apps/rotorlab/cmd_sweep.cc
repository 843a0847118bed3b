// `rotorlab sweep EXPERIMENT --seeds N [--grid dotted.key=v1,v2,...]... [--set key=value]...
//                 --out DIR [--jobs N] [--logs] [--resume] [--overwrite] [--quiet]
//                 [--shard I/N] [--mpi [--mpi-timeout SECONDS]]`
// (issue 7, docs/sweeps.md): the experiment at every point of the grid, the same outputs as
// `rotorlab run` plus the statistics per grid point. --shard runs one slice into DIR for
// `rotorlab merge`; --mpi (under mpirun) splits the runs across the ranks and rank 0 writes.
//
// Every grid point's plan is loaded before anything runs, so a value the scenario rejects is one
// line naming --grid, the key and the value, and nothing is written.

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "experiment_session.h"
#include "integer_options.h"
#include "mpi_world.h"
#include "rotorlab/config/config_error.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/experiment/sweep.h"

namespace rotorlab::cli {
namespace {

constexpr const char* kGridFlag = "--grid";

struct SweepOptions {
  std::string experiment;
  int seeds = 0;
  std::vector<std::string> grid;
  std::string shard;
  bool mpi = false;
  int mpi_timeout_s = MpiWorld::kDefaultTimeoutS;
  SessionOptions session;  // --out, --jobs, --set, --logs, --resume, --overwrite, --quiet
};

// A grid point's plan failed to load. The scenario reader names a command-line override "--set";
// when the key it blames is a grid key the grid is at fault (the --set values alone loaded), so the
// message names --grid instead; otherwise it names the point.
[[noreturn]] void RethrowForGrid(const ConfigError& e, const std::vector<GridAxis>& grid,
                                 std::size_t point) {
  if (e.file() == "--set" && !e.key().empty()) {
    for (const GridAxis& axis : grid) {
      if (KeysOverlap(axis.key, e.key())) throw ConfigError(kGridFlag, 0, e.key(), e.reason());
    }
  }
  throw ConfigError(
      kGridFlag, 0, "",
      fmt::format("grid point {} ({}): {}", point, DescribeGridPoint(grid, point), e.what()));
}

SweepPlan LoadSweep(const SweepOptions& opt, std::optional<Shard>& shard) {
  CheckSeedsAndJobs(opt.seeds, opt.session.jobs);
  std::vector<GridAxis> grid;
  try {
    grid = ParseGrid(opt.grid);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(kGridFlag, 0, "", e.what());
  }
  for (const GridAxis& axis : grid) {
    for (const std::string& set : opt.session.overrides) {
      if (KeysOverlap(axis.key, set.substr(0, set.find('=')))) {
        throw ConfigError(kGridFlag, 0, axis.key,
                          fmt::format("also set by --set {}; give the key in one place", set));
      }
    }
  }
  if (!opt.shard.empty()) {
    try {
      shard = ParseShard(opt.shard);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("--shard", 0, "", e.what());
    }
  }

  // The experiment with the --set values alone first: its own errors keep their own names.
  ExperimentPlan base = LoadExperimentPlan(opt.experiment, opt.seeds, opt.session.overrides);
  for (const ExperimentStudy& study : base.studies) {
    if (study.tuning) {
      throw ConfigError(opt.experiment, 0, "",
                        fmt::format("study '{}' tunes its controllers (a `tuning` block), which a "
                                    "sweep does not do; run the experiment with rotorlab run",
                                    study.name));
    }
  }
  std::vector<ExperimentPlan> points;
  const std::size_t n = GridPointCount(grid);
  if (grid.empty()) {
    points.push_back(std::move(base));
  } else {
    if (base.runs.size() > kMaxExperimentRuns / n) {
      throw ConfigError(kGridFlag, 0, "",
                        fmt::format("{} grid points x {} runs each is more than the {} runs a "
                                    "sweep may hold (each keeps its resolved scenario in memory); "
                                    "split the grid into several sweeps",
                                    n, base.runs.size(), kMaxExperimentRuns));
    }
    base = ExperimentPlan();
    points.reserve(n);
    for (std::size_t p = 0; p < n; ++p) {
      std::vector<std::string> overrides = opt.session.overrides;
      for (std::string& o : GridPointOverrides(grid, p)) overrides.push_back(std::move(o));
      try {
        points.push_back(LoadExperimentPlan(opt.experiment, opt.seeds, overrides));
      } catch (const ConfigError& e) {
        RethrowForGrid(e, grid, p);
      }
    }
  }
  return CombineGridPoints(std::move(points), std::move(grid));
}

// The arguments every rank must share, one "name=value" line each (all but --jobs: each node may
// have its own number of cores).
std::vector<std::pair<std::string, std::string>> PlanArguments(const SweepOptions& opt) {
  const auto list = [](const std::vector<std::string>& values) {
    std::string out;
    for (const std::string& v : values) out += fmt::format("{}{}", out.empty() ? "" : " ", v);
    return out;
  };
  const SessionOptions& s = opt.session;
  return {{"EXPERIMENT", opt.experiment},
          {"--seeds", std::to_string(opt.seeds)},
          {"--grid", list(opt.grid)},
          {"--set", list(s.overrides)},
          {"--shard", opt.shard.empty() ? std::string("(none)") : opt.shard},
          {"--out", s.out_dir},
          {"--logs", s.logs ? "yes" : "no"},
          {"--resume", s.resume ? "yes" : "no"},
          {"--overwrite", s.overwrite ? "yes" : "no"},
          {"--mpi-timeout", std::to_string(opt.mpi_timeout_s)}};
}

// Collective: 0 when every rank was given rank 0's arguments; otherwise each differing rank names
// the first argument that differs, and every rank returns kExitBadInput (MPMD launches such as
// `mpirun -np 1 rotorlab sweep --shard 1/2 ... : -np 1 rotorlab sweep --shard 2/2 ...` would
// otherwise write a folder marked complete from two different slices).
int CheckSamePlanArguments(const SweepOptions& opt, const MpiWorld& mpi) {
  const auto mine = PlanArguments(opt);
  std::string text;
  for (const auto& [name, value] : mine) text += name + '\n' + value + '\n';
  mpi.Broadcast(text);
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    lines.push_back(text.substr(at, end - at));
    at = end == std::string::npos ? text.size() : end + 1;
  }
  bool differs = lines.size() != 2 * mine.size();
  for (std::size_t i = 0; !differs && i < mine.size(); ++i) {
    if (lines[2 * i + 1] == mine[i].second) continue;
    differs = true;
    fmt::print(stderr,
               "rotorlab sweep: rank {}: {} {}, rank 0 has {}: every rank must run the same "
               "sweep (the same arguments; only --jobs may differ)\n",
               mpi.rank(), mine[i].first, mine[i].second, lines[2 * i + 1]);
  }
  return mpi.AgreeOnCode(differs ? kExitBadInput : kExitOk);
}

int SweepCommand(const SweepOptions& opt) {
  std::unique_ptr<MpiWorld> mpi;
  if (opt.mpi) {
    try {
      mpi = std::make_unique<MpiWorld>(opt.mpi_timeout_s);
    } catch (const std::exception& e) {
      fmt::print(stderr, "rotorlab sweep: --mpi: {}\n", e.what());
      return kExitFailure;
    }
  }
  const auto say = [&](const std::string& message) {
    // Every rank finds the same bad input; one of them says so. A rank alone in its trouble (a
    // file missing on its node) speaks for itself.
    if (mpi == nullptr || mpi->root()) {
      fmt::print(stderr, "{}\n", message);
    } else {
      fmt::print(stderr, "rotorlab sweep: rank {}: {}\n", mpi->rank(), message);
    }
  };

  if (mpi != nullptr && CheckSamePlanArguments(opt, *mpi) != kExitOk) return kExitBadInput;

  std::optional<SweepPlan> sweep;
  std::optional<Shard> shard;
  int code = kExitOk;
  std::string message;
  try {
    sweep = LoadSweep(opt, shard);
  } catch (const ConfigError& e) {
    code = kExitBadInput;
    message = e.what();
  } catch (const std::exception& e) {
    // Caught here so that under MPI every rank still reaches the collectives below.
    code = kExitFailure;
    message = fmt::format("rotorlab sweep: {}", e.what());
  }
  if (mpi != nullptr) {
    // Collectives, so every rank calls both whatever its own outcome.
    const int agreed = mpi->AgreeOnCode(code);
    const int root_code = mpi->BroadcastInt(code);
    if (code != kExitOk && (mpi->root() || root_code == kExitOk)) say(message);
    if (agreed != kExitOk) return agreed;
    // The same files must give every rank the same runs; a node with other files would merge
    // results of other runs.
    std::string hash = sweep->plan.config_hash;
    mpi->Broadcast(hash);
    const bool differs = hash != sweep->plan.config_hash;
    if (differs) {
      say(fmt::format("loaded config hash {}, rank 0 has {}: the ranks read different files",
                      sweep->plan.config_hash, hash));
    }
    if (mpi->AgreeOnCode(differs ? kExitBadInput : kExitOk) != kExitOk) return kExitBadInput;
  } else if (code != kExitOk) {
    say(message);
    return code;
  }

  SessionOptions session = opt.session;
  session.command = "sweep";
  session.source = opt.experiment;
  SweepSession extras;
  extras.sweep = &*sweep;
  extras.shard = shard;
  extras.mpi = mpi.get();
  return RunExperimentSession(sweep->plan, session, &extras);
}

}  // namespace

void RegisterSweep(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand(
      "sweep",
      "Run an experiment at every point of a grid of overrides (x seeds); per-point statistics");
  cmd->add_option("experiment", opt->experiment,
                  "experiment YAML file (docs/experiment-format.md) or a built-in name")
      ->required();
  AddDecimalOption(cmd, "--seeds", opt->seeds, "seeds 1..N for every grid point", 1, MaxOf<int>())
      ->required();
  cmd->add_option("--grid", opt->grid,
                  "a grid axis: dotted.key=v1,v2,... (repeatable; the points are the Cartesian "
                  "product, the first --grid varying slowest)");
  AddSessionOptions(cmd, opt->session, "worker threads (per MPI rank; default: all cores)");
  cmd->add_option("--shard", opt->shard,
                  "run only shard I of N (1-based: runs with index % N == I - 1) into DIR; "
                  "combine the shards with `rotorlab merge`");
  cmd->add_flag("--mpi", opt->mpi,
                "split the runs across the ranks of `mpirun -np K`; rank 0 writes the outputs");
  cmd->add_option("--mpi-timeout", opt->mpi_timeout_s,
                  fmt::format("with --mpi: end the job (exit 1) when a rank is silent this many "
                              "seconds (default {}, at most {})",
                              MpiWorld::kDefaultTimeoutS, MpiWorld::kMaxTimeoutS))
      ->check(CLI::Range(1, MpiWorld::kMaxTimeoutS));
  cmd->callback([opt, &exit_code] { exit_code = SweepCommand(*opt); });
}

}  // namespace rotorlab::cli
