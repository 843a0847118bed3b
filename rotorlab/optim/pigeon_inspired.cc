#include "rotorlab/optim/pigeon_inspired.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "rotorlab/core/rng.h"

namespace rotorlab {
namespace {

constexpr std::size_t kMinFlock = 4;
constexpr std::size_t kMaxAutoFlock = 50;
constexpr double kWeightEpsilon = 1e-12;

// ceil(N/2), ceil(N/4), ... while at least 2 pigeons remain.
std::vector<std::size_t> LandmarkSizes(std::size_t flock) {
  std::vector<std::size_t> sizes;
  for (std::size_t n = (flock + 1) / 2; n >= 2; n = (n + 1) / 2) {
    sizes.push_back(n);
    if (n == 2) break;
  }
  return sizes;
}

std::size_t AutoFlock(std::size_t budget) {
  const double n = std::round(std::sqrt(static_cast<double>(budget) / 2.0));
  return std::clamp(static_cast<std::size_t>(n), kMinFlock, kMaxAutoFlock);
}

std::size_t MinimumFor(std::size_t flock) {
  const std::vector<std::size_t> landmark = LandmarkSizes(flock);
  return 2 * flock + std::accumulate(landmark.begin(), landmark.end(), std::size_t{0});
}

// One coordinate after a move: a pigeon that would leave the box stops on the bound it crossed
// and that velocity component is reversed. Stopping on the bound (not reflecting back inside)
// makes a minimum on the bound reachable exactly; reversing rather than zeroing the velocity
// keeps a pigeon from sticking to a wall (measured on 2-D Rosenbrock in [-2, 2]^2, 4000
// evaluations: zeroing left 4 of 60 seeds above f = 1e-4, reversing none).
void KeepInBox(double lo, double hi, double& x, double& v) {
  if (x > hi || x < lo) {
    x = std::clamp(x, lo, hi);
    v = -v;
  }
}

}  // namespace

std::vector<std::string> PioParams::Validate() const {
  std::vector<std::string> issues;
  if (flock_size != 0 && flock_size < kMinFlock) {
    issues.push_back(fmt::format("flock_size: {} must be 0 (from the budget) or at least {}",
                                 flock_size, kMinFlock));
  }
  if (!std::isfinite(map_compass_factor) || map_compass_factor < 0.0) {
    issues.push_back(
        fmt::format("map_compass_factor: {} must be finite and >= 0", map_compass_factor));
  }
  if (!(min_inertia >= 0.0 && min_inertia < 1.0)) {
    issues.push_back(fmt::format("min_inertia: {} must be in [0, 1)", min_inertia));
  }
  return issues;
}

PigeonInspiredOptimizer::PigeonInspiredOptimizer(PioParams params) : params_(params) {
  const std::vector<std::string> issues = params_.Validate();
  if (!issues.empty()) throw std::invalid_argument("PioParams: " + issues.front());
}

std::size_t PigeonInspiredOptimizer::MinimumBudget(std::size_t /*dimension*/) const {
  return MinimumFor(params_.flock_size == 0 ? kMinFlock : params_.flock_size);
}

PioSchedule PigeonInspiredOptimizer::Schedule(std::size_t budget) const {
  PioSchedule s;
  s.flock_size = params_.flock_size == 0 ? AutoFlock(budget) : params_.flock_size;
  const std::size_t minimum = MinimumFor(s.flock_size);
  if (budget < minimum) {
    throw std::invalid_argument(
        fmt::format("pio: budget {} is below the {} evaluations a flock of {} needs", budget,
                    minimum, s.flock_size));
  }
  s.landmark_sizes = LandmarkSizes(s.flock_size);
  const std::size_t landmark =
      std::accumulate(s.landmark_sizes.begin(), s.landmark_sizes.end(), std::size_t{0});
  s.map_compass_generations = (budget - landmark - s.flock_size) / s.flock_size;
  s.evaluations = s.flock_size * (1 + s.map_compass_generations) + landmark;
  return s;
}

std::string PigeonInspiredOptimizer::DoMinimize(const BoxBounds& bounds,
                                                const MinimizeOptions& options,
                                                const std::vector<double>& start,
                                                Evaluator& evaluator) const {
  const PioSchedule schedule = Schedule(options.budget);
  const std::size_t n = schedule.flock_size;
  const std::size_t d = bounds.dimension();
  Rng rng(options.seed);

  std::vector<std::vector<double>> x(n, std::vector<double>(d));
  std::vector<std::vector<double>> v(n, std::vector<double>(d));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < d; ++j) {
      const double lo = bounds.lower[j], hi = bounds.upper[j];
      x[i][j] = i == 0 ? start[j] : rng.Uniform(lo, hi);
      v[i][j] = rng.Uniform(-0.5, 0.5) * (hi - lo);
    }
  }
  std::size_t generation = 0;
  std::vector<double> f = evaluator.Evaluate(x, generation);

  // Map-and-compass phase.
  for (std::size_t t = 1; t <= schedule.map_compass_generations; ++t) {
    ++generation;
    const std::vector<double> x_g = evaluator.x_best();
    const double decay = std::max(std::exp(-params_.map_compass_factor * static_cast<double>(t)),
                                  params_.min_inertia);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < d; ++j) {
        v[i][j] = v[i][j] * decay + rng.Uniform() * (x_g[j] - x[i][j]);
        x[i][j] += v[i][j];
        KeepInBox(bounds.lower[j], bounds.upper[j], x[i][j], v[i][j]);
      }
    }
    f = evaluator.Evaluate(x, generation);
  }

  // Landmark phase.
  for (const std::size_t keep : schedule.landmark_sizes) {
    ++generation;
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    // Ties keep the earlier pigeon, so the order is a function of the values alone.
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return f[a] < f[b]; });
    std::vector<std::vector<double>> kept;
    std::vector<double> kept_f;
    for (std::size_t k = 0; k < keep; ++k) {
      kept.push_back(std::move(x[order[k]]));
      kept_f.push_back(f[order[k]]);
    }
    x = std::move(kept);
    const double shift = std::min(0.0, kept_f.front());
    std::vector<double> centre(d, 0.0);
    double total = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double w = 1.0 / (kept_f[i] - shift + kWeightEpsilon);
      total += w;
      for (std::size_t j = 0; j < d; ++j) centre[j] += w * x[i][j];
    }
    for (std::size_t j = 0; j < d; ++j) {
      // The weighted mean of points in the box is in the box; the clamp only absorbs rounding.
      centre[j] = std::clamp(centre[j] / total, bounds.lower[j], bounds.upper[j]);
    }
    for (auto& xi : x) {
      for (std::size_t j = 0; j < d; ++j) {
        xi[j] = std::clamp(xi[j] + rng.Uniform() * (centre[j] - xi[j]), bounds.lower[j],
                           bounds.upper[j]);
      }
    }
    f = evaluator.Evaluate(x, generation);
  }
  return fmt::format(
      "schedule complete: {} pigeons, {} map-and-compass and {} landmark generations", n,
      schedule.map_compass_generations, schedule.landmark_sizes.size());
}

}  // namespace rotorlab
