#pragma once
// What differs between the controllers of a study, besides the controller (issue 16;
// docs/experiment-output.md "comparability"): every key of the resolved scenario (its declarations
// walked as the scenario.yaml writer walks them, one dotted key per value) whose value is not the
// same for all of the study's controllers, plus
// the `effective.*` keys of what the run really uses once the presets and paper mode are applied
// (ResolveEstimation: the observer a `preset` gives, the state source, the plant's motor lag, the
// controller-side motor model), which the scenario's own keys do not show.

#include <map>
#include <optional>
#include <string>

#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/sim/scenario.h"

namespace rotorlab {

// The scenario as dotted key -> value text, as scenario.yaml writes it (strings unquoted):
// "airframe.mass_kg" -> "2.75", "disturbances[0].mean_mps2" -> "[0.5, -0.4, -0.6]",
// "controller.name" -> "dlsdf", "controller.x.k" -> "0.5", with the effective.* keys added and
// `seed` left out (runs of one group differ in it only). Any declared key, plugin kinds included.
std::map<std::string, std::string> FlattenScenario(const ScenarioParams& scenario);

// The number at a dotted key ("controller.x.lambda", "disturbances[0].start_s",
// "controller.position_p.0") of a resolved scenario's YAML (DumpScenarioYaml); nullopt when the
// key does not exist or is not a number.
std::optional<double> ScenarioNumberAt(const std::string& yaml, const std::string& key);

// Fills every study's `comparability` from the plan's runs (the first run of each group): the
// keys that differ between the study's controllers on some scenario of the study, in key order,
// with the values of the first such scenario.
void FillComparability(ExperimentPlan& plan);

}  // namespace rotorlab
