#include "progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace rotorlab::cli {

ExperimentProgress::Mode ExperimentProgress::DefaultMode(bool quiet) {
  if (quiet) return Mode::kQuiet;
  return isatty(fileno(stderr)) ? Mode::kBar : Mode::kLines;
}

ExperimentProgress::ExperimentProgress(Mode mode, std::size_t total,
                                       std::map<std::string, std::size_t> runs_per_scenario,
                                       const std::map<std::string, std::size_t>& already_done)
    : mode_(mode),
      total_(total),
      per_scenario_total_(std::move(runs_per_scenario)),
      per_scenario_done_(already_done),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {
  for (const auto& [name, n] : already_done) done_ += n;
  done_at_start_ = done_;
  if (mode_ == Mode::kBar) DrawBar();
}

std::string FormatDuration(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{:02}:{:02}", s / 60, s % 60);
}

void ExperimentProgress::DrawBar() {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t fresh = done_ - done_at_start_;
  const std::size_t left = total_ - done_;
  std::string eta = "--:--";
  if (fresh > 0)
    eta = FormatDuration(elapsed / static_cast<double>(fresh) * static_cast<double>(left));
  constexpr int kWidth = 30;
  const int filled =
      total_ > 0
          ? static_cast<int>(kWidth * static_cast<double>(done_) / static_cast<double>(total_))
          : kWidth;
  fmt::print(stderr, "\r[{}{}] {}/{} runs  {} elapsed  ETA {} ", std::string(filled, '#'),
             std::string(kWidth - filled, ' '), done_, total_, FormatDuration(elapsed), eta);
  std::fflush(stderr);
  drawn_ = true;
}

void ExperimentProgress::RunFinished(const std::string& scenario) {
  ++done_;
  const std::size_t scenario_done = ++per_scenario_done_[scenario];
  if (mode_ == Mode::kBar) {
    const auto now = std::chrono::steady_clock::now();
    // Redraw at most ten times a second, and always for the last run.
    if (done_ == total_ || now - last_draw_ > std::chrono::milliseconds(100)) {
      last_draw_ = now;
      DrawBar();
    }
  } else if (mode_ == Mode::kLines) {
    const auto it = per_scenario_total_.find(scenario);
    if (it != per_scenario_total_.end() && scenario_done == it->second) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      fmt::print(stderr, "{}: {} runs done ({}/{} in all, {} elapsed)\n", scenario, it->second,
                 done_, total_, FormatDuration(elapsed));
    }
  }
}

void ExperimentProgress::Finish() {
  if (mode_ == Mode::kBar && drawn_) fmt::print(stderr, "\n");
}

}  // namespace rotorlab::cli
