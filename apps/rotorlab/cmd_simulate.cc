// `rotorlab simulate SCENARIO [--controller NAME] [--seed N] [--set key=value]... --out DIR`
// Runs one scenario and writes DIR/log.csv, DIR/summary.json and DIR/scenario.yaml (the fully
// resolved scenario, so the run can be repeated exactly).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "cli_support.h"
#include "commands.h"
#include "integer_options.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/io/run_output.h"
#include "rotorlab/sim/run_memory.h"
#include "rotorlab/sim/simulator.h"
#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab_version.h"

namespace rotorlab::cli {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::string controller;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> overrides;
  std::string out_dir;
};

ScenarioParams LoadWithOptions(const SimulateOptions& opt) {
  ScenarioParams s = LoadScenarioWithController(opt.scenario, opt.controller, opt.overrides);
  if (opt.seed) s.seed = *opt.seed;
  return s;
}

}  // namespace

void PrintEarlyEnd(std::string_view scenario_name, const SimResult& r) {
  if (r.status.exit == SimExit::kDiverged) {
    fmt::print(stderr, "{}: diverged at t = {:.3f} s ({})\n", scenario_name, r.status.end_time_s,
               DivergenceReasonName(r.status.reason));
  } else if (r.status.exit == SimExit::kBatteryEmpty) {
    fmt::print(stderr, "{}: the battery emptied at t = {:.3f} s\n", scenario_name,
               r.status.end_time_s);
  }
}

void RegisterSimulate(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Run one scenario; write log.csv and summary.json");
  cmd->add_option("scenario", opt->scenario,
                  "scenario YAML file, or a shipped scenario's name (rotorlab list scenarios)")
      ->required();
  cmd->add_option("--controller", opt->controller,
                  "controller name (see `rotorlab list controllers`)");
  AddDecimalOption(cmd, "--seed", opt->seed, "override the scenario's seed", 0,
                   MaxOf<std::uint64_t>());
  cmd->add_option("--set", opt->overrides,
                  "override a scenario key: dotted.key=value (repeatable)");
  cmd->add_option("--out", opt->out_dir, "output directory")->required();
  cmd->callback([opt, &exit_code] {
    ScenarioParams scenario;
    try {
      scenario = LoadWithOptions(*opt);
    } catch (const ConfigError& e) {
      fmt::print(stderr, "{}\n", e.what());
      exit_code = kExitBadInput;
      return;
    }
    // The whole log is held (its metrics need every row): refuse, before anything is allocated or
    // written, a run whose log cannot fit (docs/log-format.md#memory).
    if (const std::string shortfall = RunMemoryShortfall(scenario, 1); !shortfall.empty()) {
      fmt::print(stderr, "rotorlab simulate: {}: {}\n", opt->scenario, shortfall);
      exit_code = kExitBadInput;
      return;
    }
    // The folder first, so that a refused one costs no simulation (io/output_folder.h).
    const std::unique_ptr<io::OutputFolder> folder = OpenOutputFolder(
        "simulate", exit_code, [&] { return io::OpenRunFolder(opt->out_dir, {opt->scenario}); });
    if (!folder) return;
    const auto trajectory = MakeTrajectory(scenario.trajectory);
    const FeasibilityReport feasibility =
        CheckFeasibility(*trajectory, scenario.airframe, scenario.horizon_s);
    for (const auto& w : feasibility.warnings) fmt::print(stderr, "warning: {}\n", w);

    auto controller = MakeScenarioController(scenario);
    SimLog log;
    SimResult result;
    try {
      result = Simulate(scenario, *controller, log);
    } catch (const std::bad_alloc&) {
      fmt::print(stderr,
                 "rotorlab simulate: {}: out of memory while simulating (the log alone needs {}); "
                 "shorten horizon_s or lower rates.log_hz\n",
                 opt->scenario, FormatBytes(RunMemoryOf(scenario).log_bytes));
      exit_code = kExitFailure;
      return;
    }

    try {
      io::WriteRunOutputs(opt->out_dir, scenario, result, log,
                          io::RunOutputInfo{opt->scenario, ROTORLAB_GIT_DESCRIBE, std::nullopt});
    } catch (const std::exception& e) {
      fmt::print(stderr, "rotorlab simulate: {}\n", e.what());
      exit_code = kExitFailure;
      return;
    }
    PrintEarlyEnd(scenario.name, result);
    fmt::print("{}: {} with {} (seed {}): {} at t = {:.3f} s, {:.0f}x real time -> {}\n",
               opt->scenario, scenario.name, ControllerName(scenario.controller), scenario.seed,
               SimExitName(result.status.exit), result.status.end_time_s, result.real_time_factor,
               opt->out_dir);
    exit_code = kExitOk;
  });
}

}  // namespace rotorlab::cli
