#pragma once
// Gain tuning over seeded batches (issue 7, spec §19 Q6; docs/tuning.md): the objective
// expression, the tuned parameters, scoring a candidate's runs, evaluating batches of candidates
// on the runner's thread pool, the search itself and the before/after comparison on held-out
// seeds. No file I/O: the CLI (apps/rotorlab/cmd_tune.cc) reads the experiment, turns a candidate's
// overrides into scenarios (the config layer's job, handed in as a CandidateResolver) and writes
// the files from the strings formatted here.
//
// Objective. A weighted sum (any arithmetic: numbers, + − * /, parentheses) of statistics across
// the candidate's runs, each `FUNCTION(METRIC)` with METRIC a MetricTable() name:
//   mean, median, sd, min, max   the sample statistics of statistics.h
//   cvar                         CVaR(0.9): the mean of the worst ceil(0.1 n) values
//   worst, best                  the worst / best value (which way is better: MetricBetter)
// A bare METRIC means mean(METRIC); a metric may be written without its unit suffix when that is
// unambiguous (`chattering` for chattering_pct, `settling_time` for settling_time_s). The sample of
// a statistic is every run of the candidate: each scenario of the tuned controller × each seed.
//
// Failure. A candidate fails when its overrides are refused, a run diverges, a metric the
// objective reads is undefined in a run, or the expression is not finite (a division by zero).
// A failed candidate scores kFailurePenalty × (1 + the fraction of its runs that failed): large
// and finite, so every optimiser keeps working, and fewer failed runs rank better.
//
// Determinism. A batch's runs are one ExperimentPlan (candidate-major, then scenario, then seed)
// run by RunPlan, whose records do not depend on the number of threads; so the scores, and with a
// seeded optimiser the whole search, are the same on 1 thread or N.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/experiment/runner.h"
#include "rotorlab/experiment/statistics.h"
#include "rotorlab/optim/box_minimizer.h"
#include "rotorlab/sim/scenario.h"

namespace rotorlab {

// ---- the objective ----

enum class SeedStatistic { kMean, kMedian, kSd, kMin, kMax, kCvar90, kWorst, kBest };

// The function names of the expression, in SeedStatistic order.
std::span<const std::string_view> SeedStatisticNames();

struct ObjectiveTerm {
  SeedStatistic statistic = SeedStatistic::kMean;
  std::string_view metric;  // a MetricTable() name

  std::string Label() const;  // "mean(ise_pos)"
  bool operator==(const ObjectiveTerm&) const = default;
};

// A problem in an objective expression; column() is 1-based, where the problem starts.
class ObjectiveError : public std::invalid_argument {
 public:
  ObjectiveError(std::size_t column, std::string reason);
  std::size_t column() const { return column_; }
  const std::string& reason() const { return reason_; }

 private:
  std::size_t column_;
  std::string reason_;
};

class Objective {
 public:
  // Parses an expression; throws ObjectiveError (an unknown metric or function, a syntax error).
  static Objective Parse(std::string_view text);

  const std::string& text() const { return text_; }
  // The distinct terms, in order of first appearance.
  std::span<const ObjectiveTerm> terms() const { return terms_; }
  // The expression with term_values[i] for terms()[i]; may be non-finite (x/0).
  double Evaluate(std::span<const double> term_values) const;

 private:
  struct Node {
    enum class Kind { kNumber, kTerm, kNegate, kAdd, kSubtract, kMultiply, kDivide };
    Kind kind = Kind::kNumber;
    double number = 0.0;   // kNumber
    std::size_t term = 0;  // kTerm: index into terms_
    std::size_t lhs = 0;   // operand (kNegate) or left operand
    std::size_t rhs = 0;   // right operand
  };
  friend class ObjectiveParser;
  double EvaluateNode(std::size_t node, std::span<const double> term_values) const;

  std::string text_;
  std::vector<ObjectiveTerm> terms_;
  std::vector<Node> nodes_;
  std::size_t root_ = 0;
};

// The statistic over one metric's values (finite, at least one).
double ComputeStatistic(SeedStatistic statistic, std::string_view metric,
                        std::span<const double> values);

// ---- tuned parameters ----

struct TuningParam {
  std::string key;  // a scenario key, dotted (`controller.x.lambda`, `disturbances[0].start_s`)
  double lower = 0.0;
  double upper = 0.0;
};

// "dotted.key=lo:hi" (lo < hi, both finite). Throws std::invalid_argument with a one-line reason.
TuningParam ParseTuningParam(std::string_view text);

// The box of the params, in their order.
BoxBounds TuningBounds(std::span<const TuningParam> params);

// "key=value" for each param, the value in shortest round-trip form.
std::vector<std::string> CandidateOverrides(std::span<const TuningParam> params,
                                            std::span<const double> x);

// ---- scoring ----

inline constexpr double kFailurePenalty = 1e9;

// The largest budget (`--budget`, a tuning block's `budget`; docs/tuning.md): every evaluation's
// history is kept in memory, so a typo of a budget must not reserve it.
inline constexpr std::size_t kMaxTuningBudget = 1000000;

struct CandidateScore {
  double objective = 0.0;  // finite: the expression's value, or the failure penalty
  bool failed = false;
  std::string failure;  // short, no commas: "diverged", "undefined:settling_time_s", ...
  std::size_t runs = 0;
  std::size_t diverged = 0;
  std::vector<double> terms;  // per Objective::terms(); empty when failed
};

// Scores a candidate from its runs (any order).
CandidateScore ScoreRuns(const Objective& objective, std::span<const RunRecord> records);

// The score of a candidate whose overrides were refused (no runs): 2 × kFailurePenalty.
CandidateScore RejectedScore();

// ---- evaluating candidates ----

// One candidate's scenarios: for each scenario label of the tuned controller, in the order of
// TuningSetup::scenarios, the scenario with the experiment's overrides and then `overrides`
// applied; or, when the scenario reader refuses the overrides, the reason. Called from the
// evaluating thread only.
struct ResolvedCandidate {
  std::vector<ScenarioParams> scenarios;
  std::string rejected;
};
using CandidateResolver =
    std::function<ResolvedCandidate(const std::vector<std::string>& overrides)>;

struct TuningSetup {
  std::string controller;              // the tuned controller label (records carry it)
  std::vector<std::string> scenarios;  // its scenario labels
  CandidateResolver resolve;
  int jobs = 0;                             // RunnerOptions::jobs
  const std::atomic<bool>* stop = nullptr;  // RunnerOptions::stop
};

// Thrown when `stop` ended a batch before all its runs finished.
class TuningInterrupted : public std::runtime_error {
 public:
  TuningInterrupted() : std::runtime_error("interrupted") {}
};

struct CandidateRuns {
  std::vector<std::string> overrides;
  std::vector<RunRecord> records;  // scenario-major, then seed; empty when rejected
  std::string rejected;
};

// Runs every candidate (a list of overrides) on every scenario × seed, all runs of the batch on
// one thread pool. Throws TuningInterrupted (see above); a run's exception propagates.
std::vector<CandidateRuns> RunCandidates(const TuningSetup& setup,
                                         const std::vector<std::vector<std::string>>& candidates,
                                         std::span<const std::uint64_t> seeds);

// ---- the search ----

struct TuningEvaluation {
  std::size_t index = 0;      // 0-based evaluation order (as MinimizeResult::history)
  std::size_t iteration = 0;  // the optimiser's generation / iteration
  std::vector<double> x;
  CandidateScore score;
  double best_so_far = 0.0;
};

struct TuningResult {
  MinimizeResult search;
  std::vector<TuningEvaluation> history;  // one per evaluation, aligned with search.history
  std::vector<std::string> best_overrides;
  CandidateScore best;
};

// Called after each batch with the history so far (e.g. to rewrite history.csv).
using TuningProgress = std::function<void(const std::vector<TuningEvaluation>& history)>;

// Minimises the objective over the params' box on the tuning seeds with `minimizer`. Throws
// TuningInterrupted when `stop` was set (the progress callback has seen every finished batch).
TuningResult Tune(const TuningSetup& setup, const Objective& objective,
                  std::span<const TuningParam> params, std::span<const std::uint64_t> seeds,
                  const BoxMinimizer& minimizer, const MinimizeOptions& options,
                  const TuningProgress& progress = {});

// ---- held-out comparison ----

struct HoldoutSide {
  CandidateRuns runs;
  CandidateScore score;
  // The objective on each held-out seed's runs alone; nullopt where they failed.
  std::vector<std::optional<double>> seed_objective;
};

struct HoldoutComparison {
  std::vector<std::uint64_t> seeds;
  HoldoutSide before;  // the controller as the experiment defines it
  HoldoutSide after;   // with the tuned overrides
};

// Runs before and after on the held-out seeds (one batch) and scores both.
HoldoutComparison CompareOnHoldout(const TuningSetup& setup, const Objective& objective,
                                   const std::vector<std::string>& tuned_overrides,
                                   std::span<const std::uint64_t> holdout_seeds);

// The metrics holdout.csv reports besides the objective's own terms: means over the runs.
std::span<const std::string_view> HoldoutKeyMetrics();

// ---- the holdout table (io/tuning_writer.h formats it) ----

// One quantity of holdout.csv / holdout.md: objective, failed, diverged_runs, each term of the
// objective, mean(M) of each HoldoutKeyMetrics() metric not already a term, then
// objective[seed=N] per held-out seed. nullopt: undefined (a failed side, a metric undefined in a
// run).
struct HoldoutRow {
  std::string quantity;
  std::optional<double> before;
  std::optional<double> after;
};
std::vector<HoldoutRow> HoldoutRows(const Objective& objective, const HoldoutComparison& c);

// 100 (after - before) / |before|; nullopt when either is undefined or before is 0.
std::optional<double> ChangePct(std::optional<double> before, std::optional<double> after);

}  // namespace rotorlab
