#pragma once
// Derivative-free minimisers from NLopt (Debian libnlopt-dev) behind the BoxMinimizer interface
// (issue 7). `rotorlab tune --method NAME` picks one by the names of NloptMethods().
//
// NLopt asks for one point at a time, so each batch holds one point: the tuner still evaluates
// that point's seeds and scenarios in parallel, but not several candidates at once as with PIO.
// The local methods (sbplx, neldermead, bobyqa, cobyla, praxis) start from MinimizeOptions::start
// (the box centre by default) with an initial step of a quarter of the box per coordinate; the
// global ones (crs2, isres, esch, direct) search the whole box. The only stopping rule is the
// budget (maxeval): NLopt's tolerances are left unset, so a method runs until the budget is used
// unless it stops on its own (roundoff, a converged simplex), which stop_reason then says.
// The stochastic methods (crs2, isres, esch, praxis) draw from NLopt's generator, seeded with
// nlopt_srand(seed) just before each run, so the same seed gives the same search. NLopt's
// generator is process-wide: two NLopt searches must not run at the same time.

#include <span>
#include <string_view>

#include "rotorlab/optim/box_minimizer.h"

namespace rotorlab {

struct NloptMethodInfo {
  std::string_view name;         // as --method spells it
  int algorithm = 0;             // nlopt_algorithm
  bool global = false;           // searches the whole box (no start point)
  bool stochastic = false;       // uses the seed
  std::string_view description;  // one line, for the docs and `rotorlab list`
};

std::span<const NloptMethodInfo> NloptMethods();
const NloptMethodInfo* FindNloptMethod(std::string_view name);

class NloptMinimizer final : public BoxMinimizer {
 public:
  // Throws std::invalid_argument for a name that is not in NloptMethods().
  explicit NloptMinimizer(std::string_view method);

  std::size_t MinimumBudget(std::size_t dimension) const override;
  std::string_view name() const override { return info_->name; }

 private:
  std::string DoMinimize(const BoxBounds& bounds, const MinimizeOptions& options,
                         const std::vector<double>& start, Evaluator& evaluator) const override;

  const NloptMethodInfo* info_;
};

}  // namespace rotorlab
