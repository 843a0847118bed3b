#include "rotorlab/report/report.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <system_error>
#include <thread>

#include "rotorlab/io/file_writer.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/report/figures.h"
#include "rotorlab/report/gnuplot.h"
#include "rotorlab/report/html.h"
#include "rotorlab/report/results.h"
#include "rotorlab/report/tables.h"

namespace rotorlab::report {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ToolError(fmt::format("{}: gnuplot did not write it", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

ReportSummary WriteReport(const std::filesystem::path& dir, const ReportOptions& options) {
  const Results results = ReadResults(dir);
  // The experiment's folder, locked while the report writes into it; its journal lists the
  // report's files too, for a later --overwrite (io/output_folder.h).
  io::FolderRequest request;
  request.kind = "report";
  request.add_to = {"experiment", "merge"};
  request.out_flag = "folder";
  const std::unique_ptr<io::OutputFolder> folder = io::OutputFolder::Open(dir, request);
  const std::optional<fs::path> gnuplot = FindProgram(options.gnuplot);
  if (!gnuplot) {
    throw ToolError(fmt::format(
        "gnuplot not found ('{}' on PATH); install gnuplot-nox (scripts/setup) or pass --gnuplot "
        "PATH",
        options.gnuplot));
  }
  const FigurePlan plan = PlanFigures(results);

  // Draw into a folder of our own; it replaces figures/ only once every figure is there.
  const fs::path figures = dir / "figures";
  const fs::path fresh = dir / fmt::format(".figures.tmp-{}", static_cast<long>(::getpid()));
  std::error_code ec;
  fs::remove_all(fresh, ec);
  fs::create_directories(fresh);
  try {
    std::vector<std::string> scripts;
    for (const Figure& f : plan.figures) {
      io::WriteFileAtomic(fresh / (f.id + ".dat"), f.data);
      io::WriteFileAtomic(fresh / (f.id + ".gp"), FigureScript(f));
      scripts.push_back(f.id + ".gp");
    }
    ReportSummary summary;
    if (!scripts.empty()) {
      const int jobs =
          options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
      summary.warnings = RunGnuplot(*gnuplot, fresh, scripts, jobs);
    }
    std::vector<std::string> svgs;
    for (std::size_t i = 0; i < plan.figures.size(); ++i) {
      const Figure& f = plan.figures[i];
      ReadText(fresh / (f.id + ".png"));  // present: gnuplot drew every terminal
      ReadText(fresh / (f.id + ".pdf"));
      // gnuplot repeats ids within a file; the figure's own SVG is made valid too.
      const std::string svg = UniqueSvgIds(ReadText(fresh / (f.id + ".svg")));
      io::WriteFileAtomic(fresh / (f.id + ".svg"), svg);
      svgs.push_back(InlineSvg(svg, fmt::format("f{}-", i), f.title));
    }
    PageOptions page_options;
    page_options.viewer = options.viewer;
    const std::vector<ReportPage> pages = FormatReportPages(results, plan, svgs, page_options);
    // The tables for papers (tables.h), from summary.json.
    const fs::path tables = dir / "tables";
    fs::create_directories(tables);
    for (const TableFile& t : FormatTables(results)) {
      io::WriteFileAtomic(tables / (t.stem + ".tex"), t.tex);
      io::WriteFileAtomic(tables / (t.stem + ".csv"), t.csv);
      ++summary.tables;
    }
    // Pages of an earlier report that this one no longer writes (a study renamed) go.
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (!name.starts_with("report-") || !name.ends_with(".html")) continue;
      const bool current = std::any_of(pages.begin(), pages.end(),
                                       [&](const ReportPage& p) { return p.file == name; });
      if (!current) fs::remove(entry.path(), ec);
    }
    fs::remove_all(figures);
    fs::rename(fresh, figures);
    for (const auto& entry : fs::recursive_directory_iterator(figures)) {
      if (entry.is_regular_file()) folder->NoteWritten(entry.path());  // gnuplot drew them
    }
    summary.html = dir / "report.html";
    for (const ReportPage& p : pages) {
      io::WriteFileAtomic(dir / p.file, p.html);
      summary.pages.push_back(dir / p.file);
    }
    for (const auto& [name, content] : options.also_write) io::WriteFileAtomic(dir / name, content);
    summary.figures = plan.figures.size();
    summary.notes = plan.notes;
    return summary;
  } catch (...) {
    fs::remove_all(fresh, ec);
    throw;
  }
}

}  // namespace rotorlab::report
