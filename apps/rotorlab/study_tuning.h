#pragma once
// The tuning phase of an experiment with tuned studies (docs/experiment-format.md "Tuned
// studies"): before any run, every tuned controller label is tuned on its study's scenarios and
// training seeds with the study's objective, method, budget and optimizer seed (the search of
// `rotorlab tune`, experiment/tuning.h), its tuned values are applied to every run of the label,
// and the results are written to DIR/tuned/:
//   tuned/<label>.yaml           the tuned controller as a controller file ({file: ...} entry)
//   tuned/<label>-history.csv    every evaluation of its search (docs/tuning.md history.csv)
//   tuned/tuning.json            the tuned values, objectives and evaluations, with the config hash
// With --resume and a tuning.json of the same config hash the tuned values are read back instead
// of searched again (the search is deterministic: the same values either way).

#include <filesystem>

#include "rotorlab/experiment/experiment_plan.h"

namespace rotorlab::cli {

bool HasTunedStudies(const ExperimentPlan& plan);

// Returns an exit code: 0, 1 (I/O or a search that failed), 130 (interrupted). Prints its own
// message; progress lines on stderr unless quiet.
int TuneStudies(ExperimentPlan& plan, const std::filesystem::path& out, int jobs, bool quiet,
                bool resume);

}  // namespace rotorlab::cli
