#include "study_tuning.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_support.h"
#include "rotorlab/config/comparability.h"
#include "rotorlab/config/config_error.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/experiment/tuning.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/tuning_writer.h"
#include "rotorlab/optim/minimizer_registry.h"

namespace rotorlab::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kTuneInterrupted = 130;

// A YAML double-quoted scalar.
std::string TunedQuoteYaml(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string TunedKeyOf(std::string_view override_text) {
  return std::string(override_text.substr(0, override_text.find('=')));
}

// The group's scenario as the experiment resolved it, per scenario label of the study.
struct TunedStudyProblem {
  std::vector<std::string> scenarios;
  std::vector<std::string> yaml;
};

TunedStudyProblem TunedStudyProblemOf(const ExperimentPlan& plan, const ExperimentStudy& study,
                                      const std::string& label) {
  TunedStudyProblem p;
  for (const std::string& scenario : study.scenarios) {
    for (const RunSpec& run : plan.runs) {
      if (run.scenario == scenario && run.controller == label) {
        p.scenarios.push_back(scenario);
        p.yaml.push_back(DumpScenarioYaml(run.params));
        break;
      }
    }
  }
  return p;
}

std::string ControllerFileYaml(const StudyTuning& t, const TunedController& c,
                               const ExperimentStudy& study) {
  std::string out = fmt::format(
      "# rotorlab {} (docs/experiment-format.md \"Tuned studies\"): {} tuned with {} (optimizer "
      "seed {}, {} evaluations) for\n# {} on {} with the training seeds {}.\n"
      "# A controller file: use it in an experiment as {{file: {}.yaml}}.\n",
      study.name, c.label, t.method, t.optimizer_seed, c.evaluations, t.objective,
      fmt::join(study.scenarios, ", "), fmt::join(t.seeds, ", "), c.label);
  out += fmt::format("label: {}\n", c.label);
  if (c.controller) out += fmt::format("controller: {}\n", *c.controller);
  std::set<std::string> tuned_keys;
  for (const std::string& o : c.tuned) tuned_keys.insert(TunedKeyOf(o));
  out += "set:\n";
  for (const std::string& o : c.entry_set) {
    if (!tuned_keys.contains(TunedKeyOf(o))) out += fmt::format("  - {}\n", TunedQuoteYaml(o));
  }
  for (const std::string& o : c.tuned) out += fmt::format("  - {}\n", TunedQuoteYaml(o));
  return out;
}

nlohmann::json TuningFileJson(const ExperimentPlan& plan) {
  nlohmann::json studies = nlohmann::json::object();
  for (const ExperimentStudy& study : plan.studies) {
    if (!study.tuning) continue;
    nlohmann::json controllers = nlohmann::json::object();
    for (const TunedController& c : study.tuning->controllers) {
      controllers[c.label] = {
          {"tuned", c.tuned},
          {"objective_start",
           c.objective_start ? nlohmann::json(*c.objective_start) : nlohmann::json(nullptr)},
          {"objective_best",
           c.objective_best ? nlohmann::json(*c.objective_best) : nlohmann::json(nullptr)},
          {"evaluations", c.evaluations}};
    }
    studies[study.name] = {{"controllers", std::move(controllers)}};
  }
  return {{"format", "rotorlab-tuning-1"},
          {"config_hash", plan.config_hash},
          {"studies", std::move(studies)}};
}

// Reads back tuning.json of the same configuration; false when absent or of another one.
bool ReadBackTuning(ExperimentPlan& plan, const fs::path& file) {
  if (!fs::exists(file)) return false;
  const nlohmann::json j = io::ReadJsonFile(file);
  if (j.value("config_hash", "") != plan.config_hash || !j.contains("studies")) return false;
  for (ExperimentStudy& study : plan.studies) {
    if (!study.tuning) continue;
    const nlohmann::json& s = j["studies"].value(study.name, nlohmann::json::object());
    if (!s.contains("controllers")) return false;
    for (TunedController& c : study.tuning->controllers) {
      if (!s["controllers"].contains(c.label)) return false;
      const nlohmann::json& e = s["controllers"][c.label];
      c.tuned = e.value("tuned", std::vector<std::string>{});
      if (e.contains("objective_start") && e["objective_start"].is_number()) {
        c.objective_start = e["objective_start"].get<double>();
      }
      if (e.contains("objective_best") && e["objective_best"].is_number()) {
        c.objective_best = e["objective_best"].get<double>();
      }
      c.evaluations = e.value("evaluations", std::size_t{0});
    }
  }
  return true;
}

// Every run of a tuned label gets its tuned values (after everything else, as the last --set).
void ApplyTuned(ExperimentPlan& plan) {
  for (ExperimentStudy& study : plan.studies) {
    if (!study.tuning) continue;
    for (const TunedController& c : study.tuning->controllers) {
      for (RunSpec& run : plan.runs) {
        if (run.controller != c.label) continue;
        run.params = ParseScenario(DumpScenarioYaml(run.params), "tuned:" + c.label, c.tuned);
      }
    }
    study.tuning->done = true;
  }
  FillComparability(plan);
}

}  // namespace

bool HasTunedStudies(const ExperimentPlan& plan) {
  for (const ExperimentStudy& s : plan.studies) {
    if (s.tuning) return true;
  }
  return false;
}

int TuneStudies(ExperimentPlan& plan, const fs::path& out, int jobs, bool quiet, bool resume) {
  const fs::path dir = out / "tuned";
  try {
    if (resume && ReadBackTuning(plan, dir / "tuning.json")) {
      ApplyTuned(plan);
      if (!quiet)
        fmt::print(stderr, "{}: tuned values read back from {}\n", plan.name, dir.string());
      return 0;
    }
    fs::create_directories(dir);
    StopOnSignal stop_on_signal;
    for (ExperimentStudy& study : plan.studies) {
      if (!study.tuning) continue;
      StudyTuning& t = *study.tuning;
      const Objective objective = Objective::Parse(t.objective);
      const auto minimizer = MakeMinimizer(t.method);
      for (TunedController& c : t.controllers) {
        std::vector<TuningParam> params;
        for (const std::string& text : c.params) params.push_back(ParseTuningParam(text));
        const TunedStudyProblem problem = TunedStudyProblemOf(plan, study, c.label);
        TuningSetup setup;
        setup.controller = c.label;
        setup.scenarios = problem.scenarios;
        setup.resolve = [&problem](const std::vector<std::string>& overrides) {
          ResolvedCandidate r;
          try {
            for (std::size_t i = 0; i < problem.scenarios.size(); ++i) {
              r.scenarios.push_back(
                  ParseScenario(problem.yaml[i], "tune:" + problem.scenarios[i], overrides));
            }
          } catch (const ConfigError& e) {
            r.scenarios.clear();
            r.rejected = e.what();
          }
          return r;
        };
        setup.jobs = jobs;
        setup.stop = &StopOnSignal::Flag();
        MinimizeOptions options;
        options.budget = t.budget;
        options.seed = t.optimizer_seed;
        options.start = c.start;
        const TuningResult result = Tune(setup, objective, params, t.seeds, *minimizer, options);
        c.tuned = result.best_overrides;
        c.evaluations = result.search.evaluations;
        if (!result.best.failed) c.objective_best = result.best.objective;
        if (!result.history.empty() && !result.history.front().score.failed) {
          c.objective_start = result.history.front().score.objective;
        }
        io::WriteFileAtomic(dir / (c.label + "-history.csv"),
                            io::FormatHistoryCsv(params, objective, result.history));
        io::WriteFileAtomic(dir / (c.label + ".yaml"), ControllerFileYaml(t, c, study));
        if (!quiet) {
          fmt::print(stderr, "{}: tuned {} ({} evaluations, {}): {} -> {} on seeds {}\n",
                     study.name, c.label, c.evaluations, t.method,
                     c.objective_start ? fmt::format("{:.4g}", *c.objective_start) : "failed",
                     c.objective_best ? fmt::format("{:.4g}", *c.objective_best) : "failed",
                     fmt::join(t.seeds, ", "));
        }
      }
    }
    stop_on_signal.Restore();
    ApplyTuned(plan);
    io::WriteJsonAtomic(dir / "tuning.json", TuningFileJson(plan));
  } catch (const TuningInterrupted&) {
    fmt::print(stderr, "rotorlab {}: interrupted while tuning; rerun with --resume\n", plan.name);
    return kTuneInterrupted;
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: tuning: {}\n", plan.name, e.what());
    return 1;
  }
  return 0;
}

}  // namespace rotorlab::cli
