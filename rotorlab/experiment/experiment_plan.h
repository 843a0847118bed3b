#pragma once
// An experiment, expanded into runs (spec §15; issue "paired experiments"). The config layer
// builds it from an experiment file (docs/experiment-format.md); the runner executes it; the
// summary and the writers read it. No I/O here.
//
// A plan is a list of groups (scenario label x controller-variant label, unique), each run once
// per seed, and one or more studies: named views (scenarios x controllers of one table of the
// report) over those groups. A group that two studies share runs once.
//
// Pairing: every run of a given (scenario, seed) uses the same scenario seed whatever the
// controller variant, so every controller sees the identical disturbance and sensor-noise
// realisation (each random stream is derived from the seed alone, sensors/README.md).
//
// Order: runs are group-major (groups in order of first appearance), then seed; `index` is the
// position in that order and the row order of metrics.csv.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rotorlab/sim/scenario.h"

namespace rotorlab {

// Made by AddRun (below), the one place a plan's runs are built.
struct RunSpec {
  std::size_t index = 0;
  std::string scenario;        // scenario label
  std::string controller;      // controller-variant label
  ScenarioParams params;       // fully resolved; params.seed is the run's seed (stored once)
  std::size_t grid_point = 0;  // a sweep's grid point (experiment/sweep.h); 0 outside sweeps

  std::uint64_t seed() const { return params.seed; }
};

struct RunGroup {
  std::string scenario;    // scenario label
  std::string controller;  // controller-variant label
};

// A study whose controllers are the cells of a full factorial design (docs/experiment-format.md,
// "Factorial designs"): every combination of the factors' levels is exactly one controller label
// of the study. The findings then add each factor's main effect and, with a gain, the share of the
// gain from one cell to another that each factor explains (experiment/findings.h).
struct DesignFactor {
  std::string name;                 // e.g. "observer"
  std::vector<std::string> levels;  // e.g. {"none", "LESO"}; the first is the reference level
};

struct FactorialDesign {
  std::vector<DesignFactor> factors;
  // For each controller label of the study, in the study's order: its level index per factor.
  std::vector<std::vector<std::size_t>> cells;
  // The gain the attribution splits: from one cell (controller label) to another; both absent
  // when the design declares no gain.
  std::optional<std::string> gain_from;
  std::optional<std::string> gain_to;
};

// One resolved scenario key whose value differs between a study's controllers (docs/
// experiment-output.md "comparability"): the dotted key and, per controller label in the study's
// order, the value as the resolved scenario writes it (nullopt where the key does not exist for
// that controller, e.g. a gain of another controller family).
struct ComparabilityRow {
  std::string key;
  std::vector<std::optional<std::string>> values;
};

// A study whose controllers are tuned before the experiment runs (docs/experiment-format.md
// "Tuned studies"): each listed controller label is tuned with the same objective, method, budget
// and optimizer seed on the training seeds (disjoint from the experiment's seeds, which are then
// held out), and every run of that label uses the tuned values (experiment/tuning.h; the CLI runs
// the search, apps/rotorlab/study_tuning.cc).
struct TunedController {
  std::string label;
  std::optional<std::string> controller;  // the entry's controller name (for tuned/LABEL.yaml)
  std::vector<std::string> entry_set;     // the entry's own overrides, before the tuned values
  std::vector<std::string> params;        // "dotted.key=lo:hi", as `rotorlab tune --param`
  std::vector<double> start;  // the experiment's own value of each key (box centre outside)
  // Filled once tuned: the best overrides ("key=value"), the objective on the training seeds at the
  // start point and at the best point, and the evaluations used.
  std::vector<std::string> tuned;
  std::optional<double> objective_start;
  std::optional<double> objective_best;
  std::size_t evaluations = 0;
};

struct StudyTuning {
  std::string objective;  // an experiment/tuning.h objective expression
  std::string method = "pio";
  std::size_t budget = 0;
  std::uint64_t optimizer_seed = 1;
  std::vector<std::uint64_t> seeds;  // training seeds
  std::vector<TunedController> controllers;
  bool done = false;  // the tuned values are applied to the runs
};

struct ExperimentStudy {
  std::string name;                      // e.g. "paper-comparison"
  std::string title;                     // one line for the report
  std::vector<std::string> scenarios;    // labels, in order
  std::vector<std::string> controllers;  // labels, in order
  std::vector<std::size_t> groups;       // indices into ExperimentPlan::groups, scenario-major
  std::optional<FactorialDesign> design;
  std::optional<StudyTuning> tuning;
  // Filled by the config layer from the runs (config/comparability.h); empty when every
  // controller of the study runs the same resolved scenario but for its controller.
  std::vector<ComparabilityRow> comparability;
};

struct ExperimentPlan {
  std::string name;
  std::string description;
  std::vector<std::uint64_t> seeds;  // in order, unique
  // Controller label the paired differences are taken against, on the same scenario and seeds
  // (a group is compared when the baseline ran on its scenario).
  std::optional<std::string> baseline;
  std::vector<RunGroup> groups;          // unique, in order of first appearance
  std::vector<ExperimentStudy> studies;  // at least one
  std::vector<RunSpec> runs;             // groups.size() * seeds.size(), group-major
  // Identifies the resolved runs (every run's resolved scenario text and labels); --resume only
  // reuses results written under the same hash.
  std::string config_hash;
  // False for a plan rebuilt without its scenarios (a sweep's plan.json, `rotorlab merge`): the
  // runs' params are then defaults, and nothing may be read from them.
  bool params_resolved = true;
};

// Appends run plan.runs.size(): (scenario, controller) flown with `params` on `seed`, which it
// stores as params.seed. Used by the experiment reader, the tuner and a sweep's plan.json reader.
inline RunSpec& AddRun(ExperimentPlan& plan, std::string scenario, std::string controller,
                       ScenarioParams params, std::uint64_t seed, std::size_t grid_point = 0) {
  RunSpec& run = plan.runs.emplace_back();
  run.index = plan.runs.size() - 1;
  run.scenario = std::move(scenario);
  run.controller = std::move(controller);
  run.params = std::move(params);
  run.params.seed = seed;
  run.grid_point = grid_point;
  return run;
}

}  // namespace rotorlab
