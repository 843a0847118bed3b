// `rotorlab report DIR [--jobs N] [--gnuplot PATH] [--quiet]`: the figures and report.html of a
// complete experiment's output folder (issue 6, docs/report.md). `rotorlab reproduce` ends with
// it, `rotorlab run --report` too.
#include <fmt/format.h>

#include <memory>
#include <string>

#include "commands.h"
#include "rotorlab/report/gnuplot.h"
#include "rotorlab/report/report.h"
#include "rotorlab/report/results.h"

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
    const report::ReportSummary s = report::WriteReport(dir, options);
    for (const std::string& w : s.warnings) fmt::print(stderr, "rotorlab report: gnuplot: {}\n", w);
    if (!quiet) {
      fmt::print("report: {} figures -> {}\n", s.figures, s.html.string());
    }
    return kExitOk;
  } catch (const report::ReportInputError& e) {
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
  cmd->add_option("--jobs", opt->jobs, "gnuplot processes at once (default: all cores)");
  cmd->add_option("--gnuplot", opt->gnuplot, "the gnuplot program (default: gnuplot on PATH)");
  cmd->add_flag("--quiet", opt->quiet, "no summary line on stdout");
  cmd->callback([opt, &exit_code] {
    exit_code = WriteExperimentReport(opt->dir, opt->jobs, opt->gnuplot, opt->quiet);
  });
}

}  // namespace rotorlab::cli
