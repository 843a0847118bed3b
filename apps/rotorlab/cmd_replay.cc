// `rotorlab replay SCENARIO --commands FILE --out DIR [--set key=value]...`
// Flies the scenario's plant open loop with the rotor-speed commands of FILE (docs/replay.md) and
// writes DIR/log.csv, DIR/summary.json and DIR/scenario.yaml as `simulate` does.
#include <fmt/format.h>

#include <memory>
#include <string>
#include <vector>

#include "cli_support.h"
#include "commands.h"
#include "rotorlab/config/command_reader.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/io/run_output.h"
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

    // As in simulate: a log that cannot fit is refused before anything is allocated or written.
    if (const std::string shortfall = RunMemoryShortfall(scenario, 1); !shortfall.empty()) {
      fmt::print(stderr, "rotorlab replay: {}: {}\n", opt->scenario, shortfall);
      exit_code = kExitBadInput;
      return;
    }
    // The folder first, so that a refused one costs no simulation (io/output_folder.h).
    const std::unique_ptr<io::OutputFolder> folder = OpenOutputFolder("replay", exit_code, [&] {
      return io::OpenRunFolder(opt->out_dir, {opt->scenario, opt->commands});
    });
    if (!folder) return;
    SimLog log;
    const SimResult result = Replay(scenario, commands, log);
    try {
      const io::RunOutputInfo info{opt->scenario, ROTORLAB_GIT_DESCRIBE,
                                   io::ReplaySource{opt->commands, commands.size()}};
      io::WriteRunOutputs(opt->out_dir, scenario, result, log, info);
    } catch (const std::exception& e) {
      fmt::print(stderr, "rotorlab replay: {}\n", e.what());
      exit_code = kExitFailure;
      return;
    }
    PrintEarlyEnd(scenario.name, result);
    fmt::print("{}: {} replayed from {} ({} rows): {} at t = {:.3f} s -> {}\n", opt->scenario,
               scenario.name, opt->commands, commands.size(), SimExitName(result.status.exit),
               result.status.end_time_s, opt->out_dir);
    exit_code = kExitOk;
  });
}

}  // namespace rotorlab::cli
