#pragma once
// The disturbance kinds a scenario can list (`disturbances: [{type: wind, ...}]`): each a name, its
// params struct (with its declaration, params.h) and a factory. The built-ins (spec §13: D1–D6)
// register in disturbance_registry.cc through RegisterDisturbance, the same function a plugin or a
// user's program calls (docs/extending-disturbance.md).

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/core/kinds.h"
#include "rotorlab/core/params.h"
#include "rotorlab/disturbance/disturbance_params.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {

class Disturbance;  // disturbance.h

struct DisturbanceKind : KindInfo {
  static constexpr std::string_view kSelector = "type";
  static constexpr bool kScalarShorthand = false;

  // Builds the time-varying source from a value of this kind's params (already validated):
  // `plant` is the true airframe, `index` the entry's position in the scenario's list (it names
  // the random stream). May return nullptr for a kind that is not time-varying (D5 mismatch).
  std::function<std::unique_ptr<Disturbance>(const void* params, const QuadrotorParams& plant,
                                             int index)>
      make = {};

  // The process-wide registry, with the built-ins registered on first use.
  static KindRegistry<DisturbanceKind>& Registry();
};

// One entry of a scenario's disturbance list: a registered kind and its params.
using DisturbanceConfig = KindValue<DisturbanceKind>;

// What a disturbance kind is made of: P is its params struct (with a static Declare).
template <class P>
struct DisturbanceRegistration {
  std::string name = {};
  std::string description = {};
  P defaults{};
  std::function<std::unique_ptr<Disturbance>(const P&, const QuadrotorParams& plant, int index)>
      make = {};
  // A kind that only presets another's defaults writes that kind's name in the resolved scenario
  // (every field follows, so nothing is lost): paper_random_strong is written paper_random.
  std::string written_name = {};
};

// Adds a kind; throws KindError when the name is taken.
template <class P>
const DisturbanceKind& RegisterDisturbance(KindRegistry<DisturbanceKind>& registry,
                                           DisturbanceRegistration<P> r) {
  auto kind = std::make_unique<DisturbanceKind>();
  kind->written_name = r.written_name;
  InitKindInfo(*kind, std::move(r.name), std::move(r.description), r.defaults);
  kind->make = [make = std::move(r.make)](const void* p, const QuadrotorParams& plant, int index) {
    return make(*static_cast<const P*>(p), plant, index);
  };
  return registry.Add(std::move(kind));
}

// The built-ins, registered into `registry` (DisturbanceKind::Registry() does this on first use).
void RegisterBuiltinDisturbances(KindRegistry<DisturbanceKind>& registry);

}  // namespace rotorlab
