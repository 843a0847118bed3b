#pragma once
// The one table of controller names: `rotorlab list controllers` prints it, the config reader maps
// a name to its default parameters with it, and MakeController builds from the params.

#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "rotorlab/control/controller.h"
#include "rotorlab/control/controller_params.h"

namespace rotorlab {

struct ControllerEntry {
  std::string_view name;         // as written in scenario files and on the command line
  std::string_view description;  // one line
  ControllerParams defaults;
};

const std::vector<ControllerEntry>& ControllerRegistry();
const ControllerEntry* FindController(std::string_view name);
std::string_view ControllerName(const ControllerParams& params);

std::unique_ptr<Controller> MakeController(const ControllerParams& params,
                                           const ControllerContext& context);

}  // namespace rotorlab
