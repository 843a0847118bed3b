#include "rotorlab/report/results.h"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>

#include "rotorlab/config/config_error.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/io/run_record_reader.h"

namespace rotorlab::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::optional<std::string> ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return text.str();
}

std::string RequireText(const fs::path& dir, const char* name, std::string_view why) {
  const fs::path path = dir / name;
  std::optional<std::string> text = ReadText(path);
  if (!text) throw ReportInputError(fmt::format("{}: cannot read ({})", path.string(), why));
  return std::move(*text);
}

json RequireJson(const fs::path& dir, const char* name, std::string_view why) {
  const fs::path path = dir / name;
  const std::string text = RequireText(dir, name, why);
  try {
    json value = json::parse(text);
    if (!value.is_object())
      throw ReportInputError(fmt::format("{}: not a JSON object", path.string()));
    return value;
  } catch (const json::parse_error& e) {
    throw ReportInputError(fmt::format("{}: invalid JSON: {}", path.string(), e.what()));
  }
}

std::vector<std::string> SplitFields(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.emplace_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// The run folders of the first seed, keyed by (scenario, controller) from their result.json: the
// labels are in the file, so the report need not repeat the CLI's label-to-folder mapping.
std::map<std::pair<std::string, std::string>, fs::path> FindRunFolders(const fs::path& dir,
                                                                       std::uint64_t seed) {
  std::map<std::pair<std::string, std::string>, fs::path> out;
  const fs::path runs = dir / "runs";
  std::error_code ec;
  if (!fs::is_directory(runs, ec)) return out;
  const std::string seed_dir = fmt::format("seed-{}", seed);
  for (const auto& scenario : fs::directory_iterator(runs, ec)) {
    if (!scenario.is_directory()) continue;
    for (const auto& controller : fs::directory_iterator(scenario.path(), ec)) {
      const fs::path run = controller.path() / seed_dir;
      const std::optional<std::string> text = ReadText(run / "result.json");
      if (!text) continue;
      try {
        const json record = json::parse(*text);
        out[{record.at("scenario").get<std::string>(),
             record.at("controller").get<std::string>()}] = fs::relative(run, dir);
      } catch (const std::exception&) {
        continue;  // not a result this report can attribute; the group reports it missing
      }
    }
  }
  return out;
}

void ReadGroupFiles(const fs::path& dir, GroupRun& group) {
  const fs::path run = dir / group.dir;
  if (std::optional<std::string> yaml = ReadText(run / "scenario.yaml")) {
    group.scenario_yaml = std::move(*yaml);
    try {
      group.params = ParseScenario(group.scenario_yaml, (run / "scenario.yaml").string());
    } catch (const ConfigError& e) {
      group.problems.push_back(fmt::format("its scenario.yaml does not read back: {}", e.what()));
    }
  } else {
    group.problems.push_back(fmt::format("{} is missing", (group.dir / "scenario.yaml").string()));
  }
  const auto table = [&](const char* name, std::optional<CsvTable>& out) {
    std::optional<std::string> text = ReadText(run / name);
    if (!text) {
      group.problems.push_back(
          fmt::format("{} is missing (a run written by an older rotorlab, or resumed from one)",
                      (group.dir / name).string()));
      return;
    }
    try {
      out = ParseCsv(*text, group.dir / name);
    } catch (const ReportInputError& e) {
      group.problems.push_back(e.what());
    }
  };
  table("trace.csv", group.trace);
  table("trace_window.csv", group.window);
}

}  // namespace

std::optional<std::size_t> CsvTable::Find(std::string_view column) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == column) return i;
  }
  return std::nullopt;
}

std::size_t CsvTable::Require(std::string_view column) const {
  if (const std::optional<std::size_t> i = Find(column)) return *i;
  throw ReportInputError(fmt::format("{}: no column '{}'", source.string(), column));
}

CsvTable ParseCsv(std::string_view text, const std::filesystem::path& source) {
  CsvTable table;
  table.source = source;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> fields = SplitFields(line);
    if (table.header.empty()) {
      table.header = std::move(fields);
    } else if (fields.size() != table.header.size()) {
      throw ReportInputError(fmt::format("{}:{}: {} fields, the header has {}", source.string(),
                                         line_no, fields.size(), table.header.size()));
    } else {
      table.rows.push_back(std::move(fields));
    }
  }
  if (table.header.empty()) throw ReportInputError(fmt::format("{}: empty file", source.string()));
  return table;
}

std::optional<double> ParseNumber(std::string_view field) {
  if (field.empty()) return std::nullopt;
  double value = 0.0;
  const char* begin = field.data();
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

const GroupRun* Results::FindGroup(std::string_view scenario, std::string_view controller) const {
  for (const GroupRun& g : groups) {
    if (g.scenario == scenario && g.controller == controller) return &g;
  }
  return nullptr;
}

const nlohmann::json* Results::GroupSummary(std::string_view scenario,
                                            std::string_view controller) const {
  for (const json& g : summary["groups"]) {
    if (g.value("scenario", "") == scenario && g.value("controller", "") == controller) return &g;
  }
  return nullptr;
}

const std::vector<std::string>* Results::MetricsRow(std::string_view scenario,
                                                    std::string_view controller,
                                                    std::uint64_t seed) const {
  const std::optional<std::size_t> s = metrics.Find("scenario");
  const std::optional<std::size_t> c = metrics.Find("controller");
  const std::optional<std::size_t> k = metrics.Find("seed");
  if (!s || !c || !k) return nullptr;
  const std::string seed_text = fmt::format("{}", seed);
  for (const std::vector<std::string>& row : metrics.rows) {
    if (row[*s] == scenario && row[*c] == controller && row[*k] == seed_text) return &row;
  }
  return nullptr;
}

Results ReadResults(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw ReportInputError(fmt::format("{}: not a folder", dir.string()));
  }
  constexpr std::string_view kIncomplete =
      "written when every run of an experiment has finished; complete it with --resume";
  Results r;
  r.dir = dir;
  r.manifest = RequireJson(dir, "manifest.json", "not an experiment's output folder");
  r.summary = RequireJson(dir, "summary.json", kIncomplete);
  r.summary_md = RequireText(dir, "summary.md", kIncomplete);
  const std::string metrics_text = RequireText(dir, "metrics.csv", kIncomplete);
  r.metrics = ParseCsv(metrics_text, dir / "metrics.csv");
  for (const char* column : {"scenario", "controller", "seed"}) r.metrics.Require(column);

  const fs::path summary_path = dir / "summary.json";
  const auto bad_summary = [&](std::string_view what) {
    return ReportInputError(fmt::format("{}: {}", summary_path.string(), what));
  };
  if (!r.summary.contains("seeds") || !r.summary["seeds"].is_array() ||
      r.summary["seeds"].empty()) {
    throw bad_summary("'seeds' must be a non-empty array");
  }
  for (const json& s : r.summary["seeds"]) {
    if (!s.is_number_unsigned()) throw bad_summary("'seeds' must hold non-negative integers");
    r.seeds.push_back(s.get<std::uint64_t>());
  }
  for (const char* key : {"groups", "studies"}) {
    if (!r.summary.contains(key) || !r.summary[key].is_array()) {
      throw bad_summary(fmt::format("'{}' must be an array", key));
    }
  }

  // The files as the experiment wrote them: manifest.json records metrics.csv's row count and the
  // checksums (io/run_record_reader.h); a truncated or edited file is refused, naming it.
  const std::pair<const char*, std::string> recorded[] = {
      {"metrics.csv", metrics_text},
      {"summary.json", RequireText(dir, "summary.json", kIncomplete)},
      {"summary.md", r.summary_md}};
  for (const auto& [name, text] : recorded) {
    const std::string problem = io::CheckRecordedFile(r.manifest, name, text);
    if (!problem.empty()) {
      throw ReportInputError(fmt::format("{}: {}", (dir / name).string(), problem));
    }
  }

  const auto folders = FindRunFolders(dir, r.seeds.front());
  for (const json& g : r.summary["groups"]) {
    if (!g.is_object() || !g.contains("scenario") || !g.contains("controller") ||
        !g["scenario"].is_string() || !g["controller"].is_string()) {
      throw bad_summary("every entry of 'groups' needs 'scenario' and 'controller' labels");
    }
    GroupRun group;
    group.scenario = g["scenario"].get<std::string>();
    group.controller = g["controller"].get<std::string>();
    group.seed = r.seeds.front();
    const auto it = folders.find({group.scenario, group.controller});
    if (it == folders.end()) {
      group.problems.push_back(fmt::format("no run folder holds seed {}", group.seed));
    } else {
      group.dir = it->second;
      ReadGroupFiles(dir, group);
    }
    r.groups.push_back(std::move(group));
  }
  return r;
}

}  // namespace rotorlab::report
