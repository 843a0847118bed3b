// `rotorlab run EXPERIMENT --out DIR [--jobs N] [--logs] [--resume] [--overwrite] [--quiet]
//                         [--seeds N] [--set key=value]...`
//                         [--report]
// `rotorlab reproduce --out DIR [...the same options] [--no-report]`: the built-in `reproduce`
// experiment, ending with `rotorlab report DIR`.
//
// The output folder, --resume, --overwrite and Ctrl-C are experiment_session.h's, shared with
// `rotorlab sweep`; this file reads the options and loads the plan.

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "experiment_session.h"
#include "integer_options.h"
#include "rotorlab/config/builtin.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/experiment/runner.h"

namespace rotorlab::cli {
namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string experiment;  // file or built-in name; empty for reproduce
  std::optional<int> seeds;
  SessionOptions session;  // --out, --jobs, --set, --logs, --resume, --overwrite, --quiet
  bool report = false;     // draw the figures and report.html at the end (cmd_report.cc)
};

int RunExperimentCommand(const RunOptions& opt, const char* command) {
  ExperimentPlan plan;
  try {
    CheckSeedsAndJobs(opt.seeds, opt.session.jobs);
    plan = LoadExperimentPlan(opt.experiment, opt.seeds, opt.session.overrides);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  }
  SessionOptions session = opt.session;
  session.command = command;
  session.source = opt.experiment.empty() ? "builtin:reproduce" : opt.experiment;
  session.traces = true;
  const int code = RunExperimentSession(plan, session);
  if (code != kExitOk || !opt.report) return code;
  return WriteExperimentReport(session.out_dir, session.jobs, "gnuplot", session.quiet);
}

void AddCommonOptions(CLI::App* cmd, RunOptions& opt) {
  AddSessionOptions(cmd, opt.session, "worker threads (default: all cores)");
  AddDecimalOption(cmd, "--seeds", opt.seeds, "use seeds 1..N instead of the experiment's", 1,
                   MaxOf<int>());
}

}  // namespace

void CheckSeedsAndJobs(const std::optional<int>& seeds, int jobs) {
  if (seeds && *seeds < 1) {
    throw ConfigError(ConfigError::Location{"--seeds", 0, "seeds"},
                      fmt::format("{} must be at least 1", *seeds));
  }
  if (jobs < 0) {
    throw ConfigError(ConfigError::Location{"--jobs", 0, "jobs"},
                      fmt::format("{} must be at least 1 (0 = all cores)", jobs));
  }
  CheckJobsMaximum(jobs);
}

void CheckJobsMaximum(int jobs) {
  if (jobs > kMaxJobs) {
    throw ConfigError(ConfigError::Location{"--jobs", 0, "jobs"},
                      fmt::format("{} is above the maximum, {} worker threads", jobs, kMaxJobs));
  }
}

ExperimentPlan LoadExperimentPlan(const std::string& experiment, const std::optional<int>& seeds,
                                  const std::vector<std::string>& overrides) {
  ExperimentLoadOptions load;
  load.seed_count = seeds;
  load.overrides = overrides;
  if (experiment.empty()) return LoadBuiltinExperiment("reproduce", load);
  if (!fs::exists(experiment) && FindBuiltinExperiment(experiment)) {
    return LoadBuiltinExperiment(experiment, load);
  }
  return LoadExperimentFile(experiment, load);
}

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
