// `rotorlab merge DIR... --out DIR [--overwrite] [--quiet]` (issue 7, docs/sweeps.md): combines
// the folders of `rotorlab sweep --shard I/N` into the files the unsharded sweep writes
// (metrics.csv byte-identical; summary.json, summary.md, plan.json, manifest.json). The shards
// must come from one sweep (the same config hash and plan.json), split the same way, and be
// complete and disjoint; anything else is one line and exit 2, and nothing is written. A merge
// reads every run's result.json and copies no run folder (logs stay in the shards).

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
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
    for (const ShardInfo& s : shards) {
      const nlohmann::json p = io::ReadJsonFile(fs::path(s.dir) / "plan.json");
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
        RunRecord record;
        try {
          record = io::RunRecordFromJson(io::ReadJsonFile(result));
        } catch (const std::exception& e) {
          throw BadInput(fmt::format("{}: {}", result.string(), e.what()));
        }
        if (record.index != run.index || record.scenario != run.scenario ||
            record.controller != run.controller || record.seed != run.seed()) {
          throw BadInput(fmt::format("{}: belongs to another run (index {}), not to run {}",
                                     result.string(), record.index, run.index));
        }
        records.push_back(std::move(record));
      }
    }
    if (fs::exists(out / "manifest.json") && !opt.overwrite) {
      throw BadInput(
          fmt::format("{}: already holds an experiment (manifest.json); use "
                      "--overwrite to replace it, or another --out",
                      out.string()));
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab merge: {}\n", e.what());
    return kExitBadInput;
  }

  try {
    const std::string started = UtcNow();
    if (opt.overwrite) {
      fs::remove_all(out / "runs");
      for (const char* f :
           {"manifest.json", "metrics.csv", "summary.json", "summary.md", "plan.json"}) {
        fs::remove(out / f);
      }
    }
    std::sort(records.begin(), records.end(),
              [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
    const SweepSummary summary = SummarizeSweep(*sweep, records);
    fs::create_directories(out);
    io::WriteJsonAtomic(out / "plan.json", io::SweepPlanToJson(*sweep));
    io::WriteFileAtomic(out / "metrics.csv", io::FormatSweepMetricsCsv(*sweep, records));
    io::WriteJsonAtomic(out / "summary.json", io::SweepSummaryToJson(*sweep, summary));
    io::WriteFileAtomic(out / "summary.md", io::FormatSweepSummaryMarkdown(*sweep, summary));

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
                        {"status", "complete"}};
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
