#include "rotorlab/io/experiment_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>

#include "rotorlab/dynamics/plant.h"
#include "rotorlab/metrics/run_metrics.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::io {
namespace {

using nlohmann::json;

// ------------------------------------------------------------------ record access

// Records follow table order (runner.h), so the direct index is the common case; the name search
// only guards against a record built otherwise. A missing entry is a bug upstream: writing it as
// "undefined" would hide it in the data.
std::optional<double> RecordValue(const RunRecord& record, std::size_t row) {
  const std::string_view name = MetricTable()[row].name;
  if (row < record.metrics.size() && record.metrics[row].name == name) {
    return record.metrics[row].value;
  }
  for (const NamedMetric& m : record.metrics) {
    if (m.name == name) return m.value;
  }
  throw std::invalid_argument(
      fmt::format("run record {} has no value for metric '{}'", record.index, name));
}

// ------------------------------------------------------------------ summary access

const GroupSummary* LookupGroup(const ExperimentSummary& summary, std::string_view scenario,
                                std::string_view controller) {
  for (const GroupSummary& g : summary.groups) {
    if (g.scenario == scenario && g.controller == controller) return &g;
  }
  return nullptr;
}

// Summaries list MetricTable() in order (summary.h); the search keeps a hand-built or partial
// summary usable.
const MetricSummary* LookupMetric(const GroupSummary& group, std::size_t row) {
  const std::string_view name = MetricTable()[row].name;
  if (row < group.metrics.size() && group.metrics[row].metric == name) return &group.metrics[row];
  for (const MetricSummary& m : group.metrics) {
    if (m.metric == name) return &m;
  }
  return nullptr;
}

const MetricSummary* LookupMetric(const GroupSummary& group, std::string_view name) {
  const std::span<const MetricInfo> table = MetricTable();
  for (std::size_t row = 0; row < table.size(); ++row) {
    if (table[row].name == name) return LookupMetric(group, row);
  }
  return nullptr;
}

// ------------------------------------------------------------------ JSON reading

[[noreturn]] void Fail(std::string_view what) {
  throw std::runtime_error(fmt::format("run result: {}", what));
}

const json& Field(const json& object, std::string_view key, std::string_view path = {}) {
  const auto it = object.find(key);
  if (it == object.end()) Fail(fmt::format("missing field '{}{}'", path, key));
  return *it;
}

std::string GetString(const json& object, std::string_view key) {
  const json& value = Field(object, key);
  if (!value.is_string()) Fail(fmt::format("field '{}' must be a string", key));
  return value.get<std::string>();
}

// Any JSON number: a double written as "3.0" parses back as a float, but a hand-edited "3" must
// not be rejected for being an integer. Non-finite values cannot come from a JSON text; a json
// value built in memory could carry one.
double GetDouble(const json& object, std::string_view key, std::string_view path = {}) {
  const json& value = Field(object, key, path);
  if (!value.is_number()) Fail(fmt::format("field '{}{}' must be a number", path, key));
  const double d = value.get<double>();
  if (!std::isfinite(d)) Fail(fmt::format("field '{}{}' must be finite", path, key));
  return d;
}

std::uint64_t GetUnsigned(const json& object, std::string_view key, std::string_view path = {}) {
  const json& value = Field(object, key, path);
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0) {
    return static_cast<std::uint64_t>(value.get<std::int64_t>());
  }
  Fail(fmt::format("field '{}{}' must be a non-negative integer", path, key));
}

SimExit ParseExit(const std::string& name) {
  for (const SimExit e : {SimExit::kRunning, SimExit::kCompleted, SimExit::kDiverged}) {
    if (name == SimExitName(e)) return e;
  }
  Fail(fmt::format("unknown exit_status '{}'", name));
}

DivergenceReason ParseReason(const std::string& name) {
  for (const DivergenceReason r : {DivergenceReason::kNone, DivergenceReason::kNonFinite,
                                   DivergenceReason::kTilt, DivergenceReason::kPosition}) {
    if (name == DivergenceReasonName(r)) return r;
  }
  Fail(fmt::format("unknown divergence_reason '{}'", name));
}

// ------------------------------------------------------------------ JSON writing

json OptionalNumber(const std::optional<double>& value) {
  return value ? json(*value) : json(nullptr);
}

json Interval(const std::optional<double>& low, const std::optional<double>& high) {
  if (!low || !high) return nullptr;
  return json::array({*low, *high});
}

json MetricJson(const MetricInfo& info, const MetricSummary* ms) {
  json out = json::object();
  out["unit"] = std::string(info.unit);
  const std::optional<Better> better = MetricBetter(info.name);
  out["better"] = !better ? json(nullptr) : json(*better == Better::kLower ? "lower" : "higher");
  const std::optional<SampleStats>& stats = ms != nullptr ? ms->stats : std::nullopt;
  out["n"] = stats ? stats->n : 0;
  for (const char* key : {"mean", "sd", "median", "min", "max", "worst", "cvar90"}) {
    out[key] = nullptr;
  }
  out["ci95"] = nullptr;
  if (stats) {
    out["mean"] = stats->mean;
    out["sd"] = stats->sd;
    out["ci95"] = Interval(stats->ci95_low, stats->ci95_high);
    out["median"] = stats->median;
    out["min"] = stats->min;
    out["max"] = stats->max;
    out["worst"] = stats->worst;
    out["cvar90"] = stats->cvar90;
  }
  out["undefined"] = ms != nullptr ? ms->undefined : 0;
  out["vs_baseline"] = nullptr;
  if (ms != nullptr && ms->vs_baseline) {
    const PairedComparison& p = *ms->vs_baseline;
    out["vs_baseline"] = {{"n", p.n},
                          {"mean_diff", p.mean_diff},
                          {"sd_diff", p.sd_diff},
                          {"ci95", Interval(p.ci95_low, p.ci95_high)},
                          {"win_rate", p.win_rate}};
  }
  return out;
}

// ------------------------------------------------------------------ Markdown numbers

// "-0.00" reads as a sign error in a table; a value that rounds to zero is shown unsigned.
std::string DropNegativeZero(std::string s) {
  if (!s.empty() && s[0] == '-' && s.find_first_not_of("0.", 1) == std::string::npos) {
    s.erase(0, 1);
  }
  return s;
}

// Decimal exponent of |x| after rounding to `sig` significant digits (9.996 at 3 digits is 10.0,
// exponent 1), so the number of decimals follows the digits actually shown.
int RoundedExponent(double x, int sig) {
  const std::string e = fmt::format("{:.{}e}", x, sig - 1);
  return std::atoi(e.c_str() + e.find('e') + 1);
}

// `sig` significant digits: fixed notation for magnitudes read at a glance, scientific outside.
std::string Sig(double x, int sig = 3) {
  if (!std::isfinite(x)) return fmt::format("{}", x);
  if (x == 0.0) return "0";
  const int e = RoundedExponent(x, sig);
  if (e < -3 || e >= 6) return fmt::format("{:.{}e}", x, sig - 1);
  return DropNegativeZero(fmt::format("{:.{}f}", x, std::max(0, sig - 1 - e)));
}

// Decimals that show a 95 % half-width with two significant digits; nullopt when that would need
// more than six decimals (the numbers then go in scientific notation).
std::optional<int> CiDecimals(double half_width) {
  if (!(half_width > 0.0) || !std::isfinite(half_width)) return std::nullopt;
  const int decimals = std::max(0, 1 - RoundedExponent(half_width, 2));
  if (decimals > 6) return std::nullopt;
  return decimals;
}

std::string Fixed(double x, int decimals) {
  return DropNegativeZero(fmt::format("{:.{}f}", x, decimals));
}

// mean ± half-width of the 95 % interval, the mean rounded to the half-width's precision; the plain
// mean without an interval (n = 1).
std::string MeanCi(double mean, const std::optional<double>& low,
                   const std::optional<double>& high) {
  if (!low || !high) return Sig(mean);
  const double half_width = 0.5 * (*high - *low);
  const std::optional<int> decimals = CiDecimals(half_width);
  if (!decimals) return fmt::format("{} ± {}", Sig(mean), Sig(half_width, 2));
  return fmt::format("{} ± {}", Fixed(mean, *decimals), Fixed(half_width, *decimals));
}

// A paired difference as "mean" and " [low, high]" (empty without an interval, n = 1), so the
// unit can go between them.
struct DiffText {
  std::string mean;
  std::string interval;
};

DiffText Diff(const PairedComparison& p) {
  if (!p.ci95_low || !p.ci95_high) return {Sig(p.mean_diff), ""};
  const double low = *p.ci95_low;
  const double high = *p.ci95_high;
  const std::optional<int> decimals = CiDecimals(0.5 * (high - low));
  if (!decimals) return {Sig(p.mean_diff), fmt::format(" [{}, {}]", Sig(low), Sig(high))};
  return {Fixed(p.mean_diff, *decimals),
          fmt::format(" [{}, {}]", Fixed(low, *decimals), Fixed(high, *decimals))};
}

std::string Percent(double fraction) {
  return fmt::format("{} %", Sig(100.0 * fraction));
}

// ------------------------------------------------------------------ Markdown text

// Labels go in code spans; '|' would end the table cell even there (GFM), so it is escaped.
std::string Code(std::string_view label) {
  std::string escaped;
  for (const char c : label) {
    if (c == '|') escaped += '\\';
    escaped += c;
  }
  const std::string_view fence = label.find('`') == std::string_view::npos ? "`" : "`` ";
  const std::string_view close = fence.size() == 1 ? "`" : " ``";
  return fmt::format("{}{}{}", fence, escaped, close);
}

// Units such as "m^2*s" in plain table text: a lone '*' may start emphasis.
std::string UnitText(std::string_view unit) {
  std::string out;
  for (const char c : unit) {
    if (c == '*' || c == '|' || c == '_') out += '\\';
    out += c;
  }
  return out;
}

// 1, 2, 3, 7 -> "1–3, 7": a hundred seeds stay one short line.
std::string SeedList(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    if (j >= i + 2) {
      out += fmt::format("{}–{}", seeds[i], seeds[j]);
    } else {
      for (std::size_t k = i; k <= j; ++k) out += fmt::format("{}{}", k > i ? ", " : "", seeds[k]);
    }
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

void Line(std::string& out, std::string_view text = {}) {
  out += text;
  out += '\n';
}

// "3" for a complete group, "2 of 3" for one an interrupted experiment left short.
std::string RunsCell(const GroupSummary* g, std::size_t planned) {
  const std::size_t runs = g != nullptr ? g->runs : 0;
  if (runs == planned) return fmt::format("{}", runs);
  return fmt::format("{} of {}", runs, planned);
}

std::string MetricCell(const GroupSummary* g, std::string_view metric) {
  if (g == nullptr || g->runs == 0) return "—";
  const MetricSummary* ms = LookupMetric(*g, metric);
  if (ms == nullptr || !ms->stats) return "n/a";
  const SampleStats& s = *ms->stats;
  std::string cell = MeanCi(s.mean, s.ci95_low, s.ci95_high);
  // Fewer samples than completed runs: some runs left it undefined; say on how many it rests.
  if (s.n + g->failures < g->runs) cell += fmt::format(" (n = {})", s.n);
  return cell;
}

// ------------------------------------------------------------------ Table 2 criteria

enum class Rule {
  kNoFailure,             // no diverged run
  kEveryRunZero,          // metric == 0 in every run where defined
  kEveryRunBelow,         // metric < limit in every run where defined
  kEveryRunDefinedBelow,  // defined and < limit in every run
  kMeanBelow,             // mean over the completed runs < limit
};

struct Requirement {
  std::string_view requirement;
  std::string_view criterion;
  std::string_view metric;
  Rule rule;
  double limit;
};

// This project's reading of the paper's Table 2 ("required performance"), spec §14–§16.
constexpr std::array kRequirements = {
    Requirement{"Stable", "no diverged run", "", Rule::kNoFailure, 0.0},
    Requirement{"No deviation after the disturbance", "`deviation_count` = 0 in every run",
                "deviation_count", Rule::kEveryRunZero, 0.0},
    Requirement{"Returns after a deviation", "`remains_deviated` = 0 in every run",
                "remains_deviated", Rule::kEveryRunZero, 0.0},
    Requirement{"Chattering below 1 %", "mean `chattering_pct` < 1", "chattering_pct",
                Rule::kMeanBelow, 1.0},
    Requirement{"Steady-state error below 0.1 m", "mean `steady_state_error_m` < 0.1",
                "steady_state_error_m", Rule::kMeanBelow, 0.1},
    Requirement{"Settling within 10 s",
                "`settling_time_s` defined and < 10 in every run (n/a when never defined)",
                "settling_time_s", Rule::kEveryRunDefinedBelow, 10.0},
    Requirement{"Overshoot below 10 %", "`overshoot_pct` < 10 in every run where defined",
                "overshoot_pct", Rule::kEveryRunBelow, 10.0},
    Requirement{"Estimation delay below 0.1 s", "`pe_delay_s` < 0.1 in every run where defined",
                "pe_delay_s", Rule::kEveryRunBelow, 0.1},
    Requirement{"Control energy within 10 % of the ideal", "mean `control_energy_excess_pct` < 10",
                "control_energy_excess_pct", Rule::kMeanBelow, 10.0},
};

std::string_view Decide(const Requirement& req, const GroupSummary* g) {
  constexpr std::string_view kPass = "PASS";
  constexpr std::string_view kFail = "FAIL";
  constexpr std::string_view kNa = "n/a";
  if (g == nullptr || g->runs == 0) return kNa;
  if (req.rule == Rule::kNoFailure) return g->failures == 0 ? kPass : kFail;
  // A diverged run has no valid value (its log is truncated) and cannot meet a requirement on
  // every run; the means are over the completed runs.
  const bool every_run = req.rule != Rule::kMeanBelow;
  if (every_run && g->failures > 0) return kFail;
  const MetricSummary* ms = LookupMetric(*g, req.metric);
  if (ms == nullptr || !ms->stats) return kNa;
  const SampleStats& s = *ms->stats;
  switch (req.rule) {
    case Rule::kNoFailure:
      break;
    case Rule::kEveryRunZero:
      return s.max <= 0.0 ? kPass : kFail;
    case Rule::kEveryRunBelow:
      return s.max < req.limit ? kPass : kFail;
    case Rule::kEveryRunDefinedBelow:
      return ms->undefined == 0 && s.max < req.limit ? kPass : kFail;
    case Rule::kMeanBelow:
      return s.mean < req.limit ? kPass : kFail;
  }
  return kNa;
}

// ------------------------------------------------------------------ Markdown sections

void WriteHeader(std::string& out, const ExperimentPlan& plan, const ExperimentSummary& summary) {
  Line(out, fmt::format("# Experiment `{}`", plan.name));
  Line(out);
  if (!plan.description.empty()) {
    Line(out, plan.description);
    Line(out);
  }
  Line(out, fmt::format("* Seeds: {} ({} per scenario × controller)", SeedList(plan.seeds),
                        plan.seeds.size()));
  Line(out, fmt::format("* Runs: {} of {} done", summary.runs_done, summary.runs_planned));
  if (summary.baseline) {
    Line(out, fmt::format("* Baseline: {} (paired differences are candidate − baseline on the same "
                          "scenario and seeds)",
                          Code(*summary.baseline)));
  } else {
    Line(out, "* Baseline: none (no paired differences)");
  }
  if (!plan.config_hash.empty()) Line(out, fmt::format("* Config hash: `{}`", plan.config_hash));
  Line(out);
  if (summary.runs_done < summary.runs_planned) {
    Line(out, fmt::format("**Incomplete experiment: only {} of {} planned runs are done ({} "
                          "missing).** Every table below covers the finished runs only; a group "
                          "short of runs shows \"k of N\" in its runs column. Run the experiment "
                          "again with `--resume` to finish it.",
                          summary.runs_done, summary.runs_planned,
                          summary.runs_planned - summary.runs_done));
    Line(out);
  }
  Line(out,
       "Values are the mean ± the half-width of the 95 % confidence interval (Student t) over "
       "the seeds when n ≥ 2, the plain value when n = 1; \"n/a\" where the metric is undefined "
       "in every run, \"—\" where no run finished, \"(n = k)\" where only k runs define it. A "
       "diverged run counts in the failure rate and is left out of every metric's statistics.");
  Line(out);
}

void WriteTable6(std::string& out, const ExperimentPlan& plan, const ExperimentSummary& summary,
                 const ExperimentStudy& study, const std::string& scenario) {
  Line(out, "**Table 6 style** (the paper's summary table, with this project's metrics):");
  Line(out);
  Line(out,
       "| controller | runs | failure rate | execution time (µs per call) | chattering (%) | "
       "control input energy (%) | steady-state error (m) |");
  Line(out, "|---|---|---|---|---|---|---|");
  for (const std::string& controller : study.controllers) {
    const GroupSummary* g = LookupGroup(summary, scenario, controller);
    const bool ran = g != nullptr && g->runs > 0;
    const std::string failure_rate =
        ran ? fmt::format("{} ({}/{})", Percent(g->failure_rate), g->failures, g->runs) : "—";
    const std::string execution =
        ran ? fmt::format("{} (p99 {})", Sig(g->compute_mean_us), Sig(g->compute_p99_us)) : "—";
    Line(out,
         fmt::format("| {} | {} | {} | {} | {} | {} | {} |", Code(controller),
                     RunsCell(g, plan.seeds.size()), failure_rate, execution,
                     MetricCell(g, "chattering_pct"), MetricCell(g, "control_energy_excess_pct"),
                     MetricCell(g, "steady_state_error_m")));
  }
  Line(out);
  Line(out,
       "Execution time is the controller's compute time per call, measured on this machine (M9: "
       "the mean over the runs of each run's mean, and the largest run p99, after "
       "100 warm-up calls): it depends on the machine, the build and the load, not only on the "
       "controller. Chattering is `chattering_pct`, control input energy the excess over ideal "
       "tracking `control_energy_excess_pct`, steady-state error `steady_state_error_m` (docs/"
       "metrics.md).");
  Line(out);
}

void WriteTable2(std::string& out, const ExperimentSummary& summary, const ExperimentStudy& study,
                 const std::string& scenario) {
  Line(out, "**Required performance** (Table 2 style):");
  Line(out);
  std::string header = "| requirement | criterion |";
  std::string rule = "|---|---|";
  for (const std::string& controller : study.controllers) {
    header += fmt::format(" {} |", Code(controller));
    rule += "---|";
  }
  Line(out, header);
  Line(out, rule);
  for (const Requirement& req : kRequirements) {
    std::string row = fmt::format("| {} | {} |", req.requirement, req.criterion);
    for (const std::string& controller : study.controllers) {
      row += fmt::format(" {} |", Decide(req, LookupGroup(summary, scenario, controller)));
    }
    Line(out, row);
  }
  Line(out);
}

std::string PairedPart(const GroupSummary* g, std::string_view label, std::string_view metric,
                       std::string_view unit) {
  const MetricSummary* ms = g != nullptr ? LookupMetric(*g, metric) : nullptr;
  if (ms == nullptr || !ms->vs_baseline) return fmt::format("Δ {}: no paired runs", label);
  const PairedComparison& p = *ms->vs_baseline;
  const DiffText d = Diff(p);
  return fmt::format("Δ {} = {} {}{}, win rate {} (n = {})", label, d.mean, unit,
                     d.interval.empty() ? " (no CI)" : d.interval, Percent(p.win_rate), p.n);
}

void WritePaired(std::string& out, const ExperimentSummary& summary, const ExperimentStudy& study,
                 const std::string& scenario) {
  if (!summary.baseline) return;
  std::vector<const std::string*> candidates;
  for (const std::string& controller : study.controllers) {
    if (controller != *summary.baseline) candidates.push_back(&controller);
  }
  if (candidates.empty()) return;
  Line(out, fmt::format("Paired differences against {} (candidate − baseline on the same seeds, "
                        "95 % CI; win rate: the share of seeds on which the candidate is better, "
                        "ties counting half):",
                        Code(*summary.baseline)));
  Line(out);
  for (const std::string* controller : candidates) {
    const GroupSummary* g = LookupGroup(summary, scenario, *controller);
    Line(out, fmt::format("* {}: {}; {}", Code(*controller),
                          PairedPart(g, "SSE", "steady_state_error_m", "m"),
                          PairedPart(g, "chattering", "chattering_pct", "pp")));
  }
  Line(out);
}

void WriteStudies(std::string& out, const ExperimentPlan& plan, const ExperimentSummary& summary) {
  for (const ExperimentStudy& study : plan.studies) {
    Line(out, fmt::format("## {}", study.title.empty() ? study.name : study.title));
    Line(out);
    Line(out, fmt::format("Study `{}`.", study.name));
    Line(out);
    for (const std::string& scenario : study.scenarios) {
      Line(out, fmt::format("### Scenario {}", Code(scenario)));
      Line(out);
      WriteTable6(out, plan, summary, study, scenario);
      WriteTable2(out, summary, study, scenario);
      WritePaired(out, summary, study, scenario);
    }
    Line(out,
         "The requirements are this project's reading of the paper's Table 2 (its \"required "
         "performance\" factors), stated with the metrics of spec §14–§16; the thresholds are the "
         "project's, not numbers the paper defines. A diverged run fails every \"in every run\" "
         "criterion; the means are over the completed runs. Settling is n/a when no run settles "
         "(with sensor noise the spec expects \"never settles\").");
    Line(out);
  }
}

void WriteAppendix(std::string& out, const ExperimentPlan& plan, const ExperimentSummary& summary) {
  Line(out, "## Appendix: every metric per scenario × controller");
  Line(out);
  Line(out,
       "Worst is the largest value where lower is better and the smallest where higher is better; "
       "CVaR 0.9 is the mean of the worst ceil(0.1 n) values. Units and definitions: docs/"
       "metrics.md.");
  Line(out);
  const std::span<const MetricInfo> table = MetricTable();
  for (const GroupSummary& g : summary.groups) {
    Line(out, fmt::format("### {} × {}", Code(g.scenario), Code(g.controller)));
    Line(out);
    if (g.runs == 0) {
      Line(out, fmt::format("No finished run (0 of {}).", plan.seeds.size()));
      Line(out);
      continue;
    }
    Line(out, fmt::format("{} runs, {} diverged; controller compute time {} µs per call (p99 {}); "
                          "wall time {} s per run.",
                          RunsCell(&g, plan.seeds.size()), g.failures, Sig(g.compute_mean_us),
                          Sig(g.compute_p99_us), Sig(g.wall_time_mean_s)));
    Line(out);
    const bool paired = summary.baseline.has_value();
    Line(out, fmt::format("| metric | unit | n | mean ± CI | median | worst | CVaR 0.9 | "
                          "undefined |{}",
                          paired ? " Δ vs baseline (win rate) |" : ""));
    Line(out, fmt::format("|---|---|---|---|---|---|---|---|{}", paired ? "---|" : ""));
    for (std::size_t row = 0; row < table.size(); ++row) {
      const MetricSummary* ms = LookupMetric(g, row);
      const std::size_t undefined = ms != nullptr ? ms->undefined : 0;
      std::string cells;
      if (ms != nullptr && ms->stats) {
        const SampleStats& s = *ms->stats;
        cells = fmt::format("{} | {} | {} | {} | {}", s.n, MeanCi(s.mean, s.ci95_low, s.ci95_high),
                            Sig(s.median), Sig(s.worst), Sig(s.cvar90));
      } else {
        cells = "0 | n/a | — | — | —";
      }
      std::string diff;
      if (paired) {
        if (ms != nullptr && ms->vs_baseline) {
          const PairedComparison& p = *ms->vs_baseline;
          const DiffText d = Diff(p);
          diff = fmt::format(" {}{} ({}) |", d.mean, d.interval, Percent(p.win_rate));
        } else {
          diff = " — |";
        }
      }
      Line(out, fmt::format("| `{}` | {} | {} | {} |{}", table[row].name, UnitText(table[row].unit),
                            cells, undefined, diff));
    }
    Line(out);
  }
}

void WriteComparability(std::string& out, const ExperimentPlan& plan) {
  Line(out, "## Comparability");
  Line(out);
  Line(
      out,
      "* **The paper's Table 6 numbers cannot be compared with these.** The paper does not say how "
      "it computes chattering, control input energy or the steady-state error (nor the unit of "
      "the latter), and its execution times (100 s / 50 s) cannot be interpreted. The numbers "
      "here follow this project's definitions (spec §14, docs/metrics.md; spec §19 Q3); at most "
      "the qualitative ordering of the controllers can be set beside the paper's.");
  Line(out,
       "* **Fair comparison and paper mode** (spec §15.2, §19 Q1). The fair comparison, the "
       "default, gives every controller preset the same sensors, position estimator and motor "
       "lag. Paper mode gives the SMC and FSMC baselines truth states and no motor lag, one "
       "possible reading of the paper's comparison; its results are not the fair comparison.");
  std::vector<std::string> paper;
  for (const RunSpec& run : plan.runs) {
    if (!run.params.paper_mode) continue;
    const std::string group = fmt::format("{} × {}", Code(run.scenario), Code(run.controller));
    if (std::find(paper.begin(), paper.end(), group) == paper.end()) paper.push_back(group);
  }
  if (paper.empty()) {
    Line(out, "  No run of this experiment has `paper_mode` set.");
  } else {
    std::string list;
    for (const std::string& g : paper) list += fmt::format("{}{}", list.empty() ? "" : ", ", g);
    Line(out, fmt::format("  Runs with `paper_mode` set: {}.", list));
  }
  Line(out,
       "* **Event times are not a target** (spec §15.3, §19 Q2). The paper's deviation and return "
       "times (59, 63, 66 s) are not reproduced: the trajectory and disturbance magnitudes here "
       "are the spec's own (§4, §13), so the events fall at other times. What is compared is the "
       "qualitative outcome: who deviates, who returns, who stays deviated.");
}

}  // namespace

// ------------------------------------------------------------------ public API

std::string FormatMetricsCsv(const std::vector<RunRecord>& records) {
  std::vector<const RunRecord*> sorted;
  sorted.reserve(records.size());
  for (const RunRecord& r : records) sorted.push_back(&r);
  std::sort(sorted.begin(), sorted.end(),
            [](const RunRecord* a, const RunRecord* b) { return a->index < b->index; });
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    if (sorted[i]->index == sorted[i - 1]->index) {
      throw std::invalid_argument(
          fmt::format("metrics.csv: two records for run index {}", sorted[i]->index));
    }
  }

  const std::span<const MetricInfo> table = MetricTable();
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  fmt::format_to(it, "index,scenario,controller,seed,exit_status,divergence_reason,end_time_s");
  for (const MetricInfo& info : table) fmt::format_to(it, ",{}", info.name);
  out.push_back('\n');
  for (const RunRecord* r : sorted) {
    fmt::format_to(it, "{},{},{},{},{},{},{}", r->index, r->scenario, r->controller, r->seed,
                   SimExitName(r->exit), DivergenceReasonName(r->reason), r->end_time_s);
    for (std::size_t row = 0; row < table.size(); ++row) {
      out.push_back(',');
      if (const std::optional<double> v = RecordValue(*r, row)) fmt::format_to(it, "{}", *v);
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

json RunRecordToJson(const RunRecord& record) {
  const std::span<const MetricInfo> table = MetricTable();
  json metrics = json::object();
  for (std::size_t row = 0; row < table.size(); ++row) {
    metrics[std::string(table[row].name)] = OptionalNumber(RecordValue(record, row));
  }
  json out = json::object();
  out["index"] = record.index;
  out["scenario"] = record.scenario;
  out["controller"] = record.controller;
  out["seed"] = record.seed;
  out["exit_status"] = SimExitName(record.exit);
  out["divergence_reason"] = DivergenceReasonName(record.reason);
  out["end_time_s"] = record.end_time_s;
  out["metrics"] = std::move(metrics);
  out["controller_compute_time"] = {{"calls", record.timing.calls},
                                    {"mean_us", record.timing.mean_us},
                                    {"p99_us", record.timing.p99_us}};
  out["wall_time_s"] = record.wall_time_s;
  return out;
}

RunRecord RunRecordFromJson(const json& in) {
  if (!in.is_object()) Fail("expected a JSON object");
  RunRecord r;
  r.index = static_cast<std::size_t>(GetUnsigned(in, "index"));
  r.scenario = GetString(in, "scenario");
  r.controller = GetString(in, "controller");
  r.seed = GetUnsigned(in, "seed");
  r.exit = ParseExit(GetString(in, "exit_status"));
  r.reason = ParseReason(GetString(in, "divergence_reason"));
  r.end_time_s = GetDouble(in, "end_time_s");

  const json& metrics = Field(in, "metrics");
  if (!metrics.is_object()) Fail("field 'metrics' must be an object");
  const std::span<const MetricInfo> table = MetricTable();
  for (const auto& [name, value] : metrics.items()) {
    const bool known = std::any_of(table.begin(), table.end(),
                                   [&](const MetricInfo& m) { return m.name == name; });
    if (!known) {
      Fail(fmt::format("unknown metric '{}' (written by another version of rotorlab?)", name));
    }
  }
  r.metrics.reserve(table.size());
  for (const MetricInfo& info : table) {
    const auto it = metrics.find(info.name);
    if (it == metrics.end()) {
      Fail(fmt::format("missing metric '{}' (written by another version of rotorlab?)", info.name));
    }
    NamedMetric m{info.name, std::nullopt};
    if (!it->is_null()) m.value = GetDouble(metrics, info.name, "metrics.");
    r.metrics.push_back(m);
  }

  const json& timing = Field(in, "controller_compute_time");
  if (!timing.is_object()) Fail("field 'controller_compute_time' must be an object");
  const std::uint64_t calls = GetUnsigned(timing, "calls", "controller_compute_time.");
  if (calls > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    Fail("field 'controller_compute_time.calls' is out of range");
  }
  r.timing.calls = static_cast<std::int64_t>(calls);
  r.timing.mean_us = GetDouble(timing, "mean_us", "controller_compute_time.");
  r.timing.p99_us = GetDouble(timing, "p99_us", "controller_compute_time.");
  r.wall_time_s = GetDouble(in, "wall_time_s");
  return r;
}

json SummaryToJson(const ExperimentPlan& plan, const ExperimentSummary& summary) {
  json out = json::object();
  out["name"] = plan.name;
  out["description"] = plan.description;
  out["config_hash"] = plan.config_hash;
  out["seeds"] = plan.seeds;
  out["baseline"] = summary.baseline ? json(*summary.baseline) : json(nullptr);
  out["runs_planned"] = summary.runs_planned;
  out["runs_done"] = summary.runs_done;
  out["complete"] = summary.runs_done >= summary.runs_planned;

  json studies = json::array();
  for (const ExperimentStudy& s : plan.studies) {
    studies.push_back({{"name", s.name},
                       {"title", s.title},
                       {"scenarios", s.scenarios},
                       {"controllers", s.controllers}});
  }
  out["studies"] = std::move(studies);

  const std::span<const MetricInfo> table = MetricTable();
  json groups = json::array();
  for (const GroupSummary& g : summary.groups) {
    json group = json::object();
    group["scenario"] = g.scenario;
    group["controller"] = g.controller;
    group["runs"] = g.runs;
    group["failures"] = g.failures;
    group["failure_rate"] = g.runs > 0 ? json(g.failure_rate) : json(nullptr);
    // Without a run the aggregates are placeholders (0), not measurements.
    const auto measured = [&](double v) { return g.runs > 0 ? json(v) : json(nullptr); };
    group["timing"] = {{"controller_compute_mean_us", measured(g.compute_mean_us)},
                       {"controller_compute_p99_us", measured(g.compute_p99_us)},
                       {"wall_time_mean_s", measured(g.wall_time_mean_s)}};
    json metrics = json::object();
    for (std::size_t row = 0; row < table.size(); ++row) {
      metrics[std::string(table[row].name)] = MetricJson(table[row], LookupMetric(g, row));
    }
    group["metrics"] = std::move(metrics);
    groups.push_back(std::move(group));
  }
  out["groups"] = std::move(groups);
  return out;
}

std::string FormatSummaryMarkdown(const ExperimentPlan& plan, const ExperimentSummary& summary) {
  std::string out;
  WriteHeader(out, plan, summary);
  WriteStudies(out, plan, summary);
  WriteAppendix(out, plan, summary);
  WriteComparability(out, plan);
  return out;
}

}  // namespace rotorlab::io
