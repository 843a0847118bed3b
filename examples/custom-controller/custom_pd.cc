// The plugin: one registration, through the same function rotorlab's own controllers use.
#include "custom_pd.h"

ROTORLAB_PLUGIN(registrar) {
  rotorlab::RegisterController<custom::CustomPdParams>(
      registrar.controllers(),
      {.name = "custom_pd",
       .description = "cascaded PD written outside rotorlab (examples/custom-controller)",
       .make = [](const custom::CustomPdParams& p, const rotorlab::ControllerContext& context)
           -> std::unique_ptr<rotorlab::Controller> {
         return std::make_unique<custom::CustomPdController>(p, context);
       }});
}
