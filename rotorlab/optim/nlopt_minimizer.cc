#include "rotorlab/optim/nlopt_minimizer.h"

#include <fmt/format.h>
#include <nlopt.h>

#include <algorithm>
#include <array>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>

namespace rotorlab {
namespace {

constexpr std::array kMethods = {
    NloptMethodInfo{"sbplx", NLOPT_LN_SBPLX, false, false,
                    "Subplex (Rowan): Nelder-Mead on subspaces, local, robust default"},
    NloptMethodInfo{"neldermead", NLOPT_LN_NELDERMEAD, false, false,
                    "Nelder-Mead simplex with bound constraints, local"},
    NloptMethodInfo{
        "bobyqa", NLOPT_LN_BOBYQA, false, false,
        "BOBYQA (Powell): quadratic models in a trust region, local, smooth objectives"},
    NloptMethodInfo{"cobyla", NLOPT_LN_COBYLA, false, false,
                    "COBYLA (Powell): linear models in a trust region, local"},
    NloptMethodInfo{"praxis", NLOPT_LN_PRAXIS, false, true,
                    "PRAXIS (Brent): principal-axis line searches, local, uses the seed"},
    NloptMethodInfo{"crs2", NLOPT_GN_CRS2_LM, true, true,
                    "controlled random search with local mutation (Kaelo & Ali), global"},
    NloptMethodInfo{"isres", NLOPT_GN_ISRES, true, true,
                    "improved stochastic ranking evolution strategy (Runarsson & Yao), global"},
    NloptMethodInfo{"esch", NLOPT_GN_ESCH, true, true,
                    "ESCH evolutionary algorithm (da Silva Santos et al.), global"},
    NloptMethodInfo{"direct", NLOPT_GN_DIRECT_L, true, false,
                    "DIRECT-L (Gablonsky & Kelley): deterministic box division, global"},
};

struct OptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};
using OptPtr = std::unique_ptr<std::remove_pointer_t<nlopt_opt>, OptDeleter>;

// What the C callback needs; an exception of the objective is kept here and rethrown after
// nlopt_optimize returns (NLopt is C and must not be unwound through).
struct CallbackData {
  std::function<double(std::span<const double>)> evaluate;
  std::exception_ptr error;
  nlopt_opt opt = nullptr;
};

double Callback(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto* d = static_cast<CallbackData*>(data);
  try {
    return d->evaluate(std::span<const double>(x, n));
  } catch (...) {
    d->error = std::current_exception();
    nlopt_force_stop(d->opt);
    return 0.0;
  }
}

void Check(nlopt_result result, const char* what) {
  if (result < 0) throw std::invalid_argument(fmt::format("nlopt: {} failed", what));
}

}  // namespace

std::span<const NloptMethodInfo> NloptMethods() {
  return kMethods;
}

const NloptMethodInfo* FindNloptMethod(std::string_view name) {
  for (const NloptMethodInfo& m : kMethods) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

NloptMinimizer::NloptMinimizer(std::string_view method) : info_(FindNloptMethod(method)) {
  if (info_ == nullptr) {
    throw std::invalid_argument(fmt::format("unknown NLopt method '{}'", method));
  }
}

std::size_t NloptMinimizer::MinimumBudget(std::size_t dimension) const {
  // The local model-based methods build their first model from n + 1 (COBYLA) to 2n + 1 (BOBYQA)
  // points; below that they stop without a step. One rule for all keeps the CLI message simple.
  return 2 * dimension + 2;
}

std::string NloptMinimizer::DoMinimize(const BoxBounds& bounds, const MinimizeOptions& options,
                                       const std::vector<double>& start,
                                       Evaluator& evaluator) const {
  const auto n = static_cast<unsigned>(bounds.dimension());
  OptPtr opt(nlopt_create(static_cast<nlopt_algorithm>(info_->algorithm), n));
  if (!opt) throw std::invalid_argument(fmt::format("nlopt: cannot create {}", info_->name));
  Check(nlopt_set_lower_bounds(opt.get(), bounds.lower.data()), "set_lower_bounds");
  Check(nlopt_set_upper_bounds(opt.get(), bounds.upper.data()), "set_upper_bounds");
  // maxeval counts calls; NLopt may stop earlier, never later.
  Check(nlopt_set_maxeval(opt.get(),
                          static_cast<int>(std::min<std::size_t>(options.budget, 1u << 30))),
        "set_maxeval");
  if (!info_->global) {
    std::vector<double> step(n);
    for (unsigned i = 0; i < n; ++i) step[i] = 0.25 * (bounds.upper[i] - bounds.lower[i]);
    Check(nlopt_set_initial_step(opt.get(), step.data()), "set_initial_step");
  }

  CallbackData data;
  data.opt = opt.get();
  std::size_t iteration = 0;  // one per call, from 0
  data.evaluate = [&](std::span<const double> x) {
    if (evaluator.remaining() == 0) {
      // NLopt keeps to maxeval; this only guards the budget if it ever asked once more.
      nlopt_force_stop(data.opt);
      return evaluator.f_best();
    }
    // NLopt keeps its points in the box up to rounding; the clamp makes that exact.
    const std::vector<double> p = ClampToBox(bounds, x);
    return evaluator.Evaluate(p, iteration++);
  };
  Check(nlopt_set_min_objective(opt.get(), Callback, &data), "set_min_objective");

  nlopt_srand(static_cast<unsigned long>(options.seed));
  std::vector<double> x = start;
  double f = 0.0;
  const nlopt_result result = nlopt_optimize(opt.get(), x.data(), &f);
  if (data.error) std::rethrow_exception(data.error);
  if (result == NLOPT_INVALID_ARGS || result == NLOPT_OUT_OF_MEMORY || result == NLOPT_FAILURE) {
    if (evaluator.empty()) {
      throw std::invalid_argument(
          fmt::format("nlopt {}: {}", info_->name, nlopt_result_to_string(result)));
    }
  }
  if (result == NLOPT_MAXEVAL_REACHED) return "budget";
  return fmt::format("nlopt: {}", nlopt_result_to_string(result));
}

}  // namespace rotorlab
