#pragma once
// The controller kinds a scenario can name (`controller: dlsdf`, `controller: {name: pd, ...}`):
// each a name, its params struct (with its declaration, params.h), its defaults and a factory.
// The built-ins register in controller_registry.cc through RegisterController, the same function
// a plugin or a user's program calls (docs/extending-controller.md); `rotorlab list controllers`
// and `rotorlab describe controller NAME` read the registry.

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/control/controller.h"
#include "rotorlab/core/kinds.h"
#include "rotorlab/core/params.h"

namespace rotorlab {

struct ControllerKind : KindInfo {
  static constexpr std::string_view kSelector = "name";
  static constexpr bool kScalarShorthand = true;

  // Builds a controller from a value of this kind's params (already validated) and the context
  // (the controller's airframe model and loop periods). Setup only: may allocate and throw.
  std::function<std::unique_ptr<Controller>(const void* params, const ControllerContext& context)>
      make = {};
  // The paper's proposed method (dlsdf): the observer preset (estimation.observer.kind: preset)
  // gives it the LESO, and paper mode leaves its sensing alone. Every other kind gets no observer
  // from the preset and the true state in paper mode.
  bool proposed_method = false;

  // The process-wide registry, with the built-ins registered on first use.
  static KindRegistry<ControllerKind>& Registry();
};

// A scenario's controller: a registered kind and its params.
using ControllerConfig = KindValue<ControllerKind>;

// What a controller kind is made of: P is its params struct (with a static Declare). Several kinds
// may share a struct with different defaults (the sliding-mode family); `validate` adds the kind's
// own check beyond P's Validate() (e.g. that the reaching law matches the name).
template <class P>
struct ControllerRegistration {
  std::string name = {};
  std::string description = {};
  P defaults{};
  std::function<std::unique_ptr<Controller>(const P&, const ControllerContext&)> make = {};
  bool proposed_method = false;
  std::function<ValidationIssues(const P&)> validate = {};
  // Kinds that share P: which values of P this kind stands for when a P is assigned without a
  // name (kinds.h, KindInfo::claims).
  std::function<bool(const P&)> claims = {};
};

// Adds a kind; throws KindError when the name is taken.
template <class P>
const ControllerKind& RegisterController(KindRegistry<ControllerKind>& registry,
                                         ControllerRegistration<P> r) {
  auto kind = std::make_unique<ControllerKind>();
  kind->proposed_method = r.proposed_method;
  InitKindInfo(*kind, std::move(r.name), std::move(r.description), r.defaults,
               std::move(r.validate));
  kind->make = [make = std::move(r.make)](const void* p, const ControllerContext& context) {
    return make(*static_cast<const P*>(p), context);
  };
  if (r.claims) {
    kind->claims = [claims = std::move(r.claims)](const void* p) {
      return claims(*static_cast<const P*>(p));
    };
  }
  return registry.Add(std::move(kind));
}

// The built-ins, registered into `registry` (ControllerKind::Registry() does this on first use).
void RegisterBuiltinControllers(KindRegistry<ControllerKind>& registry);

// Shorthands on the process-wide registry.
const ControllerKind* FindController(std::string_view name);  // nullptr when unknown
std::vector<const ControllerKind*> ControllerKinds();         // the listed ones, in order
inline std::string_view ControllerName(const ControllerConfig& config) {
  return config.name();
}

// Builds the controller of `config` with its kind's factory.
std::unique_ptr<Controller> MakeController(const ControllerConfig& config,
                                           const ControllerContext& context);

}  // namespace rotorlab
