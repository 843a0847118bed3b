#pragma once
// `rotorlab view DIR [--out FILE]` (issue 17, docs/viewer.md): a self-contained HTML page that
// plays flights back in 3-D, from the files on disk only:
//   * a `rotorlab simulate` folder: its log.csv (decimated to at most ViewerOptions::max_samples
//     samples, the page says how), one run;
//   * an experiment folder (rotorlab run/reproduce): the traced runs (each group's first seed,
//     trace.csv at 10 Hz), one scenario at a time chosen on the page, every controller's run of
//     that seed overlaid in the report's colours (figures.h ControllerColour).
// The page holds three.js r111 and its OrbitControls (Debian libjs-three, inlined) and the
// viewer's own script; no network. Its title starts with "rotorlab view"; once the first frame is
// drawn, the element #viewer-status reads "ready: N samples"; the URL hash #t=SECONDS opens it at
// that time (and #scenario=NAME on that scenario).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace rotorlab::report {

struct ViewerOptions {
  std::filesystem::path out;        // default: DIR/view.html
  std::size_t max_samples = 6000;   // per run; a longer log is decimated
  std::filesystem::path three_dir;  // libjs-three's folder; default: ROTORLAB_THREE_JS_DIR
};

struct ViewerSummary {
  std::filesystem::path file;
  std::size_t scenarios = 0;
  std::size_t runs = 0;
  std::size_t samples = 0;  // of the first scenario's longest run
  std::string decimation;   // what the page says about it
};

// The page as text, for a folder (what WriteViewer writes). Throws ReportInputError (results.h)
// when DIR holds neither a log.csv nor an experiment with traced runs, or the log is unreadable
// or truncated (one line: the file, the line, the reason); ToolError (gnuplot.h) when three.js is
// not installed.
std::string FormatViewerPage(const std::filesystem::path& dir, const ViewerOptions& options,
                             ViewerSummary* summary = nullptr);

// Writes the page atomically to options.out (default DIR/view.html); nothing on an error.
ViewerSummary WriteViewer(const std::filesystem::path& dir, const ViewerOptions& options = {});

}  // namespace rotorlab::report
