// `rotorlab report DIR [--jobs N] [--gnuplot PATH] [--quiet]`: the figures and report.html of a
// complete experiment's output folder (issue 6, docs/report.md). `rotorlab reproduce` ends with
// it, `rotorlab run --report` too.
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "integer_options.h"
#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/report/gnuplot.h"
#include "rotorlab/report/report.h"
#include "rotorlab/report/results.h"
#include "rotorlab/report/viewer.h"

namespace rotorlab::cli {
namespace {

struct ReportCliOptions {
  std::string dir;
  int jobs = 0;
  std::string gnuplot = "gnuplot";
  bool quiet = false;
};

}  // namespace

int WriteExperimentReport(const std::string& dir, int jobs, const std::string& gnuplot,
                          bool quiet) {
  if (jobs < 0) {
    fmt::print(stderr, "--jobs: jobs: {} must be at least 1 (0 = all cores)\n", jobs);
    return kExitBadInput;
  }
  try {
    report::ReportOptions options;
    options.jobs = jobs;
    options.gnuplot = gnuplot;
    // The 3-D viewer of the experiment's traced runs, which the report links scenario by scenario
    // (rotorlab view DIR writes the same page). An experiment without traces (a sweep) has none.
    std::string viewer;
    std::optional<report::ViewerSummary> view;
    try {
      report::ViewerSummary vs;
      viewer = report::FormatViewerPage(dir, {}, &vs);
      view = vs;
      options.viewer = "view.html";
      options.also_write.emplace_back("view.html", viewer);
    } catch (const report::ReportInputError&) {
      viewer.clear();
    } catch (const report::ToolError& e) {
      fmt::print(stderr, "rotorlab report: no 3-D viewer: {}\n", e.what());
    }
    const report::ReportSummary s = report::WriteReport(dir, options);
    for (const std::string& w : s.warnings) fmt::print(stderr, "rotorlab report: gnuplot: {}\n", w);
    if (!quiet) {
      fmt::print("report: {} figures, {} tables, {} pages{} -> {}\n", s.figures, s.tables,
                 s.pages.size(), view ? ", 3-D viewer view.html" : "", s.html.string());
    }
    return kExitOk;
  } catch (const report::ReportInputError& e) {
    fmt::print(stderr, "rotorlab report: {}\n", e.what());
    return kExitBadInput;
  } catch (const io::FolderRefused& e) {
    fmt::print(stderr, "rotorlab report: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab report: {}\n", e.what());
    return kExitFailure;
  }
}

void RegisterReport(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ReportCliOptions>();
  auto* cmd = app.add_subcommand(
      "report", "Draw the figures and report.html of a complete experiment's output folder");
  cmd->add_option("dir", opt->dir, "the experiment's output folder (rotorlab run/reproduce --out)")
      ->required();
  AddDecimalOption(cmd, "--jobs", opt->jobs, "gnuplot processes at once (default: all cores)", 0,
                   MaxOf<int>());
  cmd->add_option("--gnuplot", opt->gnuplot, "the gnuplot program (default: gnuplot on PATH)");
  cmd->add_flag("--quiet", opt->quiet, "no summary line on stdout");
  cmd->callback([opt, &exit_code] {
    exit_code = WriteExperimentReport(opt->dir, opt->jobs, opt->gnuplot, opt->quiet);
  });
}

}  // namespace rotorlab::cli
