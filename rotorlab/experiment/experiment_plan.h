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
#include <vector>

#include "rotorlab/sim/scenario.h"

namespace rotorlab {

struct RunSpec {
  std::size_t index = 0;
  std::string scenario;    // scenario label
  std::string controller;  // controller-variant label
  std::uint64_t seed = 1;
  ScenarioParams params;       // fully resolved, params.seed == seed
  std::size_t grid_point = 0;  // a sweep's grid point (experiment/sweep.h); 0 outside sweeps
};

struct RunGroup {
  std::string scenario;    // scenario label
  std::string controller;  // controller-variant label
};

struct ExperimentStudy {
  std::string name;                      // e.g. "paper-comparison"
  std::string title;                     // one line for the report
  std::vector<std::string> scenarios;    // labels, in order
  std::vector<std::string> controllers;  // labels, in order
  std::vector<std::size_t> groups;       // indices into ExperimentPlan::groups, scenario-major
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
};

}  // namespace rotorlab
