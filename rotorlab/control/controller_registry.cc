#include "rotorlab/control/controller_registry.h"

#include "rotorlab/control/pd_controller.h"

namespace rotorlab {
namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

}  // namespace

const std::vector<ControllerEntry>& ControllerRegistry() {
  static const std::vector<ControllerEntry> kEntries = {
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
  return std::visit(Overloaded{[](const PdParams&) -> std::string_view { return "pd"; }}, params);
}

std::unique_ptr<Controller> MakeController(const ControllerParams& params,
                                           const ControllerContext& context) {
  return std::visit(Overloaded{[&](const PdParams& p) -> std::unique_ptr<Controller> {
                      return std::make_unique<CascadedPdController>(p, context);
                    }},
                    params);
}

}  // namespace rotorlab
