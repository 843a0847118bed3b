#pragma once
// The trajectory kinds a scenario can name (`trajectory: {type: helix, ...}`): each a name, its
// params struct (with its declaration, params.h) and a factory. The built-ins (helix, circle,
// diamond, hover with its alias step, lemniscate) register in trajectory_registry.cc through
// RegisterTrajectory, the same function a plugin or a user's program calls
// (docs/extending-trajectory.md).

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "rotorlab/core/kinds.h"
#include "rotorlab/core/params.h"
#include "rotorlab/trajectory/trajectory_params.h"

namespace rotorlab {

class Trajectory;  // trajectory.h

struct TrajectoryKind : KindInfo {
  static constexpr std::string_view kSelector = "type";
  static constexpr bool kScalarShorthand = false;

  // Builds the trajectory from a value of this kind's params (already validated).
  std::function<std::unique_ptr<Trajectory>(const void* params)> make = {};

  // The process-wide registry, with the built-ins registered on first use.
  static KindRegistry<TrajectoryKind>& Registry();
};

// A scenario's trajectory: a registered kind and its params.
using TrajectoryConfig = KindValue<TrajectoryKind>;

// What a trajectory kind is made of: P is its params struct (with a static Declare).
template <class P>
struct TrajectoryRegistration {
  std::string name = {};
  std::string description = {};
  P defaults{};
  std::function<std::unique_ptr<Trajectory>(const P&)> make = {};
  // An alias is accepted but not listed, and the resolved scenario writes `written_name`.
  bool alias = false;
  std::string written_name = {};
};

// Adds a kind; throws KindError when the name is taken.
template <class P>
const TrajectoryKind& RegisterTrajectory(KindRegistry<TrajectoryKind>& registry,
                                         TrajectoryRegistration<P> r) {
  auto kind = std::make_unique<TrajectoryKind>();
  kind->written_name = r.written_name;
  kind->listed = !r.alias;
  InitKindInfo(*kind, std::move(r.name), std::move(r.description), r.defaults);
  kind->make = [make = std::move(r.make)](const void* p) {
    return make(*static_cast<const P*>(p));
  };
  return registry.Add(std::move(kind));
}

// The built-ins, registered into `registry` (TrajectoryKind::Registry() does this on first use).
void RegisterBuiltinTrajectories(KindRegistry<TrajectoryKind>& registry);

}  // namespace rotorlab
