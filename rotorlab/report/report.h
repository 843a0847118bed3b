#pragma once
// `rotorlab report DIR` (issue 6, docs/report.md): an experiment's output folder turned into
// figures and one HTML page, from the files on disk only (results.h):
//   DIR/figures/<id>.dat, <id>.gp   each figure's data (numbers copied from the result files) and
//                                   its gnuplot script, which runs again by hand in that folder
//   DIR/figures/<id>.png, .svg, .pdf  the figure, drawn by gnuplot (pngcairo, svg, pdfcairo)
//   DIR/tables/<study>.<scenario>.tex, .csv  the summary tables for papers (tables.h)
//   DIR/report.html                 the page: summary.md's tables, links to every figure, the
//                                   parameters of every group and the manifest
//   DIR/report-<study>.html         one page per study: its tables and its figures (inline SVG)
// The figures are drawn in a fresh folder that replaces figures/ only when every one of them is
// done, and report.html is written atomically, so a failed report leaves the previous one whole
// and never touches the experiment's own files.

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace rotorlab::report {

struct ReportOptions {
  std::string gnuplot = "gnuplot";  // program name (looked up on PATH) or path
  int jobs = 0;                     // gnuplot processes at once; 0 = hardware threads
  std::string viewer;  // the 3-D viewer page the report links ("view.html"); empty: none
  // More files written into DIR with the report, under the same lock (the viewer page: name,
  // content).
  std::vector<std::pair<std::string, std::string>> also_write;
};

struct ReportSummary {
  std::filesystem::path html;                // report.html
  std::vector<std::filesystem::path> pages;  // report.html and the study pages
  std::size_t figures = 0;
  std::size_t tables = 0;             // tables/<study>.<scenario>.tex and .csv pairs
  std::vector<std::string> notes;     // what the figures leave out, and why
  std::vector<std::string> warnings;  // gnuplot's warnings, one per line
};

// Throws ReportInputError (results.h) when DIR is not a complete experiment's folder, ToolError
// (gnuplot.h) when gnuplot is missing or fails, std::runtime_error for an I/O failure.
ReportSummary WriteReport(const std::filesystem::path& dir, const ReportOptions& options = {});

}  // namespace rotorlab::report
