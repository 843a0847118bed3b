#pragma once
// The readers of an experiment folder's own files (docs/experiment-output.md), apart from the
// writers in experiment_writer.h: a run's result.json (what --resume, rotorlab merge and the MPI
// ranks read back) and a sweep's plan.json (what rotorlab merge rebuilds the summaries from).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "rotorlab/experiment/runner.h"
#include "rotorlab/experiment/sweep.h"

namespace rotorlab::io {

// The inverse of RunRecordToJson, exact to the bit (−0.0 and subnormals included). Extra top-level
// keys are ignored (result.json's config_hash and checksum among them). Throws std::runtime_error
// naming the field when one is missing or malformed, and naming the metric when one is unknown or
// missing (a result written by another version of rotorlab).
RunRecord RunRecordFromJson(const nlohmann::json& json);

// A result.json checked before it is trusted: `record` when the file parses, carries the checksum
// of its content (RunResultJson, experiment_writer.h) and `config_hash`, and reads back as a run
// record; otherwise `problem` says why not, in words that finish "<file>: <problem>" ("truncated
// or not JSON", "edited since it was written (checksum ...)", "from another configuration ...").
struct CheckedRunResult {
  std::optional<RunRecord> record;
  std::string problem;
};
CheckedRunResult ReadRunResult(const std::filesystem::path& file, const std::string& config_hash);

// The checksum result.json carries: ContentChecksum (output_folder.h) of the object without its
// "checksum" key, formatted as FormatJson (file_writer.h) writes it.
std::string RunResultChecksum(const nlohmann::json& result_without_checksum);

// Data rows of a CSV text: its lines after the header (a last line without '\n' counts).
std::size_t CsvDataRows(std::string_view text);

// Checks the `content` of the folder's file `name` against manifest.json's "files"
// (ResultFilesJson, or "plan.json": {checksum}): "" when it matches, else the problem in words that
// follow
// "<file>: " ("59 data rows, manifest.json records 123 (truncated or edited ...)", ...).
std::string CheckRecordedFile(const nlohmann::json& manifest, const std::string& name,
                              std::string_view content);

// The inverse of SweepPlanToJson: runs carry index, labels, seed, grid point and paper_mode; their
// other scenario parameters are defaults (a merge needs no more). Throws std::runtime_error naming
// the field when the file is malformed or inconsistent (counts that do not multiply out).
SweepPlan SweepPlanFromJson(const nlohmann::json& json);

}  // namespace rotorlab::io
