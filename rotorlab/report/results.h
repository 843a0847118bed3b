#pragma once
// Reading an experiment's output folder for the report (issue 6, docs/report.md): manifest.json,
// summary.json, summary.md, metrics.csv and, for the first seed of every group, the run folder's
// result.json, scenario.yaml, trace.csv and trace_window.csv (docs/experiment-output.md). The
// report draws only what these files say; nothing is simulated or recomputed here.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/sim/scenario.h"

namespace rotorlab::report {

// The folder cannot be reported on (a required file is missing or malformed): bad input. what() is
// one line naming the file and the reason.
class ReportInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A CSV file as written by io/ (header row, ',' separators, no quoting): fields kept as text, so
// that a figure's data file can repeat them character for character.
struct CsvTable {
  std::filesystem::path source;  // for error messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::optional<std::size_t> Find(std::string_view column) const;
  // Throws ReportInputError naming the file and the column when it is absent.
  std::size_t Require(std::string_view column) const;
};

// Throws ReportInputError naming `source` (and the line) for an empty text or a row whose field
// count differs from the header's.
CsvTable ParseCsv(std::string_view text, const std::filesystem::path& source);

// A field as a number: nullopt for an empty field (an undefined metric) or text that is not a
// number; nan / inf as written by io/ parse to their values.
std::optional<double> ParseNumber(std::string_view field);

// The run of a group that the figures show: its first seed.
struct GroupRun {
  std::string scenario;
  std::string controller;
  std::uint64_t seed = 0;
  std::filesystem::path dir;  // relative to the results folder; empty when no run folder has it
  std::string scenario_yaml;  // the resolved scenario as written; empty when absent
  std::optional<ScenarioParams> params;
  std::optional<CsvTable> trace;   // trace.csv
  std::optional<CsvTable> window;  // trace_window.csv
  // Why something above is missing, one sentence each (shown in the report's notes).
  std::vector<std::string> problems;
};

struct Results {
  std::filesystem::path dir;
  nlohmann::json manifest;
  nlohmann::json summary;
  std::string summary_md;
  CsvTable metrics;
  std::vector<std::uint64_t> seeds;  // summary.json "seeds"
  std::vector<GroupRun> groups;      // summary.json "groups" order

  const GroupRun* FindGroup(std::string_view scenario, std::string_view controller) const;
  // The summary.json entry of a group; nullptr when absent.
  const nlohmann::json* GroupSummary(std::string_view scenario, std::string_view controller) const;
  // The metrics.csv row of a run; nullptr when absent.
  const std::vector<std::string>* MetricsRow(std::string_view scenario, std::string_view controller,
                                             std::uint64_t seed) const;
};

// Reads the folder. manifest.json, summary.json, summary.md and metrics.csv are required (they
// exist once an experiment is complete); a group's run files are optional and a missing or
// unreadable one becomes an entry of GroupRun::problems. Throws ReportInputError otherwise.
Results ReadResults(const std::filesystem::path& dir);

}  // namespace rotorlab::report
