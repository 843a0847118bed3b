// `rotorlab validate FILE...`: parse and validate scenario files; one line per file.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "cli_support.h"
#include "commands.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/trajectory/trajectory.h"

namespace rotorlab::cli {

void RegisterValidate(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("validate", "Check scenario files (keys, types, ranges)");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "scenario YAML files")->required();
  cmd->callback([files, &exit_code] {
    exit_code = kExitOk;
    for (const auto& file : *files) {
      try {
        const ScenarioParams s = LoadScenarioFile(file);
        const auto traj = MakeTrajectory(s.trajectory);
        const FeasibilityReport f = CheckFeasibility(*traj, s.airframe, s.horizon_s);
        for (const auto& w : f.warnings) fmt::print(stderr, "{}: warning: {}\n", file, w);
        PrintGainWarnings(file, s);
        fmt::print("{}: ok ({}, {} s, trajectory {}, controller {})\n", file, s.name, s.horizon_s,
                   s.trajectory.name(), ControllerName(s.controller));
      } catch (const ConfigError& e) {
        fmt::print(stderr, "{}\n", e.what());
        exit_code = kExitBadInput;
      }
    }
  });
}

}  // namespace rotorlab::cli
