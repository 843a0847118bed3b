#pragma once
// Subcommands of the rotorlab CLI. Each Register* adds its CLI11 subcommand; the callback sets the
// process exit code. Exit codes: 0 success, 1 internal/IO failure, 2 bad input (one line on
// stderr).

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

void RegisterList(CLI::App& app, int& exit_code);
void RegisterDescribe(CLI::App& app, int& exit_code);
void RegisterValidate(CLI::App& app, int& exit_code);
void RegisterSimulate(CLI::App& app, int& exit_code);
void RegisterReplay(CLI::App& app, int& exit_code);
void RegisterAnalyze(CLI::App& app, int& exit_code);
void RegisterExportFll(CLI::App& app, int& exit_code);
void RegisterRun(CLI::App& app, int& exit_code);
void RegisterReproduce(CLI::App& app, int& exit_code);
void RegisterTune(CLI::App& app, int& exit_code);
void RegisterSweep(CLI::App& app, int& exit_code);
void RegisterMerge(CLI::App& app, int& exit_code);
void RegisterReport(CLI::App& app, int& exit_code);
void RegisterView(CLI::App& app, int& exit_code);

// `rotorlab report DIR` (cmd_report.cc), also the last step of `reproduce` and `run --report`:
// prints its errors (one line) and returns the exit code.
int WriteExperimentReport(const std::string& dir, int jobs, const std::string& gnuplot, bool quiet);

// One line on stderr when a run of `simulate` or `replay` ended before its horizon (diverged or the
// battery emptied): a result, not an error (cmd_simulate.cc).
void PrintEarlyEnd(std::string_view scenario_name, const SimResult& result);

// --seeds N >= 1 and --jobs N >= 0 (0: all cores); throws ConfigError naming the flag.
void CheckSeedsAndJobs(const std::optional<int>& seeds, int jobs);
// --jobs above kMaxJobs (experiment/runner.h): ConfigError naming --jobs and the maximum.
void CheckJobsMaximum(int jobs);

// An experiment file, or a built-in experiment's name when no such file exists; empty: the
// built-in `reproduce`. `seeds` replaces the seeds with 1..N; `overrides` are --set values.
// Throws ConfigError for bad input.
ExperimentPlan LoadExperimentPlan(const std::string& experiment, const std::optional<int>& seeds,
                                  const std::vector<std::string>& overrides);

}  // namespace rotorlab::cli
