// `rotorlab tune EXPERIMENT --controller LABEL --param dotted.key=lo:hi ... --objective EXPR
//                [--method pio|sbplx|crs2|...] [--budget N] [--optimizer-seed N] [--seeds N]
//                [--holdout M] [--jobs N] [--set key=value]... --out DIR [--overwrite] [--quiet]`
// (issue 7; docs/tuning.md). Minimises EXPR over the box of the params for one controller label
// of the experiment, on every scenario it runs on and the tuning seeds, then runs the controller
// before and after on held-out seeds.
//
// Output folder (every file atomic):
//   manifest.json         code version, seeds, method, budget, params, objective, config hash
//   history.csv           every evaluation (rewritten after each batch: an interruption keeps it)
//   convergence.png/.svg  best-so-far against evaluations (gnuplot, from history.csv; the script
//                         convergence.gp stays beside them)
//   tuned.yaml            the tuned controller, a controller entry for experiments (`file:`)
//   experiment.yaml       the before/after comparison on the held-out seeds for `rotorlab run`,
//   scenarios/*.yaml        with the scenarios as the tuning resolved them
//   holdout.csv, holdout.md   objective and key metrics before and after on the held-out seeds
// Library work is in rotorlab/experiment/tuning.h; this file reads the inputs, resolves scenarios
// (config layer) and writes files.

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <ctime>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.h"
#include "commands.h"
#include "experiment_session.h"
#include "integer_options.h"
#include "rotorlab/config/builtin.h"
#include "rotorlab/config/comparability.h"
#include "rotorlab/config/experiment_reader.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/core/override_key.h"
#include "rotorlab/experiment/tuning.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/io/tuning_writer.h"
#include "rotorlab/optim/minimizer_registry.h"
#include "rotorlab/report/gnuplot.h"

namespace rotorlab::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitInterrupted = 130;
constexpr std::size_t kDefaultBudget = 200;
// The most held-out seeds (as the experiment reader's seed count).
constexpr int kMaxHoldout = 100000;

struct TuneOptions {
  std::string experiment;
  std::string controller;
  std::vector<std::string> params;
  std::string objective;
  std::string method = "pio";
  std::size_t budget = kDefaultBudget;
  std::uint64_t optimizer_seed = 1;
  std::optional<int> seeds;
  std::optional<int> holdout;
  int jobs = 0;
  std::vector<std::string> overrides;
  std::string out_dir;
  bool overwrite = false;
  bool quiet = false;
};

std::string JoinStrings(const std::vector<std::string>& items) {
  return fmt::format("{}", fmt::join(items, ", "));
}

// A YAML double-quoted scalar.
std::string Quote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// ---- reading the inputs ----

ExperimentDefinition LoadDefinition(const TuneOptions& opt) {
  ExperimentLoadOptions load;
  load.seed_count = opt.seeds;
  load.overrides = opt.overrides;
  if (!fs::exists(opt.experiment) && FindBuiltinExperiment(opt.experiment)) {
    return LoadBuiltinExperimentDefinition(opt.experiment, load);
  }
  return LoadExperimentDefinition(opt.experiment, load);
}

struct Problem {
  ExperimentDefinition definition;
  std::size_t controller = 0;              // index into definition.controllers
  std::vector<std::string> scenarios;      // labels
  std::vector<std::string> scenario_yaml;  // resolved, per label
  std::vector<std::uint64_t> tuning_seeds;
  std::vector<std::uint64_t> holdout_seeds;
  std::vector<TuningParam> params;
  std::vector<double> start;
  Objective objective;
};

// The candidate's scenarios: each resolved scenario with the overrides applied last.
CandidateResolver MakeResolver(const Problem& p) {
  return [&p](const std::vector<std::string>& overrides) {
    ResolvedCandidate out;
    try {
      for (std::size_t i = 0; i < p.scenarios.size(); ++i) {
        out.scenarios.push_back(
            ParseScenario(p.scenario_yaml[i], "tune:" + p.scenarios[i], overrides));
      }
    } catch (const ConfigError& e) {
      out.scenarios.clear();
      out.rejected = e.what();
    }
    return out;
  };
}

// "--set: KEY: REASON" (the scenario reader's form for an override) without its "--set: ".
std::string OverrideReason(const ConfigError& e) {
  const std::string what = e.what();
  const std::string prefix = "--set: ";
  return what.starts_with(prefix) ? what.substr(prefix.size()) : what;
}

// Every param's key must be accepted at the box centre, and each bound with the others at their
// centres; a key the scenario rejects is bad input, not a failed candidate.
void CheckParamsApply(const Problem& p, const std::vector<std::string>& texts) {
  std::vector<double> centre;
  for (const TuningParam& param : p.params) centre.push_back(0.5 * (param.lower + param.upper));
  auto apply = [&](const std::vector<double>& x) {
    const std::vector<std::string> overrides = CandidateOverrides(p.params, x);
    for (std::size_t i = 0; i < p.scenarios.size(); ++i) {
      ParseScenario(p.scenario_yaml[i], "tune:" + p.scenarios[i], overrides);
    }
  };
  try {
    apply(centre);
  } catch (const ConfigError& e) {
    // Blame the param whose key the reader names, else the first.
    std::size_t culprit = 0;
    for (std::size_t j = 0; j < p.params.size() && !e.key().empty(); ++j) {
      if (e.key().starts_with(p.params[j].key) || p.params[j].key.starts_with(e.key())) {
        culprit = j;
      }
    }
    throw BadInput(fmt::format("--param {}: {}", texts[culprit], OverrideReason(e)));
  }
  for (std::size_t i = 0; i < p.params.size(); ++i) {
    for (const bool upper : {false, true}) {
      std::vector<double> x = centre;
      x[i] = upper ? p.params[i].upper : p.params[i].lower;
      try {
        apply(x);
      } catch (const ConfigError& e) {
        throw BadInput(fmt::format("--param {}: at the {} bound {}: {}", texts[i],
                                   upper ? "upper" : "lower", x[i], OverrideReason(e)));
      }
    }
  }
}

Problem ReadProblem(const TuneOptions& opt) {
  if (opt.budget < 1) {
    throw ConfigError(ConfigError::Location{"--budget", 0, "budget"}, "0 must be at least 1");
  }
  if (opt.jobs < 0) {
    throw ConfigError(ConfigError::Location{"--jobs", 0, "jobs"},
                      fmt::format("{} must be at least 1 (0 = all cores)", opt.jobs));
  }
  CheckJobsMaximum(opt.jobs);
  if (opt.seeds && *opt.seeds < 1) {
    throw ConfigError(ConfigError::Location{"--seeds", 0, "seeds"},
                      fmt::format("{} must be at least 1", *opt.seeds));
  }
  if (opt.holdout && *opt.holdout < 1) {
    throw ConfigError(ConfigError::Location{"--holdout", 0, "holdout"},
                      fmt::format("{} must be at least 1", *opt.holdout));
  }
  const auto minimizer = MakeMinimizer(opt.method);
  if (!minimizer) {
    std::vector<std::string> names;
    for (const MinimizerInfo& m : MinimizerMethods()) names.emplace_back(m.name);
    throw BadInput(fmt::format("--method: unknown method '{}'; valid methods: {}", opt.method,
                               JoinStrings(names)));
  }

  Problem p;
  try {
    p.objective = Objective::Parse(opt.objective);
  } catch (const ObjectiveError& e) {
    throw BadInput(fmt::format("--objective: {}", e.what()));
  }
  if (opt.params.empty()) throw BadInput("--param: give at least one dotted.key=lo:hi");
  std::set<std::string> keys;
  for (const std::string& text : opt.params) {
    try {
      p.params.push_back(ParseTuningParam(text));
    } catch (const std::invalid_argument& e) {
      throw BadInput(fmt::format("--param {}", e.what()));
    }
    if (!keys.insert(p.params.back().key).second) {
      throw BadInput(
          fmt::format("--param '{}': the key {} is given twice", text, p.params.back().key));
    }
  }
  const std::size_t minimum = minimizer->MinimumBudget(p.params.size());
  if (opt.budget < minimum) {
    throw BadInput(fmt::format("--budget: {} is below the {} evaluations {} needs for {} {}",
                               opt.budget, minimum, opt.method, p.params.size(),
                               p.params.size() == 1 ? "parameter" : "parameters"));
  }

  p.definition = LoadDefinition(opt);
  const ExperimentPlan& plan = p.definition.plan;
  bool known = false;
  for (std::size_t i = 0; i < p.definition.controllers.size(); ++i) {
    if (p.definition.controllers[i].label == opt.controller) {
      p.controller = i;
      known = true;
    }
  }
  if (known) {
    for (const RunGroup& g : plan.groups) {
      if (g.controller != opt.controller) continue;
      for (const RunSpec& run : plan.runs) {
        if (run.scenario == g.scenario && run.controller == g.controller) {
          p.scenarios.push_back(g.scenario);
          p.scenario_yaml.push_back(DumpScenarioYaml(run.params));
          break;
        }
      }
    }
  }
  if (p.scenarios.empty()) {
    std::vector<std::string> labels;
    for (const ControllerDefinition& c : p.definition.controllers) labels.push_back(c.label);
    throw BadInput(fmt::format("--controller: '{}' is not a controller label of {}; labels: {}",
                               opt.controller, opt.experiment, JoinStrings(labels)));
  }

  p.tuning_seeds = plan.seeds;
  const std::uint64_t last = *std::max_element(plan.seeds.begin(), plan.seeds.end());
  const auto holdout = static_cast<std::uint64_t>(
      opt.holdout.value_or(static_cast<int>(std::min<std::size_t>(plan.seeds.size(), 100000))));
  if (last > std::numeric_limits<std::uint64_t>::max() - holdout) {
    throw BadInput(fmt::format("--holdout: {} seeds after seed {} pass 2^64-1", holdout, last));
  }
  for (std::uint64_t s = 1; s <= holdout; ++s) p.holdout_seeds.push_back(last + s);

  CheckParamsApply(p, opt.params);
  // Start at the gains the experiment gives when the box holds them, else at the box centre. PIO
  // and the local NLopt methods evaluate the start first, so they never end worse than it.
  for (const TuningParam& param : p.params) {
    const std::optional<double> v = ScenarioNumberAt(p.scenario_yaml.front(), param.key);
    p.start.push_back(
        v && *v >= param.lower && *v <= param.upper ? *v : 0.5 * (param.lower + param.upper));
  }
  return p;
}

// ---- writing the results ----

std::string TunedLabel(const std::string& label) {
  return label + "-tuned";
}

std::string TunedControllerYaml(const Problem& p, const TuneOptions& opt,
                                const TuningResult& result) {
  std::string out = fmt::format(
      "# rotorlab tune (docs/tuning.md): {} tuned with {} (optimizer seed {}, {} evaluations) for\n"
      "# {} on {} with seeds {}.\n"
      "# Use it as a controller entry of an experiment, {{file: tuned.yaml}}\n"
      "# (docs/experiment-format.md); the tuned values are the last overrides.\n",
      opt.controller, opt.method, opt.optimizer_seed, result.search.evaluations, p.objective.text(),
      JoinStrings(p.scenarios), fmt::join(p.tuning_seeds, ", "));
  out += fmt::format("label: {}\n", TunedLabel(opt.controller));
  const ControllerDefinition& def = p.definition.controllers[p.controller];
  if (def.controller) out += fmt::format("controller: {}\n", *def.controller);
  std::set<std::string> tuned;
  for (const TuningParam& param : p.params) tuned.insert(CanonicalOverrideKey(param.key));
  out += "set:\n";
  for (const std::string& o : def.set) {
    if (!tuned.contains(CanonicalOverrideKey(OverrideKeyOf(o)))) {
      out += fmt::format("  - {}\n", Quote(o));
    }
  }
  for (const std::string& o : result.best_overrides) out += fmt::format("  - {}\n", Quote(o));
  return out;
}

std::string ComparisonExperimentYaml(const Problem& p, const TuneOptions& opt,
                                     const TuningResult& result) {
  std::string out = fmt::format(
      "# rotorlab tune (docs/tuning.md): {} before and after tuning, on the held-out seeds.\n"
      "# `rotorlab run experiment.yaml --out DIR` reruns the runs of holdout.csv. scenarios/\n"
      "# holds each scenario as the tuning ran it (the experiment's overrides and --set applied,\n"
      "# the controller as the experiment defines it); the tuned label adds the tuned values.\n",
      opt.controller);
  out += "name: tune-holdout\n";
  out += fmt::format("description: {}\n",
                     Quote(fmt::format("{} before and after tuning ({}), held-out seeds",
                                       opt.controller, p.objective.text())));
  out += fmt::format("seeds: [{}]\n", fmt::join(p.holdout_seeds, ", "));
  out += fmt::format("baseline: {}\n", opt.controller);
  out += "scenarios:\n";
  for (const std::string& s : p.scenarios) {
    out += fmt::format("  - {{file: scenarios/{}.yaml, label: {}}}\n", s, s);
  }
  out += "controllers:\n";
  out += fmt::format("  - {{label: {}}}\n", opt.controller);
  std::vector<std::string> quoted;
  for (const std::string& o : result.best_overrides) quoted.push_back(Quote(o));
  out += fmt::format("  - {{label: {}, set: [{}]}}\n", TunedLabel(opt.controller),
                     JoinStrings(quoted));
  return out;
}

// The figure from history.csv on disk, by gnuplot; convergence.gp stays for the user. A missing
// or failing gnuplot is a warning, not an error: the numbers are all written.
void PlotConvergence(const fs::path& out, const Problem& p, const TuneOptions& opt,
                     const TuningResult& result) {
  const bool any_ok = std::any_of(result.history.begin(), result.history.end(),
                                  [](const TuningEvaluation& e) { return !e.score.failed; });
  if (!any_ok) {
    fmt::print(stderr, "rotorlab tune: warning: no convergence figure: every candidate failed\n");
    return;
  }
  const std::size_t n = p.params.size();
  const std::size_t objective_col = 3 + n, best_col = 4 + n, failed_col = 5 + n;
  bool positive = true;
  for (const TuningEvaluation& e : result.history) {
    positive = positive && (e.score.failed || e.score.objective > 0.0);
  }
  std::string title = fmt::format("rotorlab tune: {}, {} (seed {}): {}", opt.controller, opt.method,
                                  opt.optimizer_seed, p.objective.text());
  std::replace(title.begin(), title.end(), '"', '\'');
  const std::string plot = fmt::format(
      "plot 'history.csv' skip 1 using 1:(column({f}) == 0 ? column({o}) : 1/0) with points pt 7 "
      "ps 0.5 lc rgb '#9a9a9a' title 'candidate', \\\n"
      "     '' skip 1 using 1:(column({b}) < {p} ? column({b}) : 1/0) with steps lw 2 "
      "lc rgb '#1f5fa8' title 'best so far'\n",
      fmt::arg("f", failed_col), fmt::arg("o", objective_col), fmt::arg("b", best_col),
      fmt::arg("p", kFailurePenalty));
  std::string script = fmt::format(
      "# rotorlab tune: the convergence figure from history.csv (run `gnuplot convergence.gp` in\n"
      "# this folder). Failed candidates (objective >= {}) are not drawn.\n"
      "set datafile separator ','\n"
      "set title \"{}\" noenhanced\n"
      "set xlabel 'evaluation'\n"
      "set ylabel 'objective (tuning seeds)'\n"
      "set key top right\n"
      "set grid\n"
      "{}"
      "set terminal pngcairo size 900,560 noenhanced\n"
      "set output 'convergence.png.tmp'\n"
      "{}"
      "set terminal svg size 900,560 noenhanced\n"
      "set output 'convergence.svg.tmp'\n"
      "{}"
      "unset output\n",
      kFailurePenalty, title, positive ? "set logscale y\n" : "", plot, plot);
  io::WriteFileAtomic(out / "convergence.gp", script);

  // The report's gnuplot runner: its failure message carries gnuplot's first stderr lines.
  std::string failure;
  if (const std::optional<fs::path> gnuplot = report::FindProgram("gnuplot"); !gnuplot) {
    failure = "gnuplot not found on PATH (Debian package gnuplot-nox)";
  } else {
    try {
      for (const std::string& w : report::RunGnuplot(*gnuplot, out, {"convergence.gp"}, 1)) {
        fmt::print(stderr, "rotorlab tune: gnuplot: {}\n", w);
      }
    } catch (const report::ToolError& e) {
      failure = e.what();
    }
  }
  if (failure.empty() &&
      !(fs::exists(out / "convergence.png.tmp") && fs::exists(out / "convergence.svg.tmp"))) {
    failure = "gnuplot wrote no figure";
  }
  if (failure.empty()) {
    fs::rename(out / "convergence.png.tmp", out / "convergence.png");
    fs::rename(out / "convergence.svg.tmp", out / "convergence.svg");
    return;
  }
  std::error_code ec;
  fs::remove(out / "convergence.png.tmp", ec);
  fs::remove(out / "convergence.svg.tmp", ec);
  fmt::print(stderr,
             "rotorlab tune: warning: no convergence figure ({}); run `gnuplot convergence.gp` in "
             "{}\n",
             failure, out.string());
}

nlohmann::json ManifestJson(const Problem& p, const TuneOptions& opt, const std::string& started,
                            const std::string& status, int jobs) {
  nlohmann::json params = nlohmann::json::array();
  for (std::size_t i = 0; i < p.params.size(); ++i) {
    params.push_back({{"key", p.params[i].key},
                      {"lower", p.params[i].lower},
                      {"upper", p.params[i].upper},
                      {"start", p.start[i]}});
  }
  nlohmann::json manifest = {{"command", "tune"},
                             {"experiment", p.definition.plan.name},
                             {"source", opt.experiment},
                             {"config_hash", p.definition.plan.config_hash},
                             {"controller", opt.controller},
                             {"scenarios", p.scenarios},
                             {"method", opt.method},
                             {"budget", opt.budget},
                             {"optimizer_seed", opt.optimizer_seed},
                             {"objective", p.objective.text()},
                             {"failure_penalty", kFailurePenalty},
                             {"params", params},
                             {"tuning_seeds", p.tuning_seeds},
                             {"holdout_seeds", p.holdout_seeds},
                             {"overrides", opt.overrides},
                             {"jobs", jobs},
                             {"started_utc", started},
                             {"status", status}};
  manifest.update(BuildAndMachineJson());  // version, git, compiler, flags, machine
  return manifest;
}

int TuneCommand(const TuneOptions& opt) {
  Problem p;
  const fs::path out(opt.out_dir);
  try {
    p = ReadProblem(opt);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  } catch (const BadInput& e) {
    fmt::print(stderr, "{}\n", e.what());
    return kExitBadInput;
  }

  // The output folder, locked to the end (io/output_folder.h): never one rotorlab did not make
  // (a folder holding the user's experiment.yaml and scenarios/), never the experiment file's.
  io::FolderRequest request;
  request.kind = "tune";
  request.config_hash = p.definition.plan.config_hash;
  request.overwrite = opt.overwrite;
  if (fs::exists(opt.experiment)) request.inputs.emplace_back(opt.experiment);
  int exit_code = kExitOk;
  const std::unique_ptr<io::OutputFolder> folder =
      OpenOutputFolder("tune", exit_code, [&] { return io::OutputFolder::Open(out, request); });
  if (!folder) return exit_code;

  const int jobs = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency());
  const std::string started = UtcNow();
  try {
    io::WriteJsonAtomic(out / "manifest.json", ManifestJson(p, opt, started, "running", jobs));
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab tune: {}\n", e.what());
    return kExitFailure;
  }

  TuningSetup setup;
  setup.controller = opt.controller;
  setup.scenarios = p.scenarios;
  setup.resolve = MakeResolver(p);
  setup.jobs = jobs;
  setup.stop = &StopOnSignal::Flag();

  MinimizeOptions search;
  search.budget = opt.budget;
  search.seed = opt.optimizer_seed;
  search.start = p.start;

  const std::size_t report_every = std::max<std::size_t>(1, opt.budget / 20);
  std::size_t next_report = report_every;
  std::size_t evaluations_done = 0;
  const TuningProgress progress = [&](const std::vector<TuningEvaluation>& history) {
    evaluations_done = history.size();
    io::WriteFileAtomic(out / "history.csv", io::FormatHistoryCsv(p.params, p.objective, history));
    if (!opt.quiet && history.size() >= next_report) {
      while (next_report <= history.size()) next_report += report_every;
      fmt::print(stderr, "tune: {}/{} evaluations, best objective {:.6g}\n", history.size(),
                 opt.budget, history.back().best_so_far);
    }
  };

  StopOnSignal stop_on_signal;
  const auto restore = [&] { stop_on_signal.Restore(); };
  const auto minimizer = MakeMinimizer(opt.method);
  TuningResult result;
  HoldoutComparison holdout;
  try {
    result = Tune(setup, p.objective, p.params, p.tuning_seeds, *minimizer, search, progress);
    holdout = CompareOnHoldout(setup, p.objective, result.best_overrides, p.holdout_seeds);
  } catch (const TuningInterrupted&) {
    restore();
    nlohmann::json m = ManifestJson(p, opt, started, "interrupted", jobs);
    m["evaluations"] = evaluations_done;
    m["ended_utc"] = UtcNow();
    io::WriteJsonAtomic(out / "manifest.json", m);
    fmt::print(stderr, "rotorlab tune: interrupted after {} of {} evaluations; {} keeps them\n",
               evaluations_done, opt.budget, (out / "history.csv").string());
    return kExitInterrupted;
  } catch (const std::exception& e) {
    restore();
    io::WriteJsonAtomic(out / "manifest.json", ManifestJson(p, opt, started, "failed", jobs));
    fmt::print(stderr, "rotorlab tune: {}\n", e.what());
    return kExitFailure;
  }
  restore();

  try {
    io::WriteFileAtomic(out / "history.csv",
                        io::FormatHistoryCsv(p.params, p.objective, result.history));
    io::WriteFileAtomic(out / "tuned.yaml", TunedControllerYaml(p, opt, result));
    fs::create_directories(out / "scenarios");
    for (std::size_t i = 0; i < p.scenarios.size(); ++i) {
      io::WriteFileAtomic(out / "scenarios" / (p.scenarios[i] + ".yaml"), p.scenario_yaml[i]);
    }
    io::WriteFileAtomic(out / "experiment.yaml", ComparisonExperimentYaml(p, opt, result));
    io::WriteFileAtomic(out / "holdout.csv", io::FormatHoldoutCsv(p.objective, holdout));
    io::HoldoutReportInfo info;
    info.controller = opt.controller;
    info.method = opt.method;
    info.optimizer_seed = opt.optimizer_seed;
    info.evaluations = result.search.evaluations;
    info.tuning_seeds = p.tuning_seeds;
    info.tuned_overrides = result.best_overrides;
    io::WriteFileAtomic(out / "holdout.md", io::FormatHoldoutMarkdown(p.objective, holdout, info));
    PlotConvergence(out, p, opt, result);
    for (const char* f : {"convergence.png", "convergence.svg", "convergence.log"}) {
      if (fs::exists(out / f)) folder->NoteWritten(out / f);  // gnuplot wrote them
    }

    nlohmann::json m = ManifestJson(p, opt, started, "complete", jobs);
    m["evaluations"] = result.search.evaluations;
    m["stop_reason"] = result.search.stop_reason;
    std::size_t best_index = 0;
    for (const TuningEvaluation& e : result.history) {
      if (e.score.objective == result.best.objective) {
        best_index = e.index;
        break;
      }
    }
    m["best"] = {{"evaluation", best_index + 1},
                 {"objective", result.best.objective},
                 {"failed", result.best.failed},
                 {"overrides", result.best_overrides}};
    m["holdout"] = {{"before", holdout.before.score.objective},
                    {"after", holdout.after.score.objective},
                    {"before_failed", holdout.before.score.failed},
                    {"after_failed", holdout.after.score.failed}};
    m["ended_utc"] = UtcNow();
    io::WriteJsonAtomic(out / "manifest.json", m);
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab tune: {}\n", e.what());
    return kExitFailure;
  }
  if (result.best.failed) {
    fmt::print(stderr,
               "rotorlab tune: warning: every candidate failed ({}; docs/tuning.md, "
               "\"Failures\"); the files hold the search as it went\n",
               result.best.failure);
  }
  if (!opt.quiet) {
    fmt::print("{}: {} {:.6g} -> {:.6g} on held-out seeds {} ({} evaluations, {}) -> {}\n",
               opt.controller, p.objective.text(), holdout.before.score.objective,
               holdout.after.score.objective, fmt::join(p.holdout_seeds, ", "),
               result.search.evaluations, opt.method, (out / "holdout.md").string());
  }
  return kExitOk;
}

}  // namespace

void RegisterTune(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<TuneOptions>();
  auto* cmd = app.add_subcommand(
      "tune",
      "Tune a controller's gains over seeded scenarios (PIO or NLopt); compare on held-out seeds");
  cmd->add_option("experiment", opt->experiment,
                  "experiment YAML file (docs/experiment-format.md) or a built-in name")
      ->required();
  cmd->add_option("--controller", opt->controller, "the controller label of the experiment to tune")
      ->required();
  cmd->add_option("--param", opt->params,
                  "a tuned scenario key and its range: dotted.key=lo:hi (repeatable)")
      ->required();
  cmd->add_option("--objective", opt->objective,
                  "what to minimise, e.g. 'mean(ise_pos) + 0.5*cvar(chattering)' (docs/tuning.md)")
      ->required();
  cmd->add_option("--method", opt->method, "pio (default) or an NLopt method: sbplx, crs2, ...");
  AddDecimalOption(cmd, "--budget", opt->budget, "the most candidate evaluations (default 200)", 1,
                   kMaxTuningBudget);
  AddDecimalOption(cmd, "--optimizer-seed", opt->optimizer_seed,
                   "seed of the optimiser's random draws (default 1; not a scenario seed)", 0,
                   MaxOf<std::uint64_t>());
  AddDecimalOption(cmd, "--seeds", opt->seeds, "tune on seeds 1..N instead of the experiment's", 1,
                   MaxOf<int>());
  AddDecimalOption(cmd, "--holdout", opt->holdout,
                   "held-out seeds after the last tuning seed (default: as many as tuning seeds)",
                   1, kMaxHoldout);
  AddDecimalOption(cmd, "--jobs", opt->jobs, "worker threads (default: all cores)", 0,
                   MaxOf<int>());
  cmd->add_option("--set", opt->overrides,
                  "override a scenario key in every run: dotted.key=value (repeatable)");
  cmd->add_option("--out", opt->out_dir, "output directory")->required();
  cmd->add_flag("--overwrite", opt->overwrite, "replace a tuning result already in DIR");
  cmd->add_flag("--quiet", opt->quiet, "no progress output");
  cmd->callback([opt, &exit_code] { exit_code = TuneCommand(*opt); });
}

}  // namespace rotorlab::cli
