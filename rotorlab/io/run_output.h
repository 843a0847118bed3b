#pragma once
// The files of one run, as `rotorlab simulate` writes them: DIR/log.csv (docs/log-format.md),
// DIR/scenario.yaml (the resolved scenario) and DIR/summary.json (status, cost, what the run used
// for sensing, feasibility warnings and every metric). The CLI, the step API's users and the
// Python package all write them through here, so the three agree byte for byte.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::io {

struct RunOutputInfo {
  std::string scenario_file;    // what the user named ("scenarios/s1-paper.yaml", "s1-paper")
  std::string git = "unknown";  // `git describe` of the build, when the caller knows it
};

// summary.json's content; `metrics` holds ScoreRun's values (null where undefined).
nlohmann::json RunSummaryJson(const ScenarioParams& scenario, const SimResult& result,
                              const SimLog& log, const RunOutputInfo& info);

// Writes the three files into `dir` (created if missing), each atomically. Throws
// std::runtime_error naming the file on an I/O failure.
void WriteRunOutputs(const std::filesystem::path& dir, const ScenarioParams& scenario,
                     const SimResult& result, const SimLog& log, const RunOutputInfo& info);

}  // namespace rotorlab::io
