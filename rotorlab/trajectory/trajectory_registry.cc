// The built-in trajectory kinds, registered like any other (RegisterTrajectory), and
// MakeTrajectory, which builds whatever kind a scenario names.

#include "rotorlab/trajectory/trajectory_registry.h"

#include <memory>

#include "rotorlab/trajectory/circle_trajectory.h"
#include "rotorlab/trajectory/diamond_trajectory.h"
#include "rotorlab/trajectory/helix_trajectory.h"
#include "rotorlab/trajectory/hover_trajectory.h"
#include "rotorlab/trajectory/lemniscate_trajectory.h"
#include "rotorlab/trajectory/trajectory.h"

namespace rotorlab {

template <class T, class P>
std::function<std::unique_ptr<Trajectory>(const P&)> Builds() {
  return [](const P& p) -> std::unique_ptr<Trajectory> { return std::make_unique<T>(p); };
}

void RegisterBuiltinTrajectories(KindRegistry<TrajectoryKind>& registry) {
  RegisterTrajectory<HelixParams>(
      registry, {.name = "helix",
                 .description = "p = c + (r cos(w t + phase), r sin(w t + phase), z0 + v_z t) "
                                "(docs/model.md §4.1, default)",
                 .make = Builds<HelixTrajectory, HelixParams>()});
  RegisterTrajectory<CircleParams>(
      registry, {.name = "circle",
                 .description = "the helix with v_z = 0 at height h (docs/model.md §4.2)",
                 .make = Builds<CircleTrajectory, CircleParams>()});
  RegisterTrajectory<DiamondParams>(
      registry,
      {.name = "diamond",
       .description =
           "four vertices joined by septic smooth-steps, stopping at each (docs/model.md §4.3)",
       .make = Builds<DiamondTrajectory, DiamondParams>()});
  RegisterTrajectory<HoverParams>(
      registry, {.name = "hover",
                 .description = "constant position (a step from the initial condition), optional "
                                "yaw step (docs/model.md §4.4)",
                 .make = Builds<HoverTrajectory, HoverParams>()});
  RegisterTrajectory<HoverParams>(registry, {.name = "step",
                                             .description = "alias of hover",
                                             .make = Builds<HoverTrajectory, HoverParams>(),
                                             .alias = true,
                                             .written_name = "hover"});
  RegisterTrajectory<LemniscateParams>(
      registry, {.name = "lemniscate",
                 .description = "figure-8 of Gerono: c + (a sin(w t), (a/2) sin(2 w t), h)",
                 .make = Builds<LemniscateTrajectory, LemniscateParams>()});
}

KindRegistry<TrajectoryKind>& TrajectoryKind::Registry() {
  static KindRegistry<TrajectoryKind>* registry = [] {
    auto* r = new KindRegistry<TrajectoryKind>("trajectory");
    RegisterBuiltinTrajectories(*r);
    return r;
  }();
  return *registry;
}

std::unique_ptr<Trajectory> MakeTrajectory(const TrajectoryConfig& config) {
  return config.kind().make(config.data());
}

}  // namespace rotorlab
