#include "rotorlab/experiment/tuning.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <map>
#include <utility>

#include "rotorlab/experiment/summary.h"
#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab {

namespace {

constexpr std::array<std::string_view, 8> kStatisticNames = {"mean", "median", "sd",    "min",
                                                             "max",  "cvar",   "worst", "best"};

constexpr std::array<std::string_view, 9> kKeyMetrics = {
    "ise_pos",          "iae_pos",         "rmse_pos_m",           "max_error_m",  "chattering_pct",
    "control_energy_J", "settling_time_s", "steady_state_error_m", "overshoot_pct"};

bool NeedsDirection(SeedStatistic s) {
  return s == SeedStatistic::kCvar90 || s == SeedStatistic::kWorst || s == SeedStatistic::kBest;
}

std::string JoinViews(std::span<const std::string_view> names) {
  return fmt::format("{}", fmt::join(names, ", "));
}

// The metric a name in an expression means: the MetricTable() name itself, or, unambiguously, a
// name without its unit suffix (`chattering` -> chattering_pct: one more `_part` with no `_`).
// Sets `error` and returns nullopt otherwise.
std::optional<std::string_view> ResolveMetric(std::string_view name, std::string& error) {
  std::vector<std::string_view> suffixed;
  for (const MetricInfo& info : MetricTable()) {
    if (info.name == name) return info.name;
    if (info.name.size() > name.size() + 1 && info.name.starts_with(name) &&
        info.name[name.size()] == '_' &&
        info.name.substr(name.size() + 1).find('_') == std::string_view::npos) {
      suffixed.push_back(info.name);
    }
  }
  if (suffixed.size() == 1) return suffixed.front();
  if (suffixed.size() > 1) {
    error = fmt::format("metric '{}' is ambiguous: {}", name, JoinViews(suffixed));
    return std::nullopt;
  }
  // Suggest the metrics that share the first word ("ise_poss" -> ise_x, ise_y, ...).
  const std::string_view word = name.substr(0, name.find('_'));
  std::vector<std::string_view> similar;
  for (const MetricInfo& info : MetricTable()) {
    if (!word.empty() && info.name.substr(0, info.name.find('_')) == word) {
      similar.push_back(info.name);
    }
  }
  error = similar.empty()
              ? fmt::format("unknown metric '{}' (the metrics are listed in docs/metrics.md)", name)
              : fmt::format("unknown metric '{}'; similar metrics: {} (all: docs/metrics.md)", name,
                            JoinViews(similar));
  return std::nullopt;
}

// Shortest round-trip form, as in metrics.csv.
std::string RoundTrip(double v) {
  return fmt::format("{}", v);
}

}  // namespace

std::span<const std::string_view> SeedStatisticNames() {
  return kStatisticNames;
}

std::string ObjectiveTerm::Label() const {
  return fmt::format("{}({})", kStatisticNames[static_cast<std::size_t>(statistic)], metric);
}

ObjectiveError::ObjectiveError(std::size_t column, std::string reason)
    : std::invalid_argument(fmt::format("column {}: {}", column, reason)),
      column_(column),
      reason_(std::move(reason)) {}

// ---- the parser: recursive descent over
//   expr    := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := ('+' | '-') unary | primary
//   primary := NUMBER | NAME '(' NAME ')' | NAME | '(' expr ')'
class ObjectiveParser {
 public:
  explicit ObjectiveParser(std::string_view text) : text_(text) {}

  Objective Parse() {
    out_.text_ = std::string(text_);
    SkipSpace();
    if (pos_ == text_.size()) throw ObjectiveError(1, "empty objective");
    out_.root_ = Expr();
    SkipSpace();
    if (pos_ != text_.size()) {
      Fail(pos_, fmt::format("unexpected '{}' after a complete expression", Rest()));
    }
    return std::move(out_);
  }

 private:
  using Node = Objective::Node;
  using Kind = Objective::Node::Kind;

  [[noreturn]] void Fail(std::size_t pos, std::string reason) const {
    throw ObjectiveError(pos + 1, std::move(reason));
  }

  void SkipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }

  // What is at pos_, for messages: one token's worth.
  std::string Rest() const {
    if (pos_ >= text_.size()) return "end of expression";
    std::size_t end = pos_ + 1;
    if (IsNameChar(text_[pos_])) {
      while (end < text_.size() && IsNameChar(text_[end])) ++end;
    }
    return std::string(text_.substr(pos_, end - pos_));
  }

  static bool IsNameStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  }
  static bool IsNameChar(char c) { return IsNameStart(c) || (c >= '0' && c <= '9'); }
  static bool IsDigit(char c) { return c >= '0' && c <= '9'; }

  bool Accept(char c) {
    SkipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  std::size_t Add(Node node) {
    out_.nodes_.push_back(node);
    return out_.nodes_.size() - 1;
  }

  std::size_t Binary(Kind kind, std::size_t lhs, std::size_t rhs) {
    Node n;
    n.kind = kind;
    n.lhs = lhs;
    n.rhs = rhs;
    return Add(n);
  }

  std::size_t Expr() {
    std::size_t lhs = Product();
    for (;;) {
      if (Accept('+')) {
        lhs = Binary(Kind::kAdd, lhs, Product());
      } else if (Accept('-')) {
        lhs = Binary(Kind::kSubtract, lhs, Product());
      } else {
        return lhs;
      }
    }
  }

  std::size_t Product() {
    std::size_t lhs = Unary();
    for (;;) {
      if (Accept('*')) {
        lhs = Binary(Kind::kMultiply, lhs, Unary());
      } else if (Accept('/')) {
        lhs = Binary(Kind::kDivide, lhs, Unary());
      } else {
        return lhs;
      }
    }
  }

  std::size_t Unary() {
    if (Accept('+')) return Unary();
    if (Accept('-')) {
      Node n;
      n.kind = Kind::kNegate;
      n.lhs = Unary();
      return Add(n);
    }
    return Primary();
  }

  std::size_t Primary() {
    SkipSpace();
    if (pos_ >= text_.size()) {
      Fail(pos_, "unexpected end of expression; expected a number, a metric or a function");
    }
    const char c = text_[pos_];
    if (c == '(') {
      const std::size_t open = pos_;
      ++pos_;
      const std::size_t inner = Expr();
      if (!Accept(')')) {
        SkipSpace();
        Fail(pos_,
             fmt::format("expected ')' to close the '(' at column {}, got '{}'", open + 1, Rest()));
      }
      return inner;
    }
    if (IsDigit(c) || c == '.') return Number();
    if (IsNameStart(c)) return NameOrCall();
    Fail(pos_, fmt::format("expected a number, a metric or a function, got '{}'", Rest()));
  }

  std::size_t Number() {
    const std::size_t start = pos_;
    std::size_t end = pos_;
    while (end < text_.size() && IsDigit(text_[end])) ++end;
    if (end < text_.size() && text_[end] == '.') {
      ++end;
      while (end < text_.size() && IsDigit(text_[end])) ++end;
    }
    if (end < text_.size() && (text_[end] == 'e' || text_[end] == 'E')) {
      std::size_t exp = end + 1;
      if (exp < text_.size() && (text_[exp] == '+' || text_[exp] == '-')) ++exp;
      if (exp < text_.size() && IsDigit(text_[exp])) {
        end = exp;
        while (end < text_.size() && IsDigit(text_[end])) ++end;
      }
    }
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text_.data() + start, text_.data() + end, value);
    if (ec != std::errc{} || ptr != text_.data() + end || !std::isfinite(value)) {
      Fail(start, fmt::format("'{}' is not a finite number", text_.substr(start, end - start)));
    }
    if (end < text_.size() && IsNameChar(text_[end])) {
      Fail(end, fmt::format("unexpected '{}' after the number {}", text_[end],
                            text_.substr(start, end - start)));
    }
    pos_ = end;
    Node n;
    n.kind = Kind::kNumber;
    n.number = value;
    return Add(n);
  }

  std::string_view Name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && IsNameChar(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  std::size_t NameOrCall() {
    const std::size_t name_pos = pos_;
    const std::string_view name = Name();
    SkipSpace();
    const bool call = pos_ < text_.size() && text_[pos_] == '(';
    const auto function = std::find(kStatisticNames.begin(), kStatisticNames.end(), name);
    if (!call) {
      if (function != kStatisticNames.end()) {
        Fail(name_pos, fmt::format("'{}' is a function: write {}(METRIC)", name, name));
      }
      return TermNode(SeedStatistic::kMean, name, name_pos);
    }
    if (function == kStatisticNames.end()) {
      Fail(name_pos, fmt::format("unknown function '{}'; valid functions: {}", name,
                                 JoinViews(kStatisticNames)));
    }
    ++pos_;  // '('
    SkipSpace();
    const std::size_t metric_pos = pos_;
    if (pos_ >= text_.size() || !IsNameStart(text_[pos_])) {
      Fail(pos_, fmt::format("expected a metric name in {}(...), got '{}'", name, Rest()));
    }
    const std::string_view metric = Name();
    const auto statistic =
        static_cast<SeedStatistic>(std::distance(kStatisticNames.begin(), function));
    const std::size_t node = TermNode(statistic, metric, metric_pos);
    if (!Accept(')')) {
      SkipSpace();
      Fail(pos_, fmt::format("expected ')' after the metric of {}(...), got '{}'", name, Rest()));
    }
    return node;
  }

  std::size_t TermNode(SeedStatistic statistic, std::string_view name, std::size_t pos) {
    std::string error;
    const std::optional<std::string_view> metric = ResolveMetric(name, error);
    if (!metric) Fail(pos, error);
    if (NeedsDirection(statistic) && !MetricBetter(*metric)) {
      Fail(pos, fmt::format("'{}' is neither better low nor high, so {}() is undefined for it; "
                            "use min or max",
                            *metric, kStatisticNames[static_cast<std::size_t>(statistic)]));
    }
    const ObjectiveTerm term{statistic, *metric};
    auto it = std::find(out_.terms_.begin(), out_.terms_.end(), term);
    if (it == out_.terms_.end()) it = out_.terms_.insert(out_.terms_.end(), term);
    Node n;
    n.kind = Kind::kTerm;
    n.term = static_cast<std::size_t>(std::distance(out_.terms_.begin(), it));
    return Add(n);
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  Objective out_;
};

Objective Objective::Parse(std::string_view text) {
  return ObjectiveParser(text).Parse();
}

double Objective::Evaluate(std::span<const double> term_values) const {
  if (term_values.size() != terms_.size()) {
    throw std::invalid_argument(fmt::format("Objective::Evaluate: {} values for {} terms",
                                            term_values.size(), terms_.size()));
  }
  return EvaluateNode(root_, term_values);
}

double Objective::EvaluateNode(std::size_t index, std::span<const double> v) const {
  const Node& n = nodes_[index];
  switch (n.kind) {
    case Node::Kind::kNumber:
      return n.number;
    case Node::Kind::kTerm:
      return v[n.term];
    case Node::Kind::kNegate:
      return -EvaluateNode(n.lhs, v);
    case Node::Kind::kAdd:
      return EvaluateNode(n.lhs, v) + EvaluateNode(n.rhs, v);
    case Node::Kind::kSubtract:
      return EvaluateNode(n.lhs, v) - EvaluateNode(n.rhs, v);
    case Node::Kind::kMultiply:
      return EvaluateNode(n.lhs, v) * EvaluateNode(n.rhs, v);
    case Node::Kind::kDivide:
      return EvaluateNode(n.lhs, v) / EvaluateNode(n.rhs, v);
  }
  return 0.0;  // unreachable: every kind is handled
}

double ComputeStatistic(SeedStatistic statistic, std::string_view metric,
                        std::span<const double> values) {
  const Better better = MetricBetter(metric).value_or(Better::kLower);
  const std::optional<SampleStats> s = Summarize(values, better);
  if (!s) throw std::invalid_argument("ComputeStatistic: no values");
  switch (statistic) {
    case SeedStatistic::kMean:
      return s->mean;
    case SeedStatistic::kMedian:
      return s->median;
    case SeedStatistic::kSd:
      return s->sd;
    case SeedStatistic::kMin:
      return s->min;
    case SeedStatistic::kMax:
      return s->max;
    case SeedStatistic::kCvar90:
      return s->cvar90;
    case SeedStatistic::kWorst:
      return s->worst;
    case SeedStatistic::kBest:
      return better == Better::kLower ? s->min : s->max;
  }
  return s->mean;  // unreachable
}

// ---- tuned parameters ----

TuningParam ParseTuningParam(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw std::invalid_argument(
        fmt::format("'{}': expected dotted.key=lo:hi (e.g. controller.x.lambda=0.2:4)", text));
  }
  TuningParam p;
  p.key = std::string(text.substr(0, eq));
  if (p.key.find_first_of(" \t,:") != std::string::npos) {
    throw std::invalid_argument(
        fmt::format("'{}': the key '{}' may not hold spaces, ',' or ':'", text, p.key));
  }
  const std::string_view range = text.substr(eq + 1);
  const std::size_t colon = range.find(':');
  if (colon == std::string_view::npos) {
    throw std::invalid_argument(
        fmt::format("'{}': expected a range lo:hi after '=', got '{}'", text, range));
  }
  auto number = [&](std::string_view part, const char* which) {
    double v = 0.0;
    std::string_view digits = part;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (digits.empty() || ec != std::errc{} || ptr != digits.data() + digits.size() ||
        !std::isfinite(v)) {
      throw std::invalid_argument(
          fmt::format("'{}': the {} bound '{}' is not a finite number", text, which, part));
    }
    return v;
  };
  p.lower = number(range.substr(0, colon), "lower");
  p.upper = number(range.substr(colon + 1), "upper");
  if (!(p.lower < p.upper)) {
    throw std::invalid_argument(fmt::format(
        "'{}': the lower bound {} must be below the upper bound {}", text, p.lower, p.upper));
  }
  return p;
}

BoxBounds TuningBounds(std::span<const TuningParam> params) {
  BoxBounds b;
  for (const TuningParam& p : params) {
    b.lower.push_back(p.lower);
    b.upper.push_back(p.upper);
  }
  return b;
}

std::vector<std::string> CandidateOverrides(std::span<const TuningParam> params,
                                            std::span<const double> x) {
  if (x.size() != params.size()) {
    throw std::invalid_argument(
        fmt::format("CandidateOverrides: {} values for {} params", x.size(), params.size()));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < params.size(); ++i) {
    out.push_back(fmt::format("{}={}", params[i].key, RoundTrip(x[i])));
  }
  return out;
}

// ---- scoring ----

CandidateScore ScoreRuns(const Objective& objective, std::span<const RunRecord> records) {
  CandidateScore score;
  score.runs = records.size();
  if (records.empty()) {
    score.failed = true;
    score.failure = "no_runs";
    score.objective = 2.0 * kFailurePenalty;
    return score;
  }
  const auto terms = objective.terms();
  std::size_t failed_runs = 0;
  std::string_view first_undefined;
  std::vector<std::vector<double>> samples(terms.size());
  for (const RunRecord& r : records) {
    if (r.diverged()) {
      ++score.diverged;
      ++failed_runs;
      continue;
    }
    bool complete = true;
    for (std::size_t t = 0; t < terms.size(); ++t) {
      const std::optional<double> v = FindMetric(r.metrics, terms[t].metric);
      if (!v) {
        complete = false;
        if (first_undefined.empty()) first_undefined = terms[t].metric;
      } else {
        samples[t].push_back(*v);
      }
    }
    failed_runs += complete ? 0 : 1;
  }
  if (failed_runs > 0) {
    score.failed = true;
    score.failure = score.diverged > 0 ? "diverged" : fmt::format("undefined:{}", first_undefined);
    score.objective = kFailurePenalty * (1.0 + static_cast<double>(failed_runs) /
                                                   static_cast<double>(records.size()));
    return score;
  }
  for (std::size_t t = 0; t < terms.size(); ++t) {
    score.terms.push_back(ComputeStatistic(terms[t].statistic, terms[t].metric, samples[t]));
  }
  const double value = objective.Evaluate(score.terms);
  if (!std::isfinite(value)) {
    score.failed = true;
    score.failure = "not_finite";
    score.objective = 2.0 * kFailurePenalty;
    return score;
  }
  score.objective = value;
  return score;
}

CandidateScore RejectedScore() {
  CandidateScore score;
  score.failed = true;
  score.failure = "rejected";
  score.runs = 0;
  score.objective = 2.0 * kFailurePenalty;
  return score;
}

// ---- evaluating candidates ----

std::vector<CandidateRuns> RunCandidates(const TuningSetup& setup,
                                         const std::vector<std::vector<std::string>>& candidates,
                                         std::span<const std::uint64_t> seeds) {
  std::vector<CandidateRuns> out(candidates.size());
  ExperimentPlan plan;
  plan.name = "tune";
  plan.seeds.assign(seeds.begin(), seeds.end());
  std::vector<std::size_t> owner;  // candidate of each run
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    out[c].overrides = candidates[c];
    ResolvedCandidate resolved = setup.resolve(candidates[c]);
    if (!resolved.rejected.empty()) {
      out[c].rejected = std::move(resolved.rejected);
      continue;
    }
    if (resolved.scenarios.size() != setup.scenarios.size()) {
      throw std::logic_error(fmt::format("tuning: the resolver gave {} scenarios for {} labels",
                                         resolved.scenarios.size(), setup.scenarios.size()));
    }
    for (std::size_t s = 0; s < setup.scenarios.size(); ++s) {
      for (const std::uint64_t seed : seeds) {
        AddRun(plan, setup.scenarios[s], setup.controller, resolved.scenarios[s], seed);
        owner.push_back(c);
      }
    }
  }
  RunnerOptions options;
  options.jobs = setup.jobs;
  options.stop = setup.stop;
  std::vector<RunRecord> records = RunPlan(plan, options, {}, nullptr);
  if (records.size() != plan.runs.size()) throw TuningInterrupted();
  for (RunRecord& r : records) out[owner[r.index]].records.push_back(std::move(r));
  return out;
}

namespace {

CandidateScore Score(const Objective& objective, const CandidateRuns& runs) {
  return runs.rejected.empty() ? ScoreRuns(objective, runs.records) : RejectedScore();
}

}  // namespace

// ---- the search ----

TuningResult Tune(const TuningSetup& setup, const Objective& objective,
                  std::span<const TuningParam> params, std::span<const std::uint64_t> seeds,
                  const BoxMinimizer& minimizer, const MinimizeOptions& options,
                  const TuningProgress& progress) {
  std::vector<TuningEvaluation> history;
  const BatchObjective f = [&](const std::vector<std::vector<double>>& points,
                               std::size_t iteration) {
    std::vector<std::vector<std::string>> candidates;
    for (const auto& x : points) candidates.push_back(CandidateOverrides(params, x));
    const std::vector<CandidateRuns> runs = RunCandidates(setup, candidates, seeds);
    std::vector<double> values;
    for (std::size_t i = 0; i < points.size(); ++i) {
      TuningEvaluation e;
      e.index = history.size();
      e.iteration = iteration;
      e.x = points[i];
      e.score = Score(objective, runs[i]);
      e.best_so_far = history.empty() ? e.score.objective
                                      : std::min(e.score.objective, history.back().best_so_far);
      values.push_back(e.score.objective);
      history.push_back(std::move(e));
    }
    if (progress) progress(history);
    return values;
  };

  TuningResult result;
  result.search = minimizer.Minimize(TuningBounds(params), f, options);
  // The minimizer's best is the first evaluation of the smallest value, as is history's.
  std::size_t best = 0;
  for (std::size_t i = 1; i < history.size(); ++i) {
    if (history[i].score.objective < history[best].score.objective) best = i;
  }
  result.best_overrides = CandidateOverrides(params, history[best].x);
  result.best = history[best].score;
  result.history = std::move(history);
  return result;
}

// ---- held-out comparison ----

HoldoutComparison CompareOnHoldout(const TuningSetup& setup, const Objective& objective,
                                   const std::vector<std::string>& tuned_overrides,
                                   std::span<const std::uint64_t> holdout_seeds) {
  HoldoutComparison c;
  c.seeds.assign(holdout_seeds.begin(), holdout_seeds.end());
  std::vector<CandidateRuns> runs = RunCandidates(setup, {{}, tuned_overrides}, holdout_seeds);
  auto side = [&](CandidateRuns r) {
    HoldoutSide s;
    s.score = Score(objective, r);
    for (const std::uint64_t seed : holdout_seeds) {
      std::vector<RunRecord> of_seed;
      for (const RunRecord& rec : r.records) {
        if (rec.seed == seed) of_seed.push_back(rec);
      }
      const CandidateScore one = ScoreRuns(objective, of_seed);
      s.seed_objective.push_back(one.failed ? std::nullopt : std::optional(one.objective));
    }
    s.runs = std::move(r);
    return s;
  };
  c.before = side(std::move(runs[0]));
  c.after = side(std::move(runs[1]));
  return c;
}

std::span<const std::string_view> HoldoutKeyMetrics() {
  return kKeyMetrics;
}

// ---- the holdout table ----

namespace {

// Mean of a metric over the runs that did not diverge; nullopt when undefined in any of them.
std::optional<double> MeanMetric(const CandidateRuns& runs, std::string_view metric) {
  std::vector<double> values;
  for (const RunRecord& r : runs.records) {
    if (r.diverged()) continue;
    const std::optional<double> v = FindMetric(r.metrics, metric);
    if (!v) return std::nullopt;
    values.push_back(*v);
  }
  if (values.empty()) return std::nullopt;
  return Summarize(values)->mean;
}

}  // namespace

std::optional<double> ChangePct(std::optional<double> before, std::optional<double> after) {
  if (!before || !after || *before == 0.0) return std::nullopt;
  return 100.0 * (*after - *before) / std::abs(*before);
}

std::vector<HoldoutRow> HoldoutRows(const Objective& objective, const HoldoutComparison& c) {
  std::vector<HoldoutRow> rows;
  const CandidateScore& b = c.before.score;
  const CandidateScore& a = c.after.score;
  rows.push_back({"objective", b.objective, a.objective});
  rows.push_back({"failed", b.failed ? 1.0 : 0.0, a.failed ? 1.0 : 0.0});
  rows.push_back(
      {"diverged_runs", static_cast<double>(b.diverged), static_cast<double>(a.diverged)});
  const auto terms = objective.terms();
  for (std::size_t t = 0; t < terms.size(); ++t) {
    rows.push_back({terms[t].Label(), b.failed ? std::nullopt : std::optional(b.terms[t]),
                    a.failed ? std::nullopt : std::optional(a.terms[t])});
  }
  for (const std::string_view m : kKeyMetrics) {
    const ObjectiveTerm mean{SeedStatistic::kMean, m};
    if (std::find(terms.begin(), terms.end(), mean) != terms.end()) continue;
    rows.push_back({mean.Label(), MeanMetric(c.before.runs, m), MeanMetric(c.after.runs, m)});
  }
  for (std::size_t i = 0; i < c.seeds.size(); ++i) {
    rows.push_back({fmt::format("objective[seed={}]", c.seeds[i]), c.before.seed_objective[i],
                    c.after.seed_objective[i]});
  }
  return rows;
}

}  // namespace rotorlab
