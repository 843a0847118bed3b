#pragma once
// The tuners `rotorlab tune --method NAME` offers (issue 7): `pio` (optim/pigeon_inspired.h, the
// default) and the NLopt methods (optim/nlopt_minimizer.h). One table, so the CLI's message for an
// unknown name, the docs test and `--help` list the same names.

#include <memory>
#include <span>
#include <string_view>

#include "rotorlab/optim/box_minimizer.h"

namespace rotorlab {

struct MinimizerInfo {
  std::string_view name;
  bool batch = false;            // evaluates a whole generation per call (candidates in parallel)
  bool stochastic = false;       // uses the seed
  std::string_view description;  // one line
};

// pio first, then NloptMethods() in their order.
std::span<const MinimizerInfo> MinimizerMethods();

// nullptr for an unknown name.
std::unique_ptr<BoxMinimizer> MakeMinimizer(std::string_view name);

}  // namespace rotorlab
