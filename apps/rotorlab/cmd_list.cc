// `rotorlab list [airframes|trajectories|disturbances|controllers|scenarios|experiments]`
#include <fmt/format.h>

#include <string>

#include "commands.h"
#include "rotorlab/config/builtin.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/disturbance/disturbance_registry.h"
#include "rotorlab/dynamics/quadrotor_params.h"
#include "rotorlab/trajectory/trajectory_registry.h"

namespace rotorlab::cli {
namespace {

void PrintSection(std::string_view title, const auto& rows) {
  fmt::print("{}:\n", title);
  for (const auto& row : rows) fmt::print("  {:<22} {}\n", row.name, row.description);
}

// A registry's listed kinds; a kind a plugin registered says which file it came from.
void PrintKinds(std::string_view title, const KindRegistryBase& registry) {
  fmt::print("{}:\n", title);
  for (const KindInfo* kind : registry.All()) {
    if (!kind->listed) continue;
    fmt::print("  {:<22} {}{}\n", kind->name, kind->description,
               kind->origin == "built-in" ? "" : fmt::format(" [plugin: {}]", kind->origin));
  }
}

// The shipped scenarios and experiments with the description their file gives.
void PrintBuiltins() {
  fmt::print("scenarios:\n");
  for (const BuiltinText& b : BuiltinScenarios()) {
    const ScenarioParams s = ParseScenario(b.yaml, fmt::format("builtin:{}", b.name));
    fmt::print("  {:<22} {}\n", b.name, s.description);
  }
  fmt::print("experiments:\n");
  for (const BuiltinText& b : BuiltinExperiments()) {
    const ExperimentPlan plan = LoadBuiltinExperiment(b.name);
    fmt::print("  {:<22} {} ({} groups x {} seeds)\n", b.name, plan.description, plan.groups.size(),
               plan.seeds.size());
  }
}

}  // namespace

void RegisterList(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("list",
                                 "List the registered airframes, trajectories, "
                                 "disturbances, controllers and the shipped scenarios "
                                 "and experiments");
  auto what = std::make_shared<std::string>();
  cmd->add_option("what", *what,
                  "airframes | trajectories | disturbances | controllers | scenarios | experiments")
      ->check(CLI::IsMember({"airframes", "trajectories", "disturbances", "controllers",
                             "scenarios", "experiments"}));
  cmd->callback([what, &exit_code] {
    const bool all = what->empty();
    if (all || *what == "airframes") PrintSection("airframes", AirframePresets());
    if (all || *what == "trajectories") PrintKinds("trajectories", TrajectoryKind::Registry());
    if (all || *what == "disturbances") PrintKinds("disturbances", DisturbanceKind::Registry());
    if (all || *what == "controllers") PrintKinds("controllers", ControllerKind::Registry());
    if (all || *what == "scenarios" || *what == "experiments") PrintBuiltins();
    exit_code = kExitOk;
  });
}

}  // namespace rotorlab::cli
