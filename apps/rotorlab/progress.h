#pragma once
// Progress of an experiment on stderr: a one-line bar (runs done / total, elapsed, ETA) redrawn in
// place when stderr is a terminal; otherwise one line per scenario label once all its runs are
// done; nothing with --quiet. Not thread-safe: the runner serialises its callbacks.

#include <chrono>
#include <cstddef>
#include <map>
#include <string>

namespace rotorlab::cli {

class ExperimentProgress {
 public:
  enum class Mode { kQuiet, kBar, kLines };
  static Mode DefaultMode(bool quiet);  // kBar when stderr is a terminal

  // `runs_per_scenario`: how many runs each scenario label has in total; `already_done` the runs
  // found complete (--resume), counted as done from the start.
  ExperimentProgress(Mode mode, std::size_t total,
                     std::map<std::string, std::size_t> runs_per_scenario,
                     const std::map<std::string, std::size_t>& already_done);

  void RunFinished(const std::string& scenario);
  // Ends the bar's line (no-op in the other modes).
  void Finish();

 private:
  void DrawBar();

  Mode mode_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t done_at_start_ = 0;
  std::map<std::string, std::size_t> per_scenario_total_;
  std::map<std::string, std::size_t> per_scenario_done_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  bool drawn_ = false;
};

// "1:02:03" or "02:03".
std::string FormatDuration(double seconds);

}  // namespace rotorlab::cli
