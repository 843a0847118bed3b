#include "rotorlab/optim/minimizer_registry.h"

#include <vector>

#include "rotorlab/optim/nlopt_minimizer.h"
#include "rotorlab/optim/pigeon_inspired.h"

namespace rotorlab {
namespace {

std::vector<MinimizerInfo> BuildTable() {
  std::vector<MinimizerInfo> table;
  table.push_back({"pio", true, true,
                   "pigeon-inspired optimisation (Duan & Qiao 2014): map-and-compass, then "
                   "landmark phase; global, whole generations in parallel"});
  for (const NloptMethodInfo& m : NloptMethods()) {
    table.push_back({m.name, false, m.stochastic, m.description});
  }
  return table;
}

}  // namespace

std::span<const MinimizerInfo> MinimizerMethods() {
  static const std::vector<MinimizerInfo> table = BuildTable();
  return table;
}

std::unique_ptr<BoxMinimizer> MakeMinimizer(std::string_view name) {
  if (name == "pio") return std::make_unique<PigeonInspiredOptimizer>();
  if (FindNloptMethod(name) != nullptr) return std::make_unique<NloptMinimizer>(name);
  return nullptr;
}

}  // namespace rotorlab
