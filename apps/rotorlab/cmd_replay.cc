// `rotorlab replay SCENARIO --commands FILE --out DIR [--set key=value]...`
// Flies the scenario's plant open loop with the rotor-speed commands of FILE (docs/replay.md) and
// writes DIR/log.csv, DIR/summary.json and DIR/scenario.yaml as `simulate` does.
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.h"
#include "rotorlab/config/command_reader.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/io/csv_writer.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/sim/simulator.h"
#include "rotorlab_version.h"

namespace rotorlab::cli {
namespace {

struct ReplayOptions {
  std::string scenario;
  std::string commands;
  std::vector<std::string> overrides;
  std::string out_dir;
};

nlohmann::json ReplaySummaryJson(const ScenarioParams& s, const SimResult& r,
                                 const ReplayOptions& opt, const RotorCommandSchedule& commands) {
  nlohmann::json j;
  j["rotorlab_version"] = ROTORLAB_VERSION;
  j["git"] = ROTORLAB_GIT_DESCRIBE;
  j["mode"] = "replay";
  j["scenario"] = s.name;
  j["scenario_file"] = opt.scenario;
  j["commands_file"] = opt.commands;
  j["command_rows"] = commands.size();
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
  j["aero"] = s.aero.enabled;
  j["ground_effect"] = s.ground_effect.enabled;
  j["battery"] = s.battery.enabled;
  return j;
}

}  // namespace

void RegisterReplay(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand(
      "replay", "Fly a scenario's plant open loop with rotor-speed commands from a CSV file");
  cmd->add_option("scenario", opt->scenario,
                  "scenario YAML file, or a shipped scenario's name (rotorlab list scenarios)")
      ->required();
  cmd->add_option("--commands", opt->commands,
                  "CSV with a header naming t,cmd1,cmd2,cmd3,cmd4 (s, rad/s), each row held until "
                  "the next")
      ->required();
  cmd->add_option("--set", opt->overrides,
                  "override a scenario key: dotted.key=value (repeatable)");
  cmd->add_option("--out", opt->out_dir, "output directory")->required();
  cmd->callback([opt, &exit_code] {
    ScenarioParams scenario;
    RotorCommandSchedule commands;
    try {
      scenario = LoadScenarioWithController(opt->scenario, "", opt->overrides);
      commands = LoadRotorCommands(opt->commands, scenario.horizon_s);
    } catch (const ConfigError& e) {
      fmt::print(stderr, "{}\n", e.what());
      exit_code = kExitBadInput;
      return;
    }

    SimLog log;
    const SimResult result = Replay(scenario, commands, log);
    try {
      const std::filesystem::path out(opt->out_dir);
      std::filesystem::create_directories(out);
      io::WriteLogCsv(log, out / "log.csv");
      io::WriteFileAtomic(out / "scenario.yaml", DumpScenarioYaml(scenario));
      io::WriteJsonAtomic(out / "summary.json",
                          ReplaySummaryJson(scenario, result, *opt, commands));
    } catch (const std::exception& e) {
      fmt::print(stderr, "rotorlab replay: {}\n", e.what());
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
    fmt::print("{}: {} replayed from {} ({} rows): {} at t = {:.3f} s -> {}\n", opt->scenario,
               scenario.name, opt->commands, commands.size(), SimExitName(result.status.exit),
               result.status.end_time_s, opt->out_dir);
    exit_code = kExitOk;
  });
}

}  // namespace rotorlab::cli
