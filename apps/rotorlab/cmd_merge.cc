// `rotorlab merge DIR... --out DIR [--overwrite] [--quiet]` (issue 7, docs/sweeps.md): combines
// the folders of `rotorlab sweep --shard I/N` into the files the unsharded sweep writes
// (metrics.csv byte-identical; summary.json, summary.md, plan.json, manifest.json). The shards
// must come from one sweep (the same config hash and plan.json), split the same way, and be
// complete and disjoint; anything else is one line and exit 2, and nothing is written. A merge
// reads every run's result.json and copies no run folder (logs stay in the shards).

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "cli_support.h"
#include "commands.h"
#include "experiment_session.h"
#include "rotorlab/experiment/summary.h"
#include "rotorlab/experiment/sweep.h"
#include "rotorlab/io/experiment_writer.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/io/run_record_reader.h"

namespace rotorlab::cli {
namespace {

namespace fs = std::filesystem;

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
  bool overwrite = false;
  bool quiet = false;
};

Shard ShardOf(const nlohmann::json& manifest, const std::string& dir) {
  const auto it = manifest.find("shard");
  if (it == manifest.end() || it->is_null()) return Shard{1, 1};  // an unsharded sweep
  const auto number = [&](const char* key) {
    const auto field = it->is_object() ? it->find(key) : it->end();
    if (field == it->end() || !field->is_number_unsigned()) {
      throw BadInput(fmt::format("{}: manifest.json: 'shard' must be {{index, count}}", dir));
    }
    return field->get<std::size_t>();
  };
  return Shard{number("index"), number("count")};
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(fmt::format("{}: cannot read", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool SamePath(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

int MergeCommand(const MergeOptions& opt) {
  const fs::path out(opt.out_dir);
  std::optional<SweepPlan> sweep;
  std::vector<ShardInfo> shards;
  std::vector<RunRecord> records;
  try {
    nlohmann::json plan_json;
    nlohmann::json shard_plugins;
    std::vector<nlohmann::json> manifests;  // per shard, as `shards`
    for (const std::string& dir : opt.dirs) {
      const fs::path manifest_path = fs::path(dir) / "manifest.json";
      if (!fs::exists(manifest_path)) {
        throw BadInput(fmt::format("{}: no manifest.json; not the output folder of a sweep", dir));
      }
      const nlohmann::json m = io::ReadJsonFile(manifest_path);
      if (m.value("command", "") != "sweep") {
        throw BadInput(
            fmt::format("{}: holds no sweep (manifest.json has no \"command\": "
                        "\"sweep\"); merge combines the folders of rotorlab sweep "
                        "--shard I/N",
                        dir));
      }
      const Shard shard = ShardOf(m, dir);
      const std::string status = m.value("status", "");
      if (status != "complete") {
        throw BadInput(
            fmt::format("{}: shard {}/{} is not complete (status '{}'); finish it "
                        "with rotorlab sweep ... --shard {}/{} --resume",
                        dir, shard.index, shard.count, status, shard.index, shard.count));
      }
      shards.push_back(ShardInfo{dir, m.value("config_hash", ""), shard});
      manifests.push_back(m);
      // Shards made with different builds of a plugin do not merge: their numbers came from
      // different code under the same configuration.
      nlohmann::json plugins = nlohmann::json::array();
      for (const nlohmann::json& p : m.value("plugins", nlohmann::json::array())) {
        plugins.push_back(
            {{"path", p.value("path", "")}, {"content_hash", p.value("content_hash", "")}});
      }
      if (shard_plugins.is_null()) {
        shard_plugins = plugins;
      } else if (plugins != shard_plugins) {
        throw BadInput(fmt::format(
            "{}: was made with plugins {}, {} with {}: a plugin changed between the shards; "
            "rerun the changed shards",
            dir, plugins.dump(), opt.dirs.front(), shard_plugins.dump()));
      }
      if (SamePath(out, dir)) {
        throw BadInput(
            fmt::format("--out: {} is one of the shard folders; merge into another "
                        "folder",
                        opt.out_dir));
      }
    }
    try {
      CheckShardSet(shards);
    } catch (const std::invalid_argument& e) {
      throw BadInput(e.what());
    }
    for (std::size_t i = 0; i < shards.size(); ++i) {
      const ShardInfo& s = shards[i];
      // plan.json as the shard's manifest records it (io/run_record_reader.h).
      const fs::path plan_path = fs::path(s.dir) / "plan.json";
      const std::string plan_text = ReadText(plan_path);
      const std::string problem = io::CheckRecordedFile(manifests[i], "plan.json", plan_text);
      if (!problem.empty()) throw BadInput(fmt::format("{}: {}", plan_path.string(), problem));
      const nlohmann::json p = io::ReadJsonFile(plan_path);
      if (plan_json.is_null()) {
        plan_json = p;
      } else if (p != plan_json) {
        throw BadInput(
            fmt::format("{}: plan.json differs from the one in {} under the same "
                        "config hash; the folders were edited",
                        s.dir, shards[0].dir));
      }
    }
    try {
      sweep = io::SweepPlanFromJson(plan_json);
    } catch (const std::exception& e) {
      throw BadInput(fmt::format("{}: plan.json: {}", shards[0].dir, e.what()));
    }
    if (sweep->plan.config_hash != shards[0].config_hash) {
      throw BadInput(fmt::format("{}: plan.json has config hash {}, manifest.json {}",
                                 shards[0].dir, sweep->plan.config_hash, shards[0].config_hash));
    }
    records.reserve(sweep->plan.runs.size());
    for (const ShardInfo& s : shards) {
      for (const RunSpec& run : sweep->plan.runs) {
        if (!InShard(run.index, s.shard)) continue;
        const fs::path result = RunDir(s.dir, run, true) / "result.json";
        if (!fs::exists(result)) {
          throw BadInput(
              fmt::format("{}: shard {}/{} has no result for run {} ({}); complete it "
                          "with rotorlab sweep ... --shard {}/{} --resume",
                          s.dir, s.shard.index, s.shard.count, run.index, result.string(),
                          s.shard.index, s.shard.count));
        }
        // Checked before it is trusted: checksum, config hash, content (run_record_reader.h).
        io::CheckedRunResult checked = io::ReadRunResult(result, s.config_hash);
        if (!checked.record) {
          throw BadInput(
              fmt::format("{}: {}; run it again with rotorlab sweep ... --shard {}/{} --resume",
                          result.string(), checked.problem, s.shard.index, s.shard.count));
        }
        RunRecord record = std::move(*checked.record);
        if (record.index != run.index || record.scenario != run.scenario ||
            record.controller != run.controller || record.seed != run.seed()) {
          throw BadInput(fmt::format("{}: belongs to another run (index {}), not to run {}",
                                     result.string(), record.index, run.index));
        }
        records.push_back(std::move(record));
      }
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab merge: {}\n", e.what());
    return kExitBadInput;
  }

  // The output folder, locked from here to the end (io/output_folder.h): never a shard folder, one
  // inside a shard or holding one, never a folder rotorlab did not make.
  io::FolderRequest request;
  request.kind = "merge";
  request.config_hash = sweep->plan.config_hash;
  request.overwrite = opt.overwrite;
  for (const std::string& dir : opt.dirs) request.inputs.emplace_back(dir);
  int exit_code = kExitOk;
  const std::unique_ptr<io::OutputFolder> folder =
      OpenOutputFolder("merge", exit_code, [&] { return io::OutputFolder::Open(out, request); });
  if (!folder) return exit_code;

  try {
    const std::string started = UtcNow();
    std::sort(records.begin(), records.end(),
              [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
    const SweepSummary summary = SummarizeSweep(*sweep, records);
    const std::string plan_text = io::FormatJson(io::SweepPlanToJson(*sweep));
    const std::string metrics = io::FormatSweepMetricsCsv(*sweep, records);
    const std::string summary_text = io::FormatJson(io::SweepSummaryToJson(*sweep, summary));
    const std::string markdown = io::FormatSweepSummaryMarkdown(*sweep, summary);
    io::WriteFileAtomic(out / "plan.json", plan_text);
    io::WriteFileAtomic(out / "metrics.csv", metrics);
    io::WriteFileAtomic(out / "summary.json", summary_text);
    io::WriteFileAtomic(out / "summary.md", markdown);
    nlohmann::json files = io::ResultFilesJson(metrics, summary_text, markdown);
    files["plan.json"] = {{"checksum", io::ContentChecksum(plan_text)}};

    const ExperimentPlan& plan = sweep->plan;
    nlohmann::json studies = nlohmann::json::array();
    for (const auto& s : plan.studies) studies.push_back(s.name);
    nlohmann::json grid = nlohmann::json::array();
    for (const GridAxis& axis : sweep->grid) {
      grid.push_back({{"key", axis.key}, {"values", axis.values}});
    }
    nlohmann::json from = nlohmann::json::array();
    for (const ShardInfo& s : shards) {
      from.push_back(
          {{"dir", s.dir}, {"shard", {{"index", s.shard.index}, {"count", s.shard.count}}}});
    }
    nlohmann::json m = {{"command", "merge"},
                        {"experiment", plan.name},
                        {"config_hash", plan.config_hash},
                        {"seeds", plan.seeds},
                        {"runs", plan.runs.size()},
                        {"groups", plan.groups.size()},
                        {"studies", studies},
                        {"grid", grid},
                        {"grid_points", sweep->points()},
                        {"merged_from", from},
                        {"runs_done", records.size()},
                        {"started_utc", started},
                        {"ended_utc", UtcNow()},
                        {"status", "complete"},
                        {"files", files}};
    m.update(BuildAndMachineJson());
    io::WriteJsonAtomic(out / "manifest.json", m);
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab merge: {}\n", e.what());
    return kExitFailure;
  }
  if (!opt.quiet) {
    fmt::print("{}: {} runs from {} shard{} -> {}\n", sweep->plan.name, records.size(),
               shards.size(), shards.size() == 1 ? "" : "s", (out / "summary.md").string());
  }
  return kExitOk;
}

}  // namespace

void RegisterMerge(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<MergeOptions>();
  auto* cmd = app.add_subcommand(
      "merge", "Combine the shard folders of `rotorlab sweep --shard I/N` into one sweep's files");
  cmd->add_option("dirs", opt->dirs, "the shard folders (every shard 1..N once)")->required();
  cmd->add_option("--out", opt->out_dir, "output directory (not one of the shards)")->required();
  cmd->add_flag("--overwrite", opt->overwrite, "replace an experiment already in DIR");
  cmd->add_flag("--quiet", opt->quiet, "no summary line");
  cmd->callback([opt, &exit_code] { exit_code = MergeCommand(*opt); });
}

}  // namespace rotorlab::cli
