#pragma once
// The files of one run, as `rotorlab simulate` writes them: DIR/log.csv (docs/log-format.md),
// DIR/scenario.yaml (the resolved scenario) and DIR/summary.json (status, cost, what the run used
// for sensing, feasibility warnings and every metric). The CLI, the step API's users and the
// Python package all write them through here, so the three agree byte for byte. An open-loop
// replay (`rotorlab replay`, docs/replay.md) writes the same files; its summary.json names the
// command file instead of a controller and has no controller cost and no metrics.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::io {

// The command file of an open-loop replay.
struct ReplaySource {
  std::string commands_file;  // as the user named it
  std::size_t command_rows = 0;
};

struct RunOutputInfo {
  std::string scenario_file;    // what the user named ("scenarios/s1-paper.yaml", "s1-paper")
  std::string git = "unknown";  // `git describe` of the build, when the caller knows it
  std::optional<ReplaySource> replay;  // set for `rotorlab replay`
};

// summary.json's content; `metrics` holds ScoreRun's values (null where undefined).
nlohmann::json RunSummaryJson(const ScenarioParams& scenario, const SimResult& result,
                              const SimLog& log, const RunOutputInfo& info);

// The folder of one run (simulate, replay, the Python simulate with out=), opened for writing
// (io/output_folder.h): kind "simulate"; a folder that holds an earlier run of this kind is
// replaced file by file, anything else not made by rotorlab is refused (FolderRefused), and so is
// a folder holding one of `inputs` (the scenario file, the command file). Keep it open while the
// files are written.
std::unique_ptr<OutputFolder> OpenRunFolder(const std::filesystem::path& dir,
                                            const std::vector<std::filesystem::path>& inputs,
                                            const std::string& out_flag = "--out");

// Writes the three files into `dir` (created if missing), each atomically. Throws
// std::runtime_error naming the file on an I/O failure.
void WriteRunOutputs(const std::filesystem::path& dir, const ScenarioParams& scenario,
                     const SimResult& result, const SimLog& log, const RunOutputInfo& info);

}  // namespace rotorlab::io
