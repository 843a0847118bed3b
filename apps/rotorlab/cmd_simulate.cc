// `rotorlab simulate SCENARIO [--controller NAME] [--seed N] [--set key=value]... --out DIR`
// Runs one scenario and writes DIR/log.csv, DIR/summary.json and DIR/scenario.yaml (the fully
// resolved scenario, so the run can be repeated exactly).
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.h"
#include "rotorlab/config/builtin.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/experiment/run_scoring.h"
#include "rotorlab/io/csv_writer.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/sim/simulator.h"
#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab_version.h"

namespace rotorlab::cli {
namespace {

struct SimulateOptions {
  std::string scenario;
  std::string controller;
  std::optional<std::int64_t> seed;  // signed so that a negative value is caught, not wrapped
  std::vector<std::string> overrides;
  std::string out_dir;
};

ScenarioParams LoadWithOptions(const SimulateOptions& opt) {
  ScenarioParams s = LoadScenarioWithController(opt.scenario, opt.controller, opt.overrides);
  if (opt.seed) {
    if (*opt.seed < 0) {
      throw ConfigError(ConfigError::Location{"--seed", 0, "seed"},
                        fmt::format("{} must be a non-negative integer", *opt.seed));
    }
    s.seed = static_cast<std::uint64_t>(*opt.seed);
  }
  return s;
}

nlohmann::json MetricsJson(const ScenarioParams& s, const SimLog& log) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const NamedMetric& m : ScoreRun(s, log)) {
    metrics[std::string(m.name)] = m.value ? nlohmann::json(*m.value) : nlohmann::json(nullptr);
  }
  return metrics;
}

nlohmann::json SummaryJson(const ScenarioParams& s, const SimResult& r,
                           const FeasibilityReport& feasibility, const std::string& scenario_file) {
  nlohmann::json j;
  j["rotorlab_version"] = ROTORLAB_VERSION;
  j["git"] = ROTORLAB_GIT_DESCRIBE;
  j["scenario"] = s.name;
  j["scenario_file"] = scenario_file;
  j["controller"] = std::string(ControllerName(s.controller));
  j["seed"] = s.seed;
  j["horizon_s"] = s.horizon_s;
  j["exit_status"] = SimExitName(r.status.exit);
  j["diverged"] = r.status.exit == SimExit::kDiverged;
  j["divergence_reason"] = DivergenceReasonName(r.status.reason);
  j["end_time_s"] = r.status.end_time_s;
  j["physics_steps"] = r.status.steps;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.real_time_factor;
  j["inner_ticks"] = r.inner_ticks;
  j["saturated_ticks"] = r.saturated_ticks;
  j["saturation_fraction"] = r.inner_ticks > 0 ? static_cast<double>(r.saturated_ticks) /
                                                     static_cast<double>(r.inner_ticks)
                                               : 0.0;
  j["controller_compute_time"] = {{"calls", r.controller_timing.calls},
                                  {"mean_us", r.controller_timing.mean_us},
                                  {"p99_us", r.controller_timing.p99_us},
                                  {"warmup_calls_excluded", ControllerTiming::kWarmupCalls}};
  const ResolvedEstimation est = ResolveEstimation(s);
  j["estimation"] = {{"state_source", std::string(StateSourceName(est.state_source))},
                     {"observer", std::string(ObserverKindName(est.observer.kind))},
                     {"plant_motor_lag", est.plant_motor_lag},
                     {"motor_model", est.motor_model},
                     {"paper_mode", s.paper_mode},
                     {"paper_mode_applied", est.paper_mode_applied},
                     {"noise_free_sensors", s.sensors.noise_free}};
  j["feasibility_warnings"] = feasibility.warnings;
  return j;
}

}  // namespace

namespace {

// A scenario file, or the name of a shipped scenario (`rotorlab list scenarios`) when no file of
// that name exists.
ScenarioParams LoadScenarioSource(const std::string& source,
                                  const std::vector<std::string>& overrides) {
  if (!std::filesystem::exists(source)) {
    if (const BuiltinText* builtin = FindBuiltinScenario(source)) {
      return ParseScenario(builtin->yaml, fmt::format("builtin:{}", builtin->name), overrides);
    }
  }
  return LoadScenarioFile(source, overrides);
}

}  // namespace

ScenarioParams LoadScenarioWithController(const std::string& file, const std::string& controller,
                                          const std::vector<std::string>& overrides) {
  if (controller.empty() || ControllerName(LoadScenarioSource(file, {}).controller) == controller) {
    return LoadScenarioSource(file, overrides);
  }
  if (FindController(controller) == nullptr) {
    std::string names;
    for (const auto& e : ControllerRegistry()) {
      names += fmt::format("{}{}", names.empty() ? "" : ", ", e.name);
    }
    throw ConfigError(ConfigError::Location{"--controller", 0, "controller"},
                      fmt::format("unknown controller '{}' (valid: {})", controller, names));
  }
  // A different controller starts from its own defaults; --set may then tune it.
  std::vector<std::string> all = {fmt::format("controller={{name: {}}}", controller)};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return LoadScenarioSource(file, all);
}

void RegisterSimulate(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Run one scenario; write log.csv and summary.json");
  cmd->add_option("scenario", opt->scenario,
                  "scenario YAML file, or a shipped scenario's name (rotorlab list scenarios)")
      ->required();
  cmd->add_option("--controller", opt->controller,
                  "controller name (see `rotorlab list controllers`)");
  cmd->add_option("--seed", opt->seed, "override the scenario's seed");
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
    const auto trajectory = MakeTrajectory(scenario.trajectory);
    const FeasibilityReport feasibility =
        CheckFeasibility(*trajectory, scenario.airframe, scenario.horizon_s);
    for (const auto& w : feasibility.warnings) fmt::print(stderr, "warning: {}\n", w);

    auto controller = MakeScenarioController(scenario);
    SimLog log;
    const SimResult result = Simulate(scenario, *controller, log);

    try {
      const std::filesystem::path out(opt->out_dir);
      std::filesystem::create_directories(out);
      io::WriteLogCsv(log, out / "log.csv");
      io::WriteFileAtomic(out / "scenario.yaml", DumpScenarioYaml(scenario));
      nlohmann::json summary = SummaryJson(scenario, result, feasibility, opt->scenario);
      summary["metrics"] = MetricsJson(scenario, log);
      io::WriteJsonAtomic(out / "summary.json", summary);
    } catch (const std::exception& e) {
      fmt::print(stderr, "rotorlab simulate: {}\n", e.what());
      exit_code = kExitFailure;
      return;
    }
    if (result.status.exit == SimExit::kDiverged) {
      fmt::print(stderr, "{}: diverged at t = {:.3f} s ({})\n", scenario.name,
                 result.status.end_time_s, DivergenceReasonName(result.status.reason));
    } else if (result.status.exit == SimExit::kBatteryEmpty) {
      fmt::print(stderr, "{}: the battery emptied at t = {:.3f} s\n", scenario.name,
                 result.status.end_time_s);
    }
    fmt::print("{}: {} with {} (seed {}): {} at t = {:.3f} s, {:.0f}x real time -> {}\n",
               opt->scenario, scenario.name, ControllerName(scenario.controller), scenario.seed,
               SimExitName(result.status.exit), result.status.end_time_s, result.real_time_factor,
               opt->out_dir);
    exit_code = kExitOk;
  });
}

}  // namespace rotorlab::cli
