// `rotorlab view DIR [--out FILE]` (issue 17, docs/viewer.md): a self-contained HTML page that
// plays the flights of a simulate or experiment folder back in 3-D (rotorlab/report/viewer.h).
#include <fmt/format.h>

#include <memory>
#include <string>

#include "commands.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/report/gnuplot.h"
#include "rotorlab/report/results.h"
#include "rotorlab/report/viewer.h"

namespace rotorlab::cli {
namespace {

struct ViewCliOptions {
  std::string dir;
  std::string out;
  bool quiet = false;
};

}  // namespace

void RegisterView(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<ViewCliOptions>();
  auto* cmd = app.add_subcommand(
      "view", "Write a 3-D viewer page (HTML) for a simulate or experiment output folder");
  cmd->add_option("dir", opt->dir, "a rotorlab simulate folder (log.csv) or experiment folder")
      ->required();
  cmd->add_option("--out", opt->out, "the page to write (default: DIR/view.html)");
  cmd->add_flag("--quiet", opt->quiet, "no summary line on stdout");
  cmd->callback([opt, &exit_code] {
    try {
      report::ViewerOptions options;
      options.out = opt->out;
      const report::ViewerSummary s = report::WriteViewer(opt->dir, options);
      if (!opt->quiet) {
        fmt::print("view: {} scenario{}, {} run{}, {} samples -> {}\n", s.scenarios,
                   s.scenarios == 1 ? "" : "s", s.runs, s.runs == 1 ? "" : "s", s.samples,
                   s.file.string());
      }
      exit_code = kExitOk;
    } catch (const report::ReportInputError& e) {
      fmt::print(stderr, "rotorlab view: {}\n", e.what());
      exit_code = kExitBadInput;
    } catch (const io::FolderRefused& e) {
      fmt::print(stderr, "rotorlab view: {}\n", e.what());
      exit_code = kExitBadInput;
    } catch (const std::exception& e) {
      fmt::print(stderr, "rotorlab view: {}\n", e.what());
      exit_code = kExitFailure;
    }
  });
}

}  // namespace rotorlab::cli
