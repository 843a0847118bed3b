#pragma once
// The names a scenario file may use for trajectory and disturbance types (docs/scenario-format.md),
// for `rotorlab list` and the config reader's error messages. Airframe presets live in
// dynamics/quadrotor_params.h (AirframePresets()) and controllers in control/controller_registry.h.

#include <string_view>
#include <vector>

namespace rotorlab {

// The names accepted as `trajectory.type` and `disturbances[i].type`, with a one-line description
// each (`rotorlab list`). Aliases (trajectory "step" = "hover") are accepted but not listed.
struct NamedKind {
  std::string_view name;
  std::string_view description;
};
const std::vector<NamedKind>& TrajectoryKinds();
const std::vector<NamedKind>& DisturbanceKinds();

}  // namespace rotorlab
