#include "rotorlab/control/controller_registry.h"

#include "rotorlab/control/lqr_controller.h"
#include "rotorlab/control/pd_controller.h"
#include "rotorlab/control/pid_controller.h"
#include "rotorlab/control/se3_controller.h"
#include "rotorlab/control/sliding_mode_controller.h"
#include "rotorlab/control/super_twisting_controller.h"
#include "rotorlab/core/overloaded.h"

namespace rotorlab {

const std::vector<ControllerEntry>& ControllerRegistry() {
  static const std::vector<ControllerEntry> kEntries = {
      {"smc", "SMC: dual-loop sliding-mode cascade, reaching term sign(s) (paper eq. 22; chatters)",
       SmcDefaults()},
      {"fsmc", "FSMC: sliding-mode cascade, 7x7 fuzzy reaching law on (L_sn, L_o) (Table 4)",
       FsmcDefaults()},
      {"dlsdf", "DLSDF-SMC: sliding-mode cascade, single-input signed-distance fuzzy law (Table 5)",
       DlsdfDefaults()},
      {"smc_sat", "SMC with boundary layer sat(s/phi_s) (reference, not in the paper)",
       SmcSatDefaults()},
      {"pid",
       "cascaded PID in PX4's structure: position P -> velocity PID -> thrust vector -> "
       "quaternion attitude P -> rate PID, anti-windup (baseline)",
       PidParams{}},
      {"lqr",
       "LQR tracking on the linearised channels: per-axis position LQR -> tanh mapping -> "
       "6x6 attitude LQR from the CARE (eqs. 47-48, sign corrected) (baseline)",
       LqrParams{}},
      {"se3",
       "geometric tracking on SE(3) (Lee, Leok & McClamroch 2010), analytic desired rates "
       "(baseline)",
       Se3Params{}},
      {"stsmc", "super-twisting second-order sliding mode on the paper's cascade (baseline)",
       SuperTwistingParams{}},
      {"pd", "cascaded PD: position PD with acceleration feed-forward -> attitude PD (baseline)",
       PdParams{}},
  };
  return kEntries;
}

const ControllerEntry* FindController(std::string_view name) {
  for (const auto& entry : ControllerRegistry()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

std::string_view ControllerName(const ControllerParams& params) {
  return std::visit(Overloaded{
                        [](const PdParams&) -> std::string_view { return "pd"; },
                        [](const SlidingModeParams& p) -> std::string_view {
                          return SlidingControllerName(p.reaching);
                        },
                        [](const PidParams&) -> std::string_view { return "pid"; },
                        [](const LqrParams&) -> std::string_view { return "lqr"; },
                        [](const Se3Params&) -> std::string_view { return "se3"; },
                        [](const SuperTwistingParams&) -> std::string_view { return "stsmc"; },
                    },
                    params);
}

std::unique_ptr<Controller> MakeController(const ControllerParams& params,
                                           const ControllerContext& context) {
  return std::visit(Overloaded{
                        [&](const PdParams& p) -> std::unique_ptr<Controller> {
                          return std::make_unique<CascadedPdController>(p, context);
                        },
                        [&](const SlidingModeParams& p) -> std::unique_ptr<Controller> {
                          return MakeSlidingModeController(p, context);
                        },
                        [&](const PidParams& p) -> std::unique_ptr<Controller> {
                          return std::make_unique<PidController>(p, context);
                        },
                        [&](const LqrParams& p) -> std::unique_ptr<Controller> {
                          return std::make_unique<LqrController>(p, context);
                        },
                        [&](const Se3Params& p) -> std::unique_ptr<Controller> {
                          return std::make_unique<GeometricSe3Controller>(p, context);
                        },
                        [&](const SuperTwistingParams& p) -> std::unique_ptr<Controller> {
                          return std::make_unique<SuperTwistingController>(p, context);
                        },
                    },
                    params);
}

}  // namespace rotorlab
