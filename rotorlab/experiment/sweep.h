#pragma once
// Sweeps (issue 7, docs/sweeps.md): an experiment's scenarios x controllers x seeds, repeated at
// every point of a grid of scenario overrides; the slicing of its runs into shards (and MPI ranks);
// the checks a merge of shards needs; the statistics per grid point. Pure; no I/O (the config
// layer loads one plan per grid point, the edge writes the files).
//
// Grid: `--grid dotted.key=v1,v2,...`, repeatable; the points are the Cartesian product, the first
// axis varying slowest. Point p's overrides are "key=value" for each axis, applied after the
// command line's --set. A sweep's plan is every point's plan concatenated: runs are point-major,
// then group, then seed, and run `index` is the position in that order (the row of metrics.csv).
//
// Shards: shard I of N (1-based) holds the runs whose index % N == I - 1. Round-robin rather than
// blocks, so every shard gets a similar mix of grid points, scenarios and controllers (and so of
// run times). MPI ranks split the runs of their shard the same way, by position within it.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/experiment/runner.h"
#include "rotorlab/experiment/summary.h"

namespace rotorlab {

// ------------------------------------------------------------------ grid

struct GridAxis {
  std::string key;                  // as given (dotted, "a.0.b" or "a[0].b")
  std::vector<std::string> values;  // as given, surrounding spaces dropped; unique, not empty
};

// A grid this large is a typo, not a sweep (the experiment reader caps seeds the same way).
inline constexpr std::size_t kMaxGridPoints = 100000;

// True when one key is the other or lies inside it ("disturbances" and "disturbances[0].x").
bool KeysOverlap(std::string_view a, std::string_view b);

// Parses `--grid` expressions. Values are split at commas outside brackets, so a bracketed list
// is one value and is then refused (metrics.csv cannot hold its commas; grid one element instead).
// Throws std::invalid_argument with a one-line "KEY: reason" (or "'EXPR': reason" when there is no
// key) for: no '=', an empty key, a key holding ',', '"' or whitespace, the key `seed` (--seeds
// sets it), no values, an empty value, a value holding ',', '"' or a newline, a value listed
// twice, a key given twice or overlapping another grid key, more than kMaxGridPoints points.
std::vector<GridAxis> ParseGrid(std::span<const std::string> expressions);

// Number of points: the product of the axes' value counts; 1 for no axis.
std::size_t GridPointCount(std::span<const GridAxis> grid);

// Point `point`'s value on each axis, first axis slowest. Throws std::out_of_range past the end.
std::vector<std::string> GridPointValues(std::span<const GridAxis> grid, std::size_t point);

// The same as "key=value" overrides, in axis order.
std::vector<std::string> GridPointOverrides(std::span<const GridAxis> grid, std::size_t point);

// "k1=a, k2=b" for messages; "the only point" for no axis.
std::string DescribeGridPoint(std::span<const GridAxis> grid, std::size_t point);

// ------------------------------------------------------------------ the sweep's plan

struct SweepPlan {
  // name, description, seeds, baseline, groups and studies of the experiment (the same at every
  // point); runs: every point's, point-major, each with its grid_point; config_hash: the sweep's
  // (the grid and every point's hash).
  ExperimentPlan plan;
  std::vector<GridAxis> grid;
  std::vector<std::string> point_hashes;  // each point's own plan hash (as `run --set` gives it)

  std::size_t points() const { return point_hashes.size(); }
  std::size_t runs_per_point() const { return plan.groups.size() * plan.seeds.size(); }
};

// Concatenates the plans of every grid point (point p loaded with GridPointOverrides(grid, p)),
// renumbering the runs and setting their grid_point. Throws std::invalid_argument when the count
// is not GridPointCount(grid) or the points differ in anything but their runs' scenarios (groups,
// seeds, studies, baseline): overrides cannot change those, so that would be a bug upstream.
SweepPlan CombineGridPoints(std::vector<ExperimentPlan> points, std::vector<GridAxis> grid);

// ------------------------------------------------------------------ shards

struct Shard {
  std::size_t index = 1;  // 1-based
  std::size_t count = 1;

  bool operator==(const Shard&) const = default;
};

// "I/N" with 1 <= I <= N (plain decimal integers). Throws std::invalid_argument with a one-line
// reason.
Shard ParseShard(std::string_view text);

bool InShard(std::size_t run_index, const Shard& shard);

// The runs this process executes: those of `shard` and, among them (by position), every
// `ranks`-th starting at `rank`. true = skip, as RunPlan takes it.
std::vector<bool> SliceSkipMask(std::size_t runs, const Shard& shard, int rank = 0, int ranks = 1);

// What a merge knows of one shard folder.
struct ShardInfo {
  std::string dir;
  std::string config_hash;
  Shard shard;
};

// Checks the shards come from one sweep (the same config hash), split the same way (the same N)
// and are complete and disjoint (every I in 1..N exactly once). Throws std::invalid_argument with
// a one-line reason naming the folders.
void CheckShardSet(std::span<const ShardInfo> shards);

// ------------------------------------------------------------------ statistics

struct SweepSummary {
  // Every grid point's runs together, paired with the baseline on the same grid point and seed
  // (runs_planned counts every point's runs).
  ExperimentSummary pooled;
  std::vector<ExperimentSummary> points;  // per grid point, as SummarizeExperiment gives it
};

// `records` may be any subset of the sweep's runs. Throws std::invalid_argument for a record that
// is not a run of the sweep (index, labels or seed) or a second record of one run.
SweepSummary SummarizeSweep(const SweepPlan& sweep, const std::vector<RunRecord>& records);

}  // namespace rotorlab
