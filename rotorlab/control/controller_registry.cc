// The built-in controller kinds, registered like any other (RegisterController).

#include "rotorlab/control/controller_registry.h"

#include <fmt/format.h>

#include "rotorlab/control/lqr_controller.h"
#include "rotorlab/control/pd_controller.h"
#include "rotorlab/control/pid_controller.h"
#include "rotorlab/control/se3_controller.h"
#include "rotorlab/control/sliding_mode_controller.h"
#include "rotorlab/control/super_twisting_controller.h"

namespace rotorlab {
namespace {

template <class C, class P>
std::function<std::unique_ptr<Controller>(const P&, const ControllerContext&)> Builds() {
  return [](const P& p, const ControllerContext& context) -> std::unique_ptr<Controller> {
    return std::make_unique<C>(p, context);
  };
}

// One kind per reaching law of the sliding-mode cascade: the name fixes the law.
void RegisterSliding(KindRegistry<ControllerKind>& registry, std::string description,
                     SlidingModeParams defaults, bool proposed) {
  const ReachingLaw law = defaults.reaching;
  RegisterController<SlidingModeParams>(
      registry, {.name = std::string(SlidingControllerName(law)),
                 .description = std::move(description),
                 .defaults = defaults,
                 .make =
                     [](const SlidingModeParams& p, const ControllerContext& context) {
                       return MakeSlidingModeController(p, context);
                     },
                 .proposed_method = proposed,
                 .validate =
                     [law](const SlidingModeParams& p) {
                       ValidationIssues out;
                       if (p.reaching != law) {
                         out.push_back({"reaching", std::string(SlidingControllerName(p.reaching)),
                                        fmt::format("the {} controller uses its own reaching law",
                                                    SlidingControllerName(law))});
                       }
                       return out;
                     },
                 .claims = [law](const SlidingModeParams& p) { return p.reaching == law; }});
}

}  // namespace

void RegisterBuiltinControllers(KindRegistry<ControllerKind>& registry) {
  RegisterSliding(
      registry,
      "SMC: dual-loop sliding-mode cascade, reaching term sign(s) (paper eq. 22; chatters)",
      SmcDefaults(), false);
  RegisterSliding(registry,
                  "FSMC: sliding-mode cascade, 7x7 fuzzy reaching law on (L_sn, L_o) (Table 4)",
                  FsmcDefaults(), false);
  RegisterSliding(
      registry, "DLSDF-SMC: sliding-mode cascade, single-input signed-distance fuzzy law (Table 5)",
      DlsdfDefaults(), true);
  RegisterSliding(registry, "SMC with boundary layer sat(s/phi_s) (reference, not in the paper)",
                  SmcSatDefaults(), false);
  RegisterController<PidParams>(
      registry, {.name = "pid",
                 .description =
                     "cascaded PID in PX4's structure: position P -> velocity PID -> thrust vector "
                     "-> quaternion attitude P -> rate PID, anti-windup (baseline)",
                 .make = Builds<PidController, PidParams>()});
  RegisterController<LqrParams>(
      registry,
      {.name = "lqr",
       .description = "LQR tracking on the linearised channels: per-axis position LQR -> tanh "
                      "mapping -> 6x6 attitude LQR from the CARE (eqs. 47-48, sign corrected) "
                      "(baseline)",
       .make = Builds<LqrController, LqrParams>()});
  RegisterController<Se3Params>(
      registry, {.name = "se3",
                 .description = "geometric tracking on SE(3) (Lee, Leok & McClamroch 2010), "
                                "analytic desired rates (baseline)",
                 .make = Builds<GeometricSe3Controller, Se3Params>()});
  RegisterController<SuperTwistingParams>(
      registry,
      {.name = "stsmc",
       .description = "super-twisting second-order sliding mode on the paper's cascade (baseline)",
       .make = Builds<SuperTwistingController, SuperTwistingParams>()});
  RegisterController<PdParams>(
      registry,
      {.name = "pd",
       .description =
           "cascaded PD: position PD with acceleration feed-forward -> attitude PD (baseline)",
       .make = Builds<CascadedPdController, PdParams>()});
}

KindRegistry<ControllerKind>& ControllerKind::Registry() {
  static KindRegistry<ControllerKind>* registry = [] {
    auto* r = new KindRegistry<ControllerKind>("controller");
    RegisterBuiltinControllers(*r);
    return r;
  }();
  return *registry;
}

const ControllerKind* FindController(std::string_view name) {
  return ControllerKind::Registry().Find(name);
}

std::vector<const ControllerKind*> ControllerKinds() {
  std::vector<const ControllerKind*> out;
  for (const KindInfo* kind : ControllerKind::Registry().All()) {
    if (kind->listed) out.push_back(static_cast<const ControllerKind*>(kind));
  }
  return out;
}

std::unique_ptr<Controller> MakeController(const ControllerConfig& config,
                                           const ControllerContext& context) {
  return config.kind().make(config.data(), context);
}

}  // namespace rotorlab
