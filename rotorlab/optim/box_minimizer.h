#pragma once
// Box-constrained minimisation over a batch objective (issue 7, spec §19 Q6): the interface every
// gain tuner implements (optim/README.md). The objective takes a batch of candidate points and
// returns their values in the same order, so a population method hands over a whole generation at
// once and the caller may evaluate it in parallel; as long as the objective is a deterministic
// function of each point, the search (and its result) does not depend on how the batch is
// evaluated or on the number of threads.
//
// NVI: Minimize() validates the bounds and the options, then runs the method's DoMinimize(), which
// sees the objective only through an Evaluator. The Evaluator enforces the budget, checks that
// every point lies in the box and every value is finite, and records the history (every
// evaluation in order, with the best value so far), so every method reports the same way.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rotorlab {

struct BoxBounds {
  std::vector<double> lower;
  std::vector<double> upper;

  std::size_t dimension() const { return lower.size(); }
  bool Contains(std::span<const double> x) const;
  // Problems, one line each: sizes differ, empty, a bound not finite, lower >= upper.
  std::vector<std::string> Validate() const;
};

// values[i] = f(points[i]); every value must be finite (a tuner maps a failed candidate to a large
// finite penalty). `iteration` is the method's generation or iteration that asks (for the
// caller's records; the values must not depend on it). Called from the thread that called
// Minimize(), never concurrently.
using BatchObjective = std::function<std::vector<double>(
    const std::vector<std::vector<double>>& points, std::size_t iteration)>;

struct MinimizeOptions {
  std::size_t budget = 1000;  // the most objective evaluations (points, not batches); >= 1
  std::uint64_t seed = 1;     // every random draw of the method comes from it
  // Where local methods start and population methods place their first member; the box centre
  // when absent. Must lie in the box.
  std::optional<std::vector<double>> start;
};

struct Evaluation {
  std::size_t index = 0;      // 0-based position in evaluation order
  std::size_t iteration = 0;  // the method's generation or iteration that asked for the point
  std::vector<double> x;
  double value = 0.0;
  double best_so_far = 0.0;  // min of value over evaluations 0..index
};

struct MinimizeResult {
  std::vector<double> x_best;  // the best point evaluated (the first one of equal values)
  double f_best = 0.0;
  std::size_t evaluations = 0;
  std::vector<Evaluation> history;  // every evaluation, in order
  std::string stop_reason;          // "budget", or the method's own reason
};

class BoxMinimizer {
 public:
  virtual ~BoxMinimizer() = default;

  // The method's name as `rotorlab tune --method` spells it.
  virtual std::string_view name() const = 0;

  // Throws std::invalid_argument for invalid bounds or options (a budget below what the method
  // needs, a start outside the box) and for a non-finite value or a wrong number of values from
  // the objective; exceptions of the objective propagate unchanged.
  MinimizeResult Minimize(const BoxBounds& bounds, const BatchObjective& objective,
                          const MinimizeOptions& options) const;

  // The smallest budget the method works with in `dimension` dimensions (Minimize() refuses less).
  virtual std::size_t MinimumBudget(std::size_t dimension) const = 0;

 protected:
  // The objective as a method sees it.
  class Evaluator {
   public:
    Evaluator(const BoxBounds& bounds, const BatchObjective& objective, std::size_t budget);

    // Evaluates `points` (at most remaining() of them, each in the box: a method's bug otherwise,
    // std::logic_error) and records them under `iteration`.
    std::vector<double> Evaluate(const std::vector<std::vector<double>>& points,
                                 std::size_t iteration);
    double Evaluate(std::span<const double> point, std::size_t iteration);

    std::size_t remaining() const { return budget_ - history_.size(); }
    std::size_t evaluations() const { return history_.size(); }
    bool empty() const { return history_.empty(); }
    const std::vector<double>& x_best() const { return history_[best_].x; }
    double f_best() const { return history_[best_].value; }

    std::vector<Evaluation> TakeHistory() { return std::move(history_); }
    std::size_t best_index() const { return best_; }

   private:
    const BoxBounds& bounds_;
    const BatchObjective& objective_;
    std::size_t budget_;
    std::vector<Evaluation> history_;
    std::size_t best_ = 0;
  };

 private:
  // Runs the search; `start` is the validated start point. Returns the stop reason.
  virtual std::string DoMinimize(const BoxBounds& bounds, const MinimizeOptions& options,
                                 const std::vector<double>& start, Evaluator& evaluator) const = 0;
};

// x with each coordinate clamped into [lower_i, upper_i].
std::vector<double> ClampToBox(const BoxBounds& bounds, std::span<const double> x);

}  // namespace rotorlab
