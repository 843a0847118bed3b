#pragma once
// The result files of an experiment (docs/experiment-output.md): metrics.csv (one row per run),
// the per-run result JSON that `--resume` reads back, summary.json (the statistics per scenario x
// controller) and summary.md (the report tables). Pure formatting: the caller writes the text with
// io/file_writer.h, so every file is atomic and these functions stay testable without a disk.
//
// Reproducibility: metrics.csv and the statistics hold no measured timing, so they are
// byte-identical whatever the number of worker threads; the timing lives only in the per-run JSON,
// the timing block of summary.json and the execution-time column of summary.md. The readers of
// result.json and plan.json are in run_record_reader.h.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/experiment/experiment_plan.h"
#include "rotorlab/experiment/runner.h"
#include "rotorlab/experiment/summary.h"
#include "rotorlab/experiment/sweep.h"

namespace rotorlab::io {

// metrics.csv: one row per record in index order (whatever the order of `records`). Header:
//   index,scenario,controller,seed,exit_status,divergence_reason,end_time_s,<MetricTable() names>
// exit_status and divergence_reason are SimExitName / DivergenceReasonName; numbers in shortest
// round-trip form as in log.csv; an undefined metric is an empty field; labels as they are (the
// config reader forbids ',', '"' and newlines in them). Throws std::invalid_argument when two
// records share an index or a record lacks a MetricTable() entry (a bug upstream, not data).
std::string FormatMetricsCsv(const std::vector<RunRecord>& records);

// A run's folder under an experiment's output folder `out`: runs/<scenario>/<controller>/seed-<n>,
// with grid-<p>/ after runs/ in a sweep; in the labels anything but [A-Za-z0-9._-] becomes '_'.
std::filesystem::path RunDirectory(const std::filesystem::path& out, const RunSpec& run,
                                   bool sweep);

// One run's record, every field including the measured timing; doubles are stored exactly
// (shortest round trip) and metrics as an object name -> number | null.
nlohmann::json RunRecordToJson(const RunRecord& record);

// result.json: RunRecordToJson plus `config_hash` (the plan's) and `checksum` (RunResultChecksum,
// run_record_reader.h), which --resume and rotorlab merge check before they trust the file.
nlohmann::json RunResultJson(const RunRecord& record, const std::string& config_hash);

// manifest.json's "files" for a complete experiment: {"metrics.csv": {rows, checksum},
// "summary.json": {checksum}, "summary.md": {checksum}} (ContentChecksum, output_folder.h; rows:
// CsvDataRows), which `rotorlab report` and `merge` check (CheckRecordedFile).
nlohmann::json ResultFilesJson(std::string_view metrics_csv, std::string_view summary_json,
                               std::string_view summary_md);

// summary.json: the plan (name, description, seeds, baseline, config hash, studies), the progress
// (runs planned / done) and, per group in plan order, failures, timing and every metric's
// statistics and paired comparison with the baseline. snake_case keys; undefined values are null.
nlohmann::json SummaryToJson(const ExperimentPlan& plan, const ExperimentSummary& summary);

// summary.md: the report a reviewer reads. Per study and scenario a Table 6-style table (execution
// time, chattering, control energy, steady-state error, failure rate) and a Table 2-style table
// (the paper's required performances as PASS / FAIL / n/a per controller), the paired differences
// against the baseline, an appendix with every metric per group, and a note on comparability.
std::string FormatSummaryMarkdown(const ExperimentPlan& plan, const ExperimentSummary& summary);

// ------------------------------------------------------------------ sweeps (issue 7)
// The same files for a sweep (docs/sweeps.md, docs/experiment-output.md). `rotorlab run` never
// calls these, so its files stay as they were.

// metrics.csv of a sweep: the run columns with, right after `seed`, `grid_point` and one column per
// grid key (its name as given; the value as given). Throws as FormatMetricsCsv does, and
// std::invalid_argument for a record whose index is not a run of the sweep.
std::string FormatSweepMetricsCsv(const SweepPlan& sweep, const std::vector<RunRecord>& records);

// summary.json of a sweep: SummaryToJson's keys for every point's runs pooled (`groups`, paired on
// grid point and seed), plus `grid`: the axes and, per grid point, its values, config hash, run
// counts and groups (the same statistics per point).
nlohmann::json SweepSummaryToJson(const SweepPlan& sweep, const SweepSummary& summary);

// summary.md of a sweep: the header with the grid, a table of the grid points, per scenario one
// compact table (grid point x controller: runs, failure rate, chattering, control energy,
// steady-state error, paired difference in SSE), the same table pooled over the grid, and the
// comparability notes.
std::string FormatSweepSummaryMarkdown(const SweepPlan& sweep, const SweepSummary& summary);

// plan.json: what `rotorlab merge` rebuilds a sweep's summaries from without the experiment file
// (labels, seeds, baseline, groups, studies, grid, point hashes, the groups run in paper mode).
nlohmann::json SweepPlanToJson(const SweepPlan& sweep);

}  // namespace rotorlab::io
