// `rotorlab list [airframes|trajectories|disturbances|controllers]`
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "rotorlab/config/registry.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab::cli {
namespace {

void PrintSection(std::string_view title, const auto& rows) {
  fmt::print("{}:\n", title);
  for (const auto& row : rows) fmt::print("  {:<22} {}\n", row.name, row.description);
}

}  // namespace

void RegisterList(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("list", "List the registered airframes, trajectories, "
                                         "disturbances and controllers");
  auto what = std::make_shared<std::string>();
  cmd->add_option("what", *what, "airframes | trajectories | disturbances | controllers")
      ->check(CLI::IsMember({"airframes", "trajectories", "disturbances", "controllers"}));
  cmd->callback([what, &exit_code] {
    const bool all = what->empty();
    if (all || *what == "airframes") PrintSection("airframes", AirframePresets());
    if (all || *what == "trajectories") PrintSection("trajectories", TrajectoryKinds());
    if (all || *what == "disturbances") PrintSection("disturbances", DisturbanceKinds());
    if (all || *what == "controllers") PrintSection("controllers", ControllerRegistry());
    exit_code = kExitOk;
  });
}

}  // namespace rotorlab::cli
