#include "rotorlab/experiment/sweep.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "rotorlab/core/fnv1a.h"
#include "rotorlab/core/override_key.h"

namespace rotorlab {
namespace {

[[noreturn]] void Bad(std::string message) {
  throw std::invalid_argument(std::move(message));
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Splits at commas outside [] and {}, so "[1,2],[3,4]" is two items (refused later, but with a
// message about the list rather than about a half of it).
std::vector<std::string_view> SplitValues(std::string_view text) {
  std::vector<std::string_view> out;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '[' || c == '{') ++depth;
    if ((c == ']' || c == '}') && depth > 0) --depth;
    if (c == ',' && depth == 0) {
      out.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  out.push_back(text.substr(start));
  return out;
}

bool IsDigits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool IsUnder(std::string_view key, std::string_view prefix) {
  if (!key.starts_with(prefix)) return false;
  if (key.size() == prefix.size()) return true;
  const char next = key[prefix.size()];
  return next == '.' || next == '[';
}

bool SameStudies(const std::vector<ExperimentStudy>& a, const std::vector<ExperimentStudy>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const ExperimentStudy& x, const ExperimentStudy& y) {
                      return x.name == y.name && x.title == y.title && x.scenarios == y.scenarios &&
                             x.controllers == y.controllers && x.groups == y.groups;
                    });
}

bool SameGroups(const std::vector<RunGroup>& a, const std::vector<RunGroup>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const RunGroup& x, const RunGroup& y) {
                      return x.scenario == y.scenario && x.controller == y.controller;
                    });
}

// A plan without runs: what SummarizeExperiment reads (labels, seeds, baseline).
ExperimentPlan Frame(const ExperimentPlan& plan) {
  ExperimentPlan frame;
  frame.name = plan.name;
  frame.description = plan.description;
  frame.seeds = plan.seeds;
  frame.baseline = plan.baseline;
  frame.groups = plan.groups;
  frame.studies = plan.studies;
  frame.config_hash = plan.config_hash;
  return frame;
}

}  // namespace

// ------------------------------------------------------------------ grid

bool KeysOverlap(std::string_view a, std::string_view b) {
  const std::string ca = CanonicalOverrideKey(a);
  const std::string cb = CanonicalOverrideKey(b);
  return IsUnder(ca, cb) || IsUnder(cb, ca);
}

std::vector<GridAxis> ParseGrid(std::span<const std::string> expressions) {
  std::vector<GridAxis> grid;
  std::size_t points = 1;
  for (const std::string& expression : expressions) {
    const std::size_t eq = expression.find('=');
    const std::string_view key = eq == std::string::npos
                                     ? std::string_view()
                                     : Trim(std::string_view(expression).substr(0, eq));
    if (eq == std::string::npos || key.empty()) {
      Bad(fmt::format("'{}': expected dotted.key=v1,v2,... (e.g. horizon_s=20,40)", expression));
    }
    if (key.find_first_of(",\" \t\n\r") != std::string_view::npos) {
      Bad(
          fmt::format("'{}': a key must not hold ',', '\"' or spaces (expected "
                      "dotted.key=v1,v2,...)",
                      key));
    }
    if (CanonicalOverrideKey(key) == "seed") {
      Bad("seed: the seeds come from --seeds; grid another key");
    }
    for (const GridAxis& other : grid) {
      if (CanonicalOverrideKey(other.key) == CanonicalOverrideKey(key)) {
        Bad(fmt::format("{}: given twice; list every value in one --grid {}=v1,v2,...", key, key));
      }
      if (KeysOverlap(other.key, key)) {
        Bad(fmt::format("{}: overlaps --grid {} (one sets part of the other)", key, other.key));
      }
    }
    const std::string_view list = std::string_view(expression).substr(eq + 1);
    if (Trim(list).empty()) {
      Bad(fmt::format("{}: no values (expected {}=v1,v2,...)", key, key));
    }
    GridAxis axis;
    axis.key = std::string(key);
    const std::vector<std::string_view> items = SplitValues(list);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string_view value = Trim(items[i]);
      if (value.empty()) {
        Bad(fmt::format("{}: value {} of '{}' is empty", key, i + 1, list));
      }
      if (value.find(',') != std::string_view::npos) {
        Bad(
            fmt::format("{}: value '{}' holds ',', which metrics.csv cannot carry; grid one "
                        "element instead ({}[0]=...)",
                        key, value, key));
      }
      if (value.find_first_of("\"\n\r") != std::string_view::npos) {
        Bad(fmt::format("{}: value '{}' must not hold '\"' or a line break", key, value));
      }
      if (std::find(axis.values.begin(), axis.values.end(), value) != axis.values.end()) {
        Bad(fmt::format("{}: value '{}' is listed twice", key, value));
      }
      axis.values.emplace_back(value);
    }
    if (axis.values.size() > kMaxGridPoints / points) {
      Bad(fmt::format("{}: the grid would have more than {} points", key, kMaxGridPoints));
    }
    points *= axis.values.size();
    grid.push_back(std::move(axis));
  }
  return grid;
}

std::size_t GridPointCount(std::span<const GridAxis> grid) {
  std::size_t n = 1;
  for (const GridAxis& axis : grid) n *= axis.values.size();
  return n;
}

std::vector<std::string> GridPointValues(std::span<const GridAxis> grid, std::size_t point) {
  if (point >= GridPointCount(grid)) {
    throw std::out_of_range(fmt::format("grid point {} of {}", point, GridPointCount(grid)));
  }
  std::vector<std::string> values(grid.size());
  // Mixed radix, last axis fastest.
  for (std::size_t a = grid.size(); a-- > 0;) {
    const std::size_t n = grid[a].values.size();
    values[a] = grid[a].values[point % n];
    point /= n;
  }
  return values;
}

std::vector<std::string> GridPointOverrides(std::span<const GridAxis> grid, std::size_t point) {
  std::vector<std::string> values = GridPointValues(grid, point);
  for (std::size_t a = 0; a < grid.size(); ++a) {
    values[a] = fmt::format("{}={}", grid[a].key, values[a]);
  }
  return values;
}

std::string DescribeGridPoint(std::span<const GridAxis> grid, std::size_t point) {
  if (grid.empty()) return "the only point";
  const std::vector<std::string> overrides = GridPointOverrides(grid, point);
  std::string out;
  for (const std::string& o : overrides) out += fmt::format("{}{}", out.empty() ? "" : ", ", o);
  return out;
}

// ------------------------------------------------------------------ the sweep's plan

SweepPlan CombineGridPoints(std::vector<ExperimentPlan> points, std::vector<GridAxis> grid) {
  if (points.size() != GridPointCount(grid)) {
    Bad(fmt::format("CombineGridPoints: {} plans for a grid of {} points", points.size(),
                    GridPointCount(grid)));
  }
  if (points.empty()) Bad("CombineGridPoints: no plan");
  SweepPlan sweep;
  sweep.grid = std::move(grid);
  ExperimentPlan& plan = sweep.plan;
  plan = Frame(points[0]);
  const std::size_t per_point = plan.groups.size() * plan.seeds.size();

  Fnv1a64 hash;
  hash.Add("rotorlab-sweep-1");
  for (const GridAxis& axis : sweep.grid) {
    hash.Add(axis.key);
    hash.Add(fmt::format("{}", axis.values.size()));
    for (const std::string& v : axis.values) hash.Add(v);
  }
  plan.runs.reserve(per_point * points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    ExperimentPlan& point = points[p];
    if (point.name != plan.name || point.seeds != plan.seeds || point.baseline != plan.baseline ||
        !SameGroups(point.groups, plan.groups) || !SameStudies(point.studies, plan.studies) ||
        point.runs.size() != per_point) {
      Bad(fmt::format("CombineGridPoints: grid point {} has other groups, seeds or studies", p));
    }
    hash.Add(point.config_hash);
    sweep.point_hashes.push_back(point.config_hash);
    for (RunSpec& run : point.runs) {
      run.index = plan.runs.size();
      run.grid_point = p;
      plan.runs.push_back(std::move(run));
    }
    // The resolved scenarios are in plan.runs now; free the point's husk as we go.
    point = ExperimentPlan();
  }
  plan.config_hash = hash.Hex();
  return sweep;
}

// ------------------------------------------------------------------ shards

Shard ParseShard(std::string_view text) {
  const std::size_t slash = text.find('/');
  const auto number = [&](std::string_view part, std::size_t& value) {
    if (!IsDigits(part)) return false;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return ec == std::errc{} && end == part.data() + part.size();
  };
  Shard shard;
  if (slash == std::string_view::npos || !number(text.substr(0, slash), shard.index) ||
      !number(text.substr(slash + 1), shard.count)) {
    Bad(fmt::format("'{}': expected I/N, shard I of N (e.g. 2/8)", text));
  }
  if (shard.count < 1) Bad(fmt::format("'{}': N must be at least 1", text));
  if (shard.index < 1 || shard.index > shard.count) {
    Bad(fmt::format("'{}': I must be in [1, {}] (shards are numbered from 1)", text, shard.count));
  }
  return shard;
}

bool InShard(std::size_t run_index, const Shard& shard) {
  return run_index % shard.count == shard.index - 1;
}

std::vector<bool> SliceSkipMask(std::size_t runs, const Shard& shard, int rank, int ranks) {
  if (ranks < 1 || rank < 0 || rank >= ranks) {
    Bad(fmt::format("SliceSkipMask: rank {} of {}", rank, ranks));
  }
  std::vector<bool> skip(runs, true);
  std::size_t position = 0;  // within the shard
  for (std::size_t i = 0; i < runs; ++i) {
    if (!InShard(i, shard)) continue;
    if (position % static_cast<std::size_t>(ranks) == static_cast<std::size_t>(rank)) {
      skip[i] = false;
    }
    ++position;
  }
  return skip;
}

void CheckShardSet(std::span<const ShardInfo> shards) {
  if (shards.empty()) Bad("no shard folder given");
  const ShardInfo& first = shards[0];
  std::map<std::size_t, const ShardInfo*> seen;
  for (const ShardInfo& s : shards) {
    if (s.config_hash != first.config_hash) {
      Bad(
          fmt::format("{}: config hash {} differs from {} in {}; the shards come from different "
                      "sweeps",
                      s.dir, s.config_hash, first.config_hash, first.dir));
    }
    if (s.shard.count != first.shard.count) {
      Bad(fmt::format(
          "{}: shard {}/{}, but {} is shard {}/{}; every shard must split the sweep "
          "the same way",
          s.dir, s.shard.index, s.shard.count, first.dir, first.shard.index, first.shard.count));
    }
    if (s.shard.index < 1 || s.shard.index > s.shard.count) {
      Bad(fmt::format("{}: shard {}/{} is not a valid shard", s.dir, s.shard.index, s.shard.count));
    }
    const auto [it, added] = seen.emplace(s.shard.index, &s);
    if (!added) {
      Bad(fmt::format("{}: shard {}/{} is given twice (also {})", s.dir, s.shard.index,
                      s.shard.count, it->second->dir));
    }
  }
  std::string missing;
  std::size_t n_missing = 0;
  for (std::size_t i = 1; i <= first.shard.count; ++i) {
    if (seen.contains(i)) continue;
    if (++n_missing <= 10) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", i);
  }
  if (n_missing > 0) {
    Bad(fmt::format("shard{} {}{} of {} {} missing (every shard 1..{} must be given once)",
                    n_missing == 1 ? "" : "s", missing, n_missing > 10 ? ", ..." : "",
                    first.shard.count, n_missing == 1 ? "is" : "are", first.shard.count));
  }
}

// ------------------------------------------------------------------ statistics

SweepSummary SummarizeSweep(const SweepPlan& sweep, const std::vector<RunRecord>& records) {
  const ExperimentPlan& plan = sweep.plan;
  const std::size_t points = sweep.points();
  const std::size_t seeds = plan.seeds.size();
  if (plan.runs.size() != points * sweep.runs_per_point()) {
    Bad(fmt::format("SummarizeSweep: {} runs for {} points of {}", plan.runs.size(), points,
                    sweep.runs_per_point()));
  }
  std::map<std::uint64_t, std::size_t> seed_pos;
  for (std::size_t i = 0; i < seeds; ++i) seed_pos.emplace(plan.seeds[i], i);

  // Each record by point; the pooled view pairs candidate and baseline on the same point and seed
  // (its sample slot is the (point, seed) pair's position), the records keep their own seeds.
  std::vector<std::vector<RunRecord>> by_point(points);
  for (const RunRecord& r : records) {
    if (r.index >= plan.runs.size()) {
      Bad(fmt::format("SummarizeSweep: record {} is past the sweep's {} runs", r.index,
                      plan.runs.size()));
    }
    const RunSpec& run = plan.runs[r.index];
    const auto s = seed_pos.find(r.seed);
    if (run.scenario != r.scenario || run.controller != r.controller || run.seed() != r.seed ||
        s == seed_pos.end()) {
      Bad(fmt::format("SummarizeSweep: record {} ({} / {}, seed {}) is not run {} of the sweep",
                      r.index, r.scenario, r.controller, r.seed, r.index));
    }
    by_point[run.grid_point].push_back(r);
  }

  SweepSummary out;
  const ExperimentPlan frame = Frame(plan);
  out.points.reserve(points);
  for (std::size_t p = 0; p < points; ++p) {
    out.points.push_back(SummarizeExperiment(frame, by_point[p]));
    by_point[p] = {};
  }
  SamplePairing by_point_and_seed;
  by_point_and_seed.samples = points * seeds;
  by_point_and_seed.slot = [&](const RunRecord& r) -> std::optional<std::size_t> {
    return plan.runs[r.index].grid_point * seeds + seed_pos.at(r.seed);
  };
  out.pooled = SummarizeExperiment(frame, records, by_point_and_seed);
  return out;
}

}  // namespace rotorlab
