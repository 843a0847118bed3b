#include "rotorlab/io/experiment_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>

#include "rotorlab/dynamics/plant.h"
#include "rotorlab/io/findings_writer.h"
#include "rotorlab/io/markdown_text.h"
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
  for (const SimExit e :
       {SimExit::kRunning, SimExit::kCompleted, SimExit::kDiverged, SimExit::kBatteryEmpty}) {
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

using md::Code;
using md::DiffText;
using md::Fixed;
using md::MeanCi;
using md::Percent;
using md::Sig;
using md::UnitText;

DiffText Diff(const PairedComparison& p) {
  return md::Diff(p.mean_diff, p.ci95_low, p.ci95_high);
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
    Requirement{"Chattering below 1 %", "mean `chattering_tracking_pct` < 1",
                "chattering_tracking_pct", Rule::kMeanBelow, 1.0},
    Requirement{"Steady-state error below 0.1 m", "mean `steady_state_error_m` < 0.1",
                "steady_state_error_m", Rule::kMeanBelow, 0.1},
    Requirement{"Settling within 10 s",
                "`settling_time_s` defined and < 10 in every run (n/a when never defined)",
                "settling_time_s", Rule::kEveryRunDefinedBelow, 10.0},
    Requirement{"Overshoot below 10 %", "`overshoot_pct` < 10 in every run where defined",
                "overshoot_pct", Rule::kEveryRunBelow, 10.0},
    Requirement{"Estimation delay below 0.1 s", "`pe_delay_s` < 0.1 in every run where defined",
                "pe_delay_s", Rule::kEveryRunBelow, 0.1},
    Requirement{"Control energy within 10 % of the ideal",
                "mean `control_energy_excess_tracking_pct` < 10",
                "control_energy_excess_tracking_pct", Rule::kMeanBelow, 10.0},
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

// The execution-time cell: the replay pass's median [p99], else the in-loop mean (p99).
std::string ExecutionCell(const GroupSummary& g) {
  if (g.replay) {
    return fmt::format("{} [p99 {}]", Sig(g.replay->median_us), Sig(g.replay->p99_us));
  }
  return fmt::format("{} (in-loop mean; p99 {})", Sig(g.compute_mean_us), Sig(g.compute_p99_us));
}

void WriteTable6(std::string& out, const ExperimentPlan& plan, const ExperimentSummary& summary,
                 const ExperimentStudy& study, const std::string& scenario) {
  Line(out, "**Table 6 style** (the paper's summary table, with this project's metrics):");
  Line(out);
  Line(out,
       "| controller | runs | failure rate | execution time (µs per call) | chattering (%) | "
       "control input energy (%) | tracking RMSE (m) | steady-state error (m) |");
  Line(out, "|---|---|---|---|---|---|---|---|");
  bool replay = false;
  for (const std::string& controller : study.controllers) {
    const GroupSummary* g = LookupGroup(summary, scenario, controller);
    const bool ran = g != nullptr && g->runs > 0;
    replay = replay || (g != nullptr && g->replay);
    const std::string failure_rate =
        ran ? fmt::format("{} ({}/{})", Percent(g->failure_rate), g->failures, g->runs) : "—";
    const std::string execution = ran ? ExecutionCell(*g) : "—";
    Line(out,
         fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |", Code(controller),
                     RunsCell(g, plan.seeds.size()), failure_rate, execution,
                     MetricCell(g, "chattering_tracking_pct"),
                     MetricCell(g, "control_energy_excess_tracking_pct"),
                     MetricCell(g, "rmse_pos_tracking_m"), MetricCell(g, "steady_state_error_m")));
  }
  Line(out);
  std::string timing;
  if (replay) {
    const GroupSummary* any = nullptr;
    for (const std::string& controller : study.controllers) {
      const GroupSummary* g = LookupGroup(summary, scenario, controller);
      if (g != nullptr && g->replay && any == nullptr) any = g;
    }
    timing = fmt::format(
        "Execution time is the controller's compute time per call from a dedicated timing pass "
        "after the runs: the inputs the controller received over the first {} calls of the "
        "group's first seed, replayed in order to a freshly built controller, {} times on one "
        "thread in rounds that take every group in turn, every call after the first 100 timed "
        "with steady_clock; the median over all "
        "those calls and, in brackets, their p99 (summary.json `timing` also gives the range of "
        "the repetitions' medians and the timer's own cost, {} µs per reading pair, which every "
        "number includes). It is measured on this machine and depends on it, the build and the "
        "load; the medians rank controllers reliably only on a quiet machine.",
        any->replay->calls_per_repetition + 100, any->replay->repetitions,
        Sig(any->replay->timer_overhead_us, 2));
  } else {
    timing =
        "Execution time is the controller's compute time per call measured inside the loop of "
        "every run (M9: the mean over the runs of each run's mean, and the largest run p99, "
        "after 100 warm-up calls), on a machine shared with the other runs: it depends on the "
        "machine, the build and the load, not only on the controller.";
  }
  Line(out, timing +
                " Chattering (`chattering_tracking_pct`), control input energy (the excess over "
                "ideal tracking, `control_energy_excess_tracking_pct`) and the tracking RMSE "
                "(`rmse_pos_tracking_m`) are over the tracking phase, from "
                "`metrics.tracking_start_s` (the take-off to the path left out; the whole run "
                "when unset); steady-state error `steady_state_error_m` is over the last 10 s "
                "(docs/metrics.md).");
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
                          PairedPart(g, "chattering", "chattering_tracking_pct", "pp")));
  }
  Line(out);
}

// The study's findings, design effects and comparability (findings_writer.h), between the markers
// the report replaces with its own rendering of the same summary.json.
void WriteStudyPreamble(std::string& out, const json& summary_json, const ExperimentStudy& study) {
  Line(out, fmt::format("{}{} -->", kPreambleBegin, study.name));
  Line(out);
  out += FormatStudyPreambleMarkdown(summary_json, study.name);
  Line(out, kBlockEnd);
  Line(out);
}

void WriteFindingsAppendix(std::string& out, const json& summary_json) {
  const std::string tables = FormatFindingsAppendixMarkdown(summary_json);
  if (tables.empty()) return;
  Line(out, "## Appendix: all pairwise findings");
  Line(out);
  Line(out,
       "Every comparison behind the Findings paragraphs: for each study and scenario every pair "
       "of its controllers (Δ = first − second) on each headline metric, and for a factorial "
       "design each factor's main effects, the gain and its attribution; paired by seed, 95 % CI "
       "(Student t); the verdict names the better side only where the CI excludes 0 (summary.json "
       "`findings`).");
  Line(out);
  out += tables;
}

void WriteDifferences(std::string& out, const json& summary_json) {
  const std::string list = FormatDifferencesMarkdown(summary_json);
  if (list.empty()) return;
  Line(out);
  Line(out, "## Differences from the paper");
  Line(out);
  Line(out, kDifferencesBegin);
  Line(out);
  out += list;
  Line(out, kBlockEnd);
}

void WriteStudies(std::string& out, const ExperimentPlan& plan, const ExperimentSummary& summary,
                  const json* summary_json) {
  for (const ExperimentStudy& study : plan.studies) {
    Line(out, fmt::format("## {}", study.title.empty() ? study.name : study.title));
    Line(out);
    Line(out, fmt::format("Study `{}`.", study.name));
    Line(out);
    if (summary_json != nullptr) WriteStudyPreamble(out, *summary_json, study);
    for (const std::string& scenario : study.scenarios) {
      Line(out, fmt::format("### Scenario {}", Code(scenario)));
      Line(out);
      WriteTable6(out, plan, summary, study, scenario);
      WriteTable2(out, summary, study, scenario);
      WritePaired(out, summary, study, scenario);
    }
    Line(out,
         "The requirements are this project's reading of the paper's Table 2 (its \"required "
         "performance\" factors), stated with the metrics of docs/model.md §14; the thresholds are "
         "the "
         "project's, not numbers the paper defines. A diverged run fails every \"in every run\" "
         "criterion; the means are over the completed runs. Settling is n/a when no run settles "
         "(with sensor noise settling is not measured, docs/model.md §14).");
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
    Line(out, fmt::format("{} runs, {} diverged; controller compute time {} µs per call{}; "
                          "wall time {} s per run.",
                          RunsCell(&g, plan.seeds.size()), g.failures, ExecutionCell(g),
                          g.replay ? " (timing pass: median [p99])" : "", Sig(g.wall_time_mean_s)));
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
      "here follow this project's definitions (docs/model.md §14, docs/metrics.md; §19 Q3); at "
      "most "
      "the qualitative ordering of the controllers can be set beside the paper's.");
  Line(out,
       "* **Fair comparison and paper mode** (docs/model.md §15.2, §19 Q1). The fair comparison, "
       "the "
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
       "* **Event times are not a target** (docs/model.md §15.3, §19 Q2). The paper's deviation "
       "and return "
       "times (59, 63, 66 s) are not reproduced: the trajectory and disturbance magnitudes here "
       "are this project's own (docs/model.md §4, §13), so the events fall at other times. What is "
       "compared is the "
       "qualitative outcome: who deviates, who returns, who stays deviated.");
}

// ------------------------------------------------------------------ metrics.csv

// Appends a sweep's fields after `seed` (each preceded by its ','); null for `rotorlab run`.
using ExtraFields = std::function<void(const RunRecord&, fmt::memory_buffer&)>;

// metrics.csv with `extra_columns` after `seed`; without them the exact bytes of `rotorlab run`.
std::string MetricsCsv(const std::vector<RunRecord>& records,
                       const std::vector<std::string>& extra_columns, const ExtraFields& extra) {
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
  fmt::format_to(it, "index,scenario,controller,seed");
  for (const std::string& column : extra_columns) fmt::format_to(it, ",{}", column);
  fmt::format_to(it, ",exit_status,divergence_reason,end_time_s");
  for (const MetricInfo& info : table) fmt::format_to(it, ",{}", info.name);
  out.push_back('\n');
  for (const RunRecord* r : sorted) {
    fmt::format_to(it, "{},{},{},{}", r->index, r->scenario, r->controller, r->seed);
    if (extra) extra(*r, out);
    fmt::format_to(it, ",{},{},{}", SimExitName(r->exit), DivergenceReasonName(r->reason),
                   r->end_time_s);
    for (std::size_t row = 0; row < table.size(); ++row) {
      out.push_back(',');
      if (const std::optional<double> v = RecordValue(*r, row)) fmt::format_to(it, "{}", *v);
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

}  // namespace

// ------------------------------------------------------------------ public API

std::filesystem::path RunDirectory(const std::filesystem::path& out, const RunSpec& run,
                                   bool sweep) {
  const auto safe = [](const std::string& label) {
    std::string name = label;
    for (char& c : name) {
      const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
      if (!ok) c = '_';
    }
    return name;
  };
  std::filesystem::path dir = out / "runs";
  if (sweep) dir /= fmt::format("grid-{}", run.grid_point);
  return dir / safe(run.scenario) / safe(run.controller) / fmt::format("seed-{}", run.seed);
}

std::string FormatMetricsCsv(const std::vector<RunRecord>& records) {
  return MetricsCsv(records, {}, nullptr);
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
  for (const auto& item : metrics.items()) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
    const std::string& name = item.key();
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

// A group's timing: the dedicated replay pass when it ran (experiment/timing.h), else the in-loop
// measurement of the runs (median undefined); the in-loop numbers are kept beside it.
template <class Measured>
json TimingJson(const GroupSummary& g, const Measured& measured) {
  json t = json::object();
  if (g.replay) {
    const ReplayTiming& r = *g.replay;
    t["method"] = "replay";
    t["controller_compute_median_us"] = r.median_us;
    t["controller_compute_p99_us"] = r.p99_us;
    t["controller_compute_mean_us"] = r.mean_us;
    t["controller_compute_repetition_median_us"] =
        json::array({r.repetition_median_min_us, r.repetition_median_max_us});
    t["timed_calls_per_repetition"] = r.calls_per_repetition;
    t["repetitions"] = r.repetitions;
    t["timer_overhead_us"] = r.timer_overhead_us;
  } else {
    t["method"] = g.runs > 0 ? json("in-loop") : json(nullptr);
    t["controller_compute_median_us"] = nullptr;
    t["controller_compute_p99_us"] = measured(g.compute_p99_us);
    t["controller_compute_mean_us"] = measured(g.compute_mean_us);
    t["controller_compute_repetition_median_us"] = nullptr;
    t["timed_calls_per_repetition"] = nullptr;
    t["repetitions"] = nullptr;
    t["timer_overhead_us"] = nullptr;
  }
  t["in_loop_mean_us"] = measured(g.compute_mean_us);
  t["in_loop_p99_us"] = measured(g.compute_p99_us);
  t["wall_time_mean_s"] = measured(g.wall_time_mean_s);
  return t;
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
                       {"controllers", s.controllers},
                       {"design", DesignToJson(s)},
                       {"tuning", TuningToJson(s)},
                       {"comparability", ComparabilityToJson(s)}});
  }
  out["studies"] = std::move(studies);
  out["findings"] = FindingsToJson(summary.findings);
  // A plan rebuilt without its scenarios (rotorlab merge) cannot say what the runs used.
  out["switching_gain_warnings"] = plan.params_resolved ? GainWarningsToJson(plan) : json::array();
  out["differences_from_paper"] =
      plan.params_resolved ? DifferencesFromPaperToJson(plan) : json::array();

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
    group["timing"] = TimingJson(g, measured);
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
  const json summary_json = SummaryToJson(plan, summary);
  std::string out;
  WriteHeader(out, plan, summary);
  WriteStudies(out, plan, summary, &summary_json);
  WriteAppendix(out, plan, summary);
  WriteFindingsAppendix(out, summary_json);
  WriteComparability(out, plan);
  WriteDifferences(out, summary_json);
  return out;
}

// ------------------------------------------------------------------ sweeps

namespace {

const RunSpec& SweepRun(const SweepPlan& sweep, const RunRecord& record) {
  if (record.index >= sweep.plan.runs.size()) {
    throw std::invalid_argument(fmt::format("sweep record {} is past the sweep's {} runs",
                                            record.index, sweep.plan.runs.size()));
  }
  return sweep.plan.runs[record.index];
}

// The scenario labels of the plan's groups, in order of first appearance.
std::vector<std::string> ScenarioLabels(const ExperimentPlan& plan) {
  std::vector<std::string> out;
  for (const RunGroup& g : plan.groups) {
    if (std::find(out.begin(), out.end(), g.scenario) == out.end()) out.push_back(g.scenario);
  }
  return out;
}

std::string DiffCell(const GroupSummary* g, const std::optional<std::string>& baseline,
                     std::string_view controller, std::string_view metric) {
  if (baseline && controller == *baseline) return "baseline";
  const MetricSummary* ms = g != nullptr ? LookupMetric(*g, metric) : nullptr;
  if (ms == nullptr || !ms->vs_baseline) return "—";
  const PairedComparison& p = *ms->vs_baseline;
  const DiffText d = Diff(p);
  return fmt::format("{}{} ({})", d.mean, d.interval, Percent(p.win_rate));
}

// The compact columns shared by the per-point and pooled tables.
std::string CompactCells(const GroupSummary* g, std::size_t planned,
                         const std::optional<std::string>& baseline, std::string_view controller) {
  const bool ran = g != nullptr && g->runs > 0;
  const std::string failure_rate =
      ran ? fmt::format("{} ({}/{})", Percent(g->failure_rate), g->failures, g->runs) : "—";
  std::string cells = fmt::format(" {} | {} | {} | {} | {} |", RunsCell(g, planned), failure_rate,
                                  MetricCell(g, "chattering_tracking_pct"),
                                  MetricCell(g, "control_energy_excess_tracking_pct"),
                                  MetricCell(g, "steady_state_error_m"));
  if (baseline)
    cells += fmt::format(" {} |", DiffCell(g, baseline, controller, "steady_state_error_m"));
  return cells;
}

std::string CompactHeader(const std::optional<std::string>& baseline) {
  std::string h =
      " controller | runs | failure rate | chattering (%) | control input energy (%) | "
      "steady-state error (m) |";
  if (baseline) h += fmt::format(" Δ SSE vs {} (m, win rate) |", Code(*baseline));
  return h;
}

std::string CompactRule(const std::optional<std::string>& baseline) {
  return baseline ? "---|---|---|---|---|---|---|" : "---|---|---|---|---|---|";
}

void WriteSweepHeader(std::string& out, const SweepPlan& sweep, const SweepSummary& summary) {
  const ExperimentPlan& plan = sweep.plan;
  const ExperimentSummary& pooled = summary.pooled;
  Line(out, fmt::format("# Sweep `{}`", plan.name));
  Line(out);
  if (!plan.description.empty()) {
    Line(out, plan.description);
    Line(out);
  }
  if (sweep.grid.empty()) {
    Line(out, "* Grid: none (one point: the experiment as it is)");
  } else {
    std::string axes;
    for (const GridAxis& axis : sweep.grid) {
      std::string values;
      for (const std::string& v : axis.values) {
        values += fmt::format("{}{}", values.empty() ? "" : ", ", Code(v));
      }
      axes += fmt::format("{}{} ∈ {{{}}}", axes.empty() ? "" : " × ", Code(axis.key), values);
    }
    Line(out, fmt::format("* Grid: {} ({} points, the first key varying slowest)", axes,
                          sweep.points()));
  }
  Line(out, fmt::format("* Seeds: {} ({} per grid point × scenario × controller)",
                        SeedList(plan.seeds), plan.seeds.size()));
  Line(out, fmt::format("* Runs: {} of {} done", pooled.runs_done, pooled.runs_planned));
  if (pooled.baseline) {
    Line(out, fmt::format("* Baseline: {} (paired differences are candidate − baseline on the same "
                          "grid point, scenario and seed)",
                          Code(*pooled.baseline)));
  } else {
    Line(out, "* Baseline: none (no paired differences)");
  }
  if (!plan.config_hash.empty()) Line(out, fmt::format("* Config hash: `{}`", plan.config_hash));
  Line(out);
  if (pooled.runs_done < pooled.runs_planned) {
    Line(out, fmt::format("**Incomplete sweep: only {} of {} planned runs are done ({} missing).** "
                          "Every table below covers the finished runs only. Run the sweep again "
                          "with `--resume` to finish it.",
                          pooled.runs_done, pooled.runs_planned,
                          pooled.runs_planned - pooled.runs_done));
    Line(out);
  }
  Line(out,
       "Values are the mean ± the half-width of the 95 % confidence interval (Student t) over "
       "the seeds when n ≥ 2, the plain value when n = 1; \"n/a\" where the metric is undefined "
       "in every run, \"—\" where no run finished, \"(n = k)\" where only k runs define it. A "
       "diverged run counts in the failure rate and is left out of every metric's statistics. "
       "Every statistic of every metric is in summary.json (`grid.points`).");
  Line(out);
}

void WriteGridPoints(std::string& out, const SweepPlan& sweep) {
  if (sweep.grid.empty()) return;
  Line(out, "## Grid points");
  Line(out);
  std::string header = "| grid point |";
  std::string rule = "|---|";
  for (const GridAxis& axis : sweep.grid) {
    header += fmt::format(" {} |", Code(axis.key));
    rule += "---|";
  }
  header += " config hash |";
  rule += "---|";
  Line(out, header);
  Line(out, rule);
  for (std::size_t p = 0; p < sweep.points(); ++p) {
    std::string row = fmt::format("| {} |", p);
    for (const std::string& v : GridPointValues(sweep.grid, p))
      row += fmt::format(" {} |", Code(v));
    row += fmt::format(" `{}` |", sweep.point_hashes[p]);
    Line(out, row);
  }
  Line(out);
  Line(out,
       "A point's config hash is the one `rotorlab run` gives the experiment with the same "
       "`--set` values and the point's values added.");
  Line(out);
}

void WritePointTables(std::string& out, const SweepPlan& sweep, const SweepSummary& summary) {
  const ExperimentPlan& plan = sweep.plan;
  const std::optional<std::string>& baseline = summary.pooled.baseline;
  std::string grid_header;
  std::string grid_rule;
  for (const GridAxis& axis : sweep.grid) {
    grid_header += fmt::format(" {} |", Code(axis.key));
    grid_rule += "---|";
  }
  for (const std::string& scenario : ScenarioLabels(plan)) {
    Line(out, fmt::format("## Scenario {} per grid point", Code(scenario)));
    Line(out);
    Line(out, fmt::format("| grid point |{}{}", grid_header, CompactHeader(baseline)));
    Line(out, fmt::format("|---|{}{}", grid_rule, CompactRule(baseline)));
    for (std::size_t p = 0; p < sweep.points(); ++p) {
      std::string values;
      for (const std::string& v : GridPointValues(sweep.grid, p)) {
        values += fmt::format(" {} |", Code(v));
      }
      for (const RunGroup& group : plan.groups) {
        if (group.scenario != scenario) continue;
        const GroupSummary* g = LookupGroup(summary.points[p], scenario, group.controller);
        Line(out, fmt::format("| {} |{} {} |{}", p, values, Code(group.controller),
                              CompactCells(g, plan.seeds.size(), baseline, group.controller)));
      }
    }
    Line(out);
  }
}

void WritePooledTable(std::string& out, const SweepPlan& sweep, const SweepSummary& summary) {
  const ExperimentPlan& plan = sweep.plan;
  const std::optional<std::string>& baseline = summary.pooled.baseline;
  Line(out, "## All grid points pooled");
  Line(out);
  Line(out,
       "Each scenario × controller over every grid point's runs together (summary.json `groups`); "
       "the paired differences pair the runs on the same grid point and seed.");
  Line(out);
  Line(out, fmt::format("| scenario |{}", CompactHeader(baseline)));
  Line(out, fmt::format("|---|{}", CompactRule(baseline)));
  for (const RunGroup& group : plan.groups) {
    const GroupSummary* g = LookupGroup(summary.pooled, group.scenario, group.controller);
    Line(out, fmt::format(
                  "| {} | {} |{}", Code(group.scenario), Code(group.controller),
                  CompactCells(g, sweep.points() * plan.seeds.size(), baseline, group.controller)));
  }
  Line(out);
}

// ---- plan.json reading

[[noreturn]] void PlanFail(std::string_view what) {
  throw std::runtime_error(fmt::format("sweep plan: {}", what));
}

const json& PlanField(const json& object, std::string_view key, bool (json::*is)() const,
                      std::string_view type) {
  if (!object.is_object()) PlanFail(fmt::format("expected an object around '{}'", key));
  const auto it = object.find(key);
  if (it == object.end()) PlanFail(fmt::format("missing field '{}'", key));
  if (!((*it).*is)()) PlanFail(fmt::format("field '{}' must be {}", key, type));
  return *it;
}

std::string PlanString(const json& object, std::string_view key) {
  return PlanField(object, key, &json::is_string, "a string").get<std::string>();
}

std::vector<std::string> PlanStrings(const json& object, std::string_view key) {
  std::vector<std::string> out;
  for (const json& v : PlanField(object, key, &json::is_array, "an array")) {
    if (!v.is_string()) PlanFail(fmt::format("field '{}' must hold strings", key));
    out.push_back(v.get<std::string>());
  }
  return out;
}

std::vector<std::size_t> PlanIndices(const json& object, std::string_view key, std::size_t below) {
  std::vector<std::size_t> out;
  for (const json& v : PlanField(object, key, &json::is_array, "an array")) {
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() >= below) {
      PlanFail(fmt::format("field '{}' must hold indices below {}", key, below));
    }
    out.push_back(static_cast<std::size_t>(v.get<std::uint64_t>()));
  }
  return out;
}

}  // namespace

std::string FormatSweepMetricsCsv(const SweepPlan& sweep, const std::vector<RunRecord>& records) {
  std::vector<std::string> columns = {"grid_point"};
  for (const GridAxis& axis : sweep.grid) columns.push_back(axis.key);
  for (const RunRecord& r : records) SweepRun(sweep, r);  // every index checked before writing
  return MetricsCsv(records, columns, [&](const RunRecord& r, fmt::memory_buffer& out) {
    const std::size_t point = SweepRun(sweep, r).grid_point;
    auto it = std::back_inserter(out);
    fmt::format_to(it, ",{}", point);
    for (const std::string& v : GridPointValues(sweep.grid, point)) fmt::format_to(it, ",{}", v);
  });
}

json SweepSummaryToJson(const SweepPlan& sweep, const SweepSummary& summary) {
  json out = SummaryToJson(sweep.plan, summary.pooled);
  json axes = json::array();
  for (const GridAxis& axis : sweep.grid) {
    axes.push_back({{"key", axis.key}, {"values", axis.values}});
  }
  json points = json::array();
  for (std::size_t p = 0; p < summary.points.size(); ++p) {
    const ExperimentSummary& s = summary.points[p];
    json point = json::object();
    point["grid_point"] = p;
    point["values"] = GridPointValues(sweep.grid, p);
    point["config_hash"] = p < sweep.point_hashes.size() ? json(sweep.point_hashes[p]) : json();
    point["runs_planned"] = s.runs_planned;
    point["runs_done"] = s.runs_done;
    point["groups"] = std::move(SummaryToJson(sweep.plan, s)["groups"]);
    points.push_back(std::move(point));
  }
  out["grid"] = {{"axes", std::move(axes)}, {"points", std::move(points)}};
  return out;
}

std::string FormatSweepSummaryMarkdown(const SweepPlan& sweep, const SweepSummary& summary) {
  std::string out;
  WriteSweepHeader(out, sweep, summary);
  WriteGridPoints(out, sweep);
  WritePointTables(out, sweep, summary);
  WritePooledTable(out, sweep, summary);
  WriteComparability(out, sweep.plan);
  return out;
}

json SweepPlanToJson(const SweepPlan& sweep) {
  const ExperimentPlan& plan = sweep.plan;
  json out = json::object();
  out["format"] = "rotorlab-sweep-plan-1";
  out["name"] = plan.name;
  out["description"] = plan.description;
  out["config_hash"] = plan.config_hash;
  out["seeds"] = plan.seeds;
  out["baseline"] = plan.baseline ? json(*plan.baseline) : json(nullptr);
  json groups = json::array();
  for (const RunGroup& g : plan.groups) {
    groups.push_back({{"scenario", g.scenario}, {"controller", g.controller}});
  }
  out["groups"] = std::move(groups);
  json studies = json::array();
  for (const ExperimentStudy& s : plan.studies) {
    studies.push_back({{"name", s.name},
                       {"title", s.title},
                       {"scenarios", s.scenarios},
                       {"controllers", s.controllers},
                       {"groups", s.groups}});
  }
  out["studies"] = std::move(studies);
  json axes = json::array();
  for (const GridAxis& axis : sweep.grid) {
    axes.push_back({{"key", axis.key}, {"values", axis.values}});
  }
  out["grid"] = std::move(axes);
  json points = json::array();
  const std::size_t seeds = plan.seeds.size();
  for (std::size_t p = 0; p < sweep.points(); ++p) {
    json paper = json::array();
    for (std::size_t g = 0; g < plan.groups.size(); ++g) {
      const std::size_t first = (p * plan.groups.size() + g) * seeds;
      bool any = false;
      for (std::size_t s = 0; s < seeds && first + s < plan.runs.size(); ++s) {
        any = any || plan.runs[first + s].params.paper_mode;
      }
      if (any) paper.push_back(g);
    }
    points.push_back({{"grid_point", p},
                      {"config_hash", sweep.point_hashes[p]},
                      {"paper_mode_groups", std::move(paper)}});
  }
  out["points"] = std::move(points);
  return out;
}

SweepPlan SweepPlanFromJson(const json& in) {
  if (!in.is_object()) PlanFail("expected a JSON object");
  if (PlanString(in, "format") != "rotorlab-sweep-plan-1") {
    PlanFail(fmt::format("unknown format '{}' (written by another version of rotorlab?)",
                         PlanString(in, "format")));
  }
  SweepPlan sweep;
  ExperimentPlan& plan = sweep.plan;
  plan.params_resolved = false;
  plan.name = PlanString(in, "name");
  plan.description = PlanString(in, "description");
  plan.config_hash = PlanString(in, "config_hash");
  for (const json& s : PlanField(in, "seeds", &json::is_array, "an array")) {
    if (!s.is_number_unsigned()) PlanFail("field 'seeds' must hold positive integers");
    plan.seeds.push_back(s.get<std::uint64_t>());
  }
  if (plan.seeds.empty()) PlanFail("field 'seeds' must not be empty");
  const json& baseline = PlanField(in, "baseline", &json::is_primitive, "a string or null");
  if (baseline.is_string()) {
    plan.baseline = baseline.get<std::string>();
  } else if (!baseline.is_null()) {
    PlanFail("field 'baseline' must be a string or null");
  }
  for (const json& g : PlanField(in, "groups", &json::is_array, "an array")) {
    plan.groups.push_back(RunGroup{PlanString(g, "scenario"), PlanString(g, "controller")});
  }
  if (plan.groups.empty()) PlanFail("field 'groups' must not be empty");
  for (const json& s : PlanField(in, "studies", &json::is_array, "an array")) {
    ExperimentStudy study;
    study.name = PlanString(s, "name");
    study.title = PlanString(s, "title");
    study.scenarios = PlanStrings(s, "scenarios");
    study.controllers = PlanStrings(s, "controllers");
    study.groups = PlanIndices(s, "groups", plan.groups.size());
    plan.studies.push_back(std::move(study));
  }
  for (const json& a : PlanField(in, "grid", &json::is_array, "an array")) {
    GridAxis axis{PlanString(a, "key"), PlanStrings(a, "values")};
    if (axis.values.empty()) PlanFail(fmt::format("grid key '{}' has no values", axis.key));
    sweep.grid.push_back(std::move(axis));
  }
  const json& points = PlanField(in, "points", &json::is_array, "an array");
  if (points.size() != GridPointCount(sweep.grid)) {
    PlanFail(fmt::format("{} points for a grid of {}", points.size(), GridPointCount(sweep.grid)));
  }
  const std::size_t seeds = plan.seeds.size();
  plan.runs.reserve(points.size() * plan.groups.size() * seeds);
  for (std::size_t p = 0; p < points.size(); ++p) {
    sweep.point_hashes.push_back(PlanString(points[p], "config_hash"));
    std::vector<bool> paper(plan.groups.size(), false);
    for (const std::size_t g : PlanIndices(points[p], "paper_mode_groups", plan.groups.size())) {
      paper[g] = true;
    }
    for (std::size_t g = 0; g < plan.groups.size(); ++g) {
      for (const std::uint64_t seed : plan.seeds) {
        RunSpec& run = plan.runs.emplace_back();
        run.index = plan.runs.size() - 1;
        run.scenario = plan.groups[g].scenario;
        run.controller = plan.groups[g].controller;
        run.seed = seed;
        run.grid_point = p;
        run.params.seed = seed;
        run.params.paper_mode = paper[g];
      }
    }
  }
  return sweep;
}

}  // namespace rotorlab::io
