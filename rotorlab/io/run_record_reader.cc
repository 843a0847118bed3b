#include "rotorlab/io/run_record_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/metrics/run_metrics.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::io {
namespace {

using nlohmann::json;

// ------------------------------------------------------------------ JSON reading

[[noreturn]] void Fail(std::string_view what) {
  throw std::runtime_error(fmt::format("run result: {}", what));
}

const json& Field(const json& object, std::string_view key, std::string_view path = {}) {
  const auto it = object.find(key);
  if (it == object.end()) Fail(fmt::format("missing field '{}{}'", path, key));
  return *it;
}

std::string GetString(const json& object, std::string_view key) {
  const json& value = Field(object, key);
  if (!value.is_string()) Fail(fmt::format("field '{}' must be a string", key));
  return value.get<std::string>();
}

// Any JSON number: a double written as "3.0" parses back as a float, but a hand-edited "3" must
// not be rejected for being an integer. Non-finite values cannot come from a JSON text; a json
// value built in memory could carry one.
double GetDouble(const json& object, std::string_view key, std::string_view path = {}) {
  const json& value = Field(object, key, path);
  if (!value.is_number()) Fail(fmt::format("field '{}{}' must be a number", path, key));
  const double d = value.get<double>();
  if (!std::isfinite(d)) Fail(fmt::format("field '{}{}' must be finite", path, key));
  return d;
}

std::uint64_t GetUnsigned(const json& object, std::string_view key, std::string_view path = {}) {
  const json& value = Field(object, key, path);
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0) {
    return static_cast<std::uint64_t>(value.get<std::int64_t>());
  }
  Fail(fmt::format("field '{}{}' must be a non-negative integer", path, key));
}

SimExit ParseExit(const std::string& name) {
  for (const SimExit e :
       {SimExit::kRunning, SimExit::kCompleted, SimExit::kDiverged, SimExit::kBatteryEmpty}) {
    if (name == SimExitName(e)) return e;
  }
  Fail(fmt::format("unknown exit_status '{}'", name));
}

DivergenceReason ParseReason(const std::string& name) {
  for (const DivergenceReason r : {DivergenceReason::kNone, DivergenceReason::kNonFinite,
                                   DivergenceReason::kTilt, DivergenceReason::kPosition}) {
    if (name == DivergenceReasonName(r)) return r;
  }
  Fail(fmt::format("unknown divergence_reason '{}'", name));
}

// ---- plan.json reading

[[noreturn]] void PlanFail(std::string_view what) {
  throw std::runtime_error(fmt::format("sweep plan: {}", what));
}

const json& PlanField(const json& object, std::string_view key, bool (json::*is)() const,
                      std::string_view type) {
  if (!object.is_object()) PlanFail(fmt::format("expected an object around '{}'", key));
  const auto it = object.find(key);
  if (it == object.end()) PlanFail(fmt::format("missing field '{}'", key));
  if (!((*it).*is)()) PlanFail(fmt::format("field '{}' must be {}", key, type));
  return *it;
}

std::string PlanString(const json& object, std::string_view key) {
  return PlanField(object, key, &json::is_string, "a string").get<std::string>();
}

std::vector<std::string> PlanStrings(const json& object, std::string_view key) {
  std::vector<std::string> out;
  for (const json& v : PlanField(object, key, &json::is_array, "an array")) {
    if (!v.is_string()) PlanFail(fmt::format("field '{}' must hold strings", key));
    out.push_back(v.get<std::string>());
  }
  return out;
}

std::vector<std::size_t> PlanIndices(const json& object, std::string_view key, std::size_t below) {
  std::vector<std::size_t> out;
  for (const json& v : PlanField(object, key, &json::is_array, "an array")) {
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() >= below) {
      PlanFail(fmt::format("field '{}' must hold indices below {}", key, below));
    }
    out.push_back(static_cast<std::size_t>(v.get<std::uint64_t>()));
  }
  return out;
}

}  // namespace

RunRecord RunRecordFromJson(const json& in) {
  if (!in.is_object()) Fail("expected a JSON object");
  RunRecord r;
  r.index = static_cast<std::size_t>(GetUnsigned(in, "index"));
  r.scenario = GetString(in, "scenario");
  r.controller = GetString(in, "controller");
  r.seed = GetUnsigned(in, "seed");
  r.exit = ParseExit(GetString(in, "exit_status"));
  r.reason = ParseReason(GetString(in, "divergence_reason"));
  r.end_time_s = GetDouble(in, "end_time_s");

  const json& metrics = Field(in, "metrics");
  if (!metrics.is_object()) Fail("field 'metrics' must be an object");
  const std::span<const MetricInfo> table = MetricTable();
  for (const auto& item : metrics.items()) {
    // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
    const std::string& name = item.key();
    const bool known = std::any_of(table.begin(), table.end(),
                                   [&](const MetricInfo& m) { return m.name == name; });
    if (!known) {
      Fail(fmt::format("unknown metric '{}' (written by another version of rotorlab?)", name));
    }
  }
  r.metrics.reserve(table.size());
  for (const MetricInfo& info : table) {
    const auto it = metrics.find(info.name);
    if (it == metrics.end()) {
      Fail(fmt::format("missing metric '{}' (written by another version of rotorlab?)", info.name));
    }
    NamedMetric m{info.name, std::nullopt};
    if (!it->is_null()) m.value = GetDouble(metrics, info.name, "metrics.");
    r.metrics.push_back(m);
  }

  const json& timing = Field(in, "controller_compute_time");
  if (!timing.is_object()) Fail("field 'controller_compute_time' must be an object");
  const std::uint64_t calls = GetUnsigned(timing, "calls", "controller_compute_time.");
  if (calls > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    Fail("field 'controller_compute_time.calls' is out of range");
  }
  r.timing.calls = static_cast<std::int64_t>(calls);
  r.timing.mean_us = GetDouble(timing, "mean_us", "controller_compute_time.");
  r.timing.p99_us = GetDouble(timing, "p99_us", "controller_compute_time.");
  r.wall_time_s = GetDouble(in, "wall_time_s");
  return r;
}

SweepPlan SweepPlanFromJson(const json& in) {
  if (!in.is_object()) PlanFail("expected a JSON object");
  if (PlanString(in, "format") != "rotorlab-sweep-plan-1") {
    PlanFail(fmt::format("unknown format '{}' (written by another version of rotorlab?)",
                         PlanString(in, "format")));
  }
  SweepPlan sweep;
  ExperimentPlan& plan = sweep.plan;
  plan.params_resolved = false;
  plan.name = PlanString(in, "name");
  plan.description = PlanString(in, "description");
  plan.config_hash = PlanString(in, "config_hash");
  for (const json& s : PlanField(in, "seeds", &json::is_array, "an array")) {
    if (!s.is_number_unsigned()) PlanFail("field 'seeds' must hold positive integers");
    plan.seeds.push_back(s.get<std::uint64_t>());
  }
  if (plan.seeds.empty()) PlanFail("field 'seeds' must not be empty");
  const json& baseline = PlanField(in, "baseline", &json::is_primitive, "a string or null");
  if (baseline.is_string()) {
    plan.baseline = baseline.get<std::string>();
  } else if (!baseline.is_null()) {
    PlanFail("field 'baseline' must be a string or null");
  }
  for (const json& g : PlanField(in, "groups", &json::is_array, "an array")) {
    plan.groups.push_back(RunGroup{PlanString(g, "scenario"), PlanString(g, "controller")});
  }
  if (plan.groups.empty()) PlanFail("field 'groups' must not be empty");
  for (const json& s : PlanField(in, "studies", &json::is_array, "an array")) {
    ExperimentStudy study;
    study.name = PlanString(s, "name");
    study.title = PlanString(s, "title");
    study.scenarios = PlanStrings(s, "scenarios");
    study.controllers = PlanStrings(s, "controllers");
    study.groups = PlanIndices(s, "groups", plan.groups.size());
    plan.studies.push_back(std::move(study));
  }
  for (const json& a : PlanField(in, "grid", &json::is_array, "an array")) {
    GridAxis axis{PlanString(a, "key"), PlanStrings(a, "values")};
    if (axis.values.empty()) PlanFail(fmt::format("grid key '{}' has no values", axis.key));
    sweep.grid.push_back(std::move(axis));
  }
  const json& points = PlanField(in, "points", &json::is_array, "an array");
  if (points.size() != GridPointCount(sweep.grid)) {
    PlanFail(fmt::format("{} points for a grid of {}", points.size(), GridPointCount(sweep.grid)));
  }
  const std::size_t seeds = plan.seeds.size();
  plan.runs.reserve(points.size() * plan.groups.size() * seeds);
  for (std::size_t p = 0; p < points.size(); ++p) {
    sweep.point_hashes.push_back(PlanString(points[p], "config_hash"));
    std::vector<bool> paper(plan.groups.size(), false);
    for (const std::size_t g : PlanIndices(points[p], "paper_mode_groups", plan.groups.size())) {
      paper[g] = true;
    }
    for (std::size_t g = 0; g < plan.groups.size(); ++g) {
      for (const std::uint64_t seed : plan.seeds) {
        ScenarioParams params;
        params.paper_mode = paper[g];
        AddRun(plan, plan.groups[g].scenario, plan.groups[g].controller, std::move(params), seed,
               p);
      }
    }
  }
  return sweep;
}

std::size_t CsvDataRows(std::string_view text) {
  std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  if (!text.empty() && text.back() != '\n') ++lines;
  return lines > 0 ? lines - 1 : 0;
}

std::string CheckRecordedFile(const json& manifest, const std::string& name,
                              std::string_view content) {
  const json* entry = nullptr;
  if (manifest.is_object() && manifest.contains("files") && manifest["files"].is_object() &&
      manifest["files"].contains(name) && manifest["files"][name].is_object()) {
    entry = &manifest["files"][name];
  }
  if (entry == nullptr || !entry->contains("checksum") || !(*entry)["checksum"].is_string()) {
    return "manifest.json records no checksum for it (written by an earlier version of "
           "rotorlab?); run the experiment again into a new folder";
  }
  if (entry->contains("rows")) {
    const json& rows = (*entry)["rows"];
    const std::size_t actual = CsvDataRows(content);
    if (!rows.is_number_unsigned() || rows.get<std::size_t>() != actual) {
      return fmt::format(
          "{} data rows, manifest.json records {}: truncated or edited since rotorlab wrote it",
          actual, rows.dump());
    }
  }
  const std::string recorded = (*entry)["checksum"].get<std::string>();
  const std::string actual = ContentChecksum(content);
  if (recorded != actual) {
    return fmt::format("checksum {}, manifest.json records {}: edited since rotorlab wrote it",
                       actual, recorded);
  }
  return {};
}

std::string RunResultChecksum(const json& result_without_checksum) {
  return ContentChecksum(FormatJson(result_without_checksum));
}

CheckedRunResult ReadRunResult(const std::filesystem::path& file, const std::string& config_hash) {
  CheckedRunResult out;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    out.problem = "cannot be read";
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::parse_error&) {
    out.problem = fmt::format("truncated or not JSON ({} bytes)", text.str().size());
    return out;
  }
  if (!j.is_object()) {
    out.problem = "not a JSON object";
    return out;
  }
  const auto sum = j.find("checksum");
  if (sum == j.end() || !sum->is_string()) {
    out.problem = "carries no checksum (written by an earlier version of rotorlab?)";
    return out;
  }
  const std::string recorded = sum->get<std::string>();
  j.erase("checksum");
  const std::string actual = RunResultChecksum(j);
  if (recorded != actual) {
    out.problem =
        fmt::format("edited since it was written (checksum {}, its content {})", recorded, actual);
    return out;
  }
  const std::string hash = j.value("config_hash", "");
  if (hash != config_hash) {
    out.problem = fmt::format("from another configuration (config hash {}, this one is {})",
                              hash.empty() ? "none" : hash, config_hash);
    return out;
  }
  try {
    out.record = RunRecordFromJson(j);
  } catch (const std::exception& e) {
    out.problem = e.what();
  }
  return out;
}

}  // namespace rotorlab::io
