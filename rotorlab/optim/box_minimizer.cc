#include "rotorlab/optim/box_minimizer.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rotorlab {

bool BoxBounds::Contains(std::span<const double> x) const {
  if (x.size() != dimension()) return false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= lower[i] && x[i] <= upper[i])) return false;  // NaN is outside
  }
  return true;
}

std::vector<std::string> BoxBounds::Validate() const {
  std::vector<std::string> issues;
  if (lower.size() != upper.size()) {
    issues.push_back(fmt::format("lower has {} bounds, upper {}", lower.size(), upper.size()));
    return issues;
  }
  if (lower.empty()) issues.push_back("no dimensions");
  for (std::size_t i = 0; i < lower.size(); ++i) {
    if (!std::isfinite(lower[i]) || !std::isfinite(upper[i])) {
      issues.push_back(fmt::format("dimension {}: bounds must be finite", i));
    } else if (!(lower[i] < upper[i])) {
      issues.push_back(
          fmt::format("dimension {}: lower {} must be below upper {}", i, lower[i], upper[i]));
    }
  }
  return issues;
}

std::vector<double> ClampToBox(const BoxBounds& bounds, std::span<const double> x) {
  std::vector<double> out(x.begin(), x.end());
  for (std::size_t i = 0; i < out.size() && i < bounds.dimension(); ++i) {
    out[i] = std::clamp(out[i], bounds.lower[i], bounds.upper[i]);
  }
  return out;
}

BoxMinimizer::Evaluator::Evaluator(const BoxBounds& bounds, const BatchObjective& objective,
                                   std::size_t budget)
    : bounds_(bounds), objective_(objective), budget_(budget) {
  history_.reserve(budget);
}

std::vector<double> BoxMinimizer::Evaluator::Evaluate(
    const std::vector<std::vector<double>>& points, std::size_t iteration) {
  if (points.empty()) return {};
  if (points.size() > remaining()) {
    throw std::logic_error(
        fmt::format("optimizer asked for {} evaluations with {} left", points.size(), remaining()));
  }
  for (const auto& x : points) {
    if (!bounds_.Contains(x)) throw std::logic_error("optimizer asked for a point outside the box");
  }
  std::vector<double> values = objective_(points, iteration);
  if (values.size() != points.size()) {
    throw std::invalid_argument(
        fmt::format("objective returned {} values for {} points", values.size(), points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(
          fmt::format("objective returned a non-finite value ({}) at evaluation {}", values[i],
                      history_.size()));
    }
    Evaluation e;
    e.index = history_.size();
    e.iteration = iteration;
    e.x = points[i];
    e.value = values[i];
    // Strictly better only: among equal values the first one found stays the best.
    if (history_.empty() || values[i] < history_[best_].value) best_ = e.index;
    e.best_so_far = history_.empty() ? values[i] : std::min(values[i], history_.back().best_so_far);
    history_.push_back(std::move(e));
  }
  return values;
}

double BoxMinimizer::Evaluator::Evaluate(std::span<const double> point, std::size_t iteration) {
  return Evaluate(std::vector<std::vector<double>>{std::vector<double>(point.begin(), point.end())},
                  iteration)
      .front();
}

MinimizeResult BoxMinimizer::Minimize(const BoxBounds& bounds, const BatchObjective& objective,
                                      const MinimizeOptions& options) const {
  const std::vector<std::string> issues = bounds.Validate();
  if (!issues.empty()) throw std::invalid_argument(fmt::format("{}: {}", name(), issues.front()));
  if (!objective) throw std::invalid_argument(fmt::format("{}: no objective", name()));
  const std::size_t minimum = MinimumBudget(bounds.dimension());
  if (options.budget < minimum) {
    throw std::invalid_argument(
        fmt::format("{}: budget {} is below the {} evaluations it needs "
                    "in {} dimensions",
                    name(), options.budget, minimum, bounds.dimension()));
  }
  std::vector<double> start(bounds.dimension());
  if (options.start) {
    if (!bounds.Contains(*options.start)) {
      throw std::invalid_argument(fmt::format("{}: the start point is not in the box", name()));
    }
    start = *options.start;
  } else {
    for (std::size_t i = 0; i < start.size(); ++i) {
      start[i] = 0.5 * (bounds.lower[i] + bounds.upper[i]);
    }
  }

  Evaluator evaluator(bounds, objective, options.budget);
  std::string reason = DoMinimize(bounds, options, start, evaluator);
  if (evaluator.empty()) throw std::logic_error(fmt::format("{}: evaluated nothing", name()));
  MinimizeResult result;
  result.x_best = evaluator.x_best();
  result.f_best = evaluator.f_best();
  result.evaluations = evaluator.evaluations();
  result.history = evaluator.TakeHistory();
  result.stop_reason = std::move(reason);
  return result;
}

}  // namespace rotorlab
