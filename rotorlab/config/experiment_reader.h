#pragma once
// Experiment files: YAML text -> ExperimentPlan (docs/experiment-format.md; spec §15-§16 for the
// built-in `reproduce`). An experiment names scenarios (built-in or files) and controller variants
// (a controller name plus overrides), in one study or several; the reader expands them into
// groups and seeded runs, resolves and validates every run's scenario, and hashes the result.
// Like the scenario reader it is strict and throws a ConfigError naming the experiment file, the
// line and the entry ("exp.yaml:7: controllers[1].set[0]: ..."), with the scenario reader's
// message inside when a run's scenario is the problem.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/config/config_error.h"
#include "rotorlab/experiment/experiment_plan.h"

namespace rotorlab {

// A controller label as the experiment defines it (docs/experiment-format.md, "Controller
// entries"): the controller it resets to (absent: the scenario's own) and its overrides in order,
// a `file:` entry's contents read in. `rotorlab tune` writes its tuned controller from this.
struct ControllerDefinition {
  std::string label;
  std::optional<std::string> controller;
  std::vector<std::string> set;  // "dotted.key=value"
};

// What the command line (or the Python module's run_experiment) adds to an experiment file.
// The most runs one experiment (or one sweep, over all its grid points) may expand to: every run
// holds its fully resolved scenario in memory from the start (issue 18, docs/experiment-format.md).
inline constexpr std::size_t kMaxExperimentRuns = 1000000;

struct ExperimentLoadOptions {
  std::optional<int> seed_count;  // --seeds N: replaces the file's seeds with 1..N (N >= 1)
  // Replaces the file's seeds with these (unique, each >= 1); errors name the source "seeds".
  // Python's run_experiment(seeds=[...]). Not together with seed_count.
  std::optional<std::vector<std::uint64_t>> seeds;
  std::vector<std::string> overrides;  // --set: applied to every run after the file's own
  // Extra controller labels, appended to every study's controllers (Python's
  // run_experiment(controllers=...)); each label must be new to the experiment and each
  // controller a registered name. Errors name the source "controllers" and the label.
  std::vector<ControllerDefinition> extra_controllers;
};

// The expanded plan and the definitions of its controller labels (in label order).
struct ExperimentDefinition {
  ExperimentPlan plan;
  std::vector<ControllerDefinition> controllers;
};

// Reads and expands an experiment file; scenario files it names are relative to its folder.
ExperimentPlan LoadExperimentFile(const std::filesystem::path& path,
                                  const ExperimentLoadOptions& options = {});

// The same from text; `source_name` is the file name used in error messages and `base_dir` the
// folder `file:` entries are relative to.
ExperimentPlan ParseExperiment(std::string_view yaml_text, std::string_view source_name,
                               const std::filesystem::path& base_dir,
                               const ExperimentLoadOptions& options = {});

// A built-in experiment (builtin.h, `experiments/NAME.yaml`); an unknown name is a ConfigError
// that lists the valid ones.
ExperimentPlan LoadBuiltinExperiment(std::string_view name,
                                     const ExperimentLoadOptions& options = {});

// The same three, with the controller definitions.
ExperimentDefinition LoadExperimentDefinition(const std::filesystem::path& path,
                                              const ExperimentLoadOptions& options = {});
ExperimentDefinition ParseExperimentDefinition(std::string_view yaml_text,
                                               std::string_view source_name,
                                               const std::filesystem::path& base_dir,
                                               const ExperimentLoadOptions& options = {});
ExperimentDefinition LoadBuiltinExperimentDefinition(std::string_view name,
                                                     const ExperimentLoadOptions& options = {});

// The keys each part of an experiment file accepts, as the reader's "valid keys" messages list
// them; tests/config/experiment_reader_test.cc checks docs/experiment-format.md names them all.
struct ExperimentKeySection {
  std::string_view section;  // "top level", "seeds", "a scenario entry", ...
  std::span<const std::string_view> keys;
};
std::span<const ExperimentKeySection> ExperimentFileKeys();

}  // namespace rotorlab
