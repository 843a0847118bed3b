#include "rotorlab/report/report.h"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <system_error>
#include <thread>

#include "rotorlab/io/file_writer.h"
#include "rotorlab/report/figures.h"
#include "rotorlab/report/gnuplot.h"
#include "rotorlab/report/html.h"
#include "rotorlab/report/results.h"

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
      ReadText(fresh / (f.id + ".png"));  // present: gnuplot drew both terminals
      svgs.push_back(InlineSvg(ReadText(fresh / (f.id + ".svg")), fmt::format("f{}-", i), f.title));
    }
    const std::string html = FormatReportHtml(results, plan, svgs);
    fs::remove_all(figures);
    fs::rename(fresh, figures);
    summary.html = dir / "report.html";
    io::WriteFileAtomic(summary.html, html);
    summary.figures = plan.figures.size();
    summary.notes = plan.notes;
    return summary;
  } catch (...) {
    fs::remove_all(fresh, ec);
    throw;
  }
}

}  // namespace rotorlab::report
