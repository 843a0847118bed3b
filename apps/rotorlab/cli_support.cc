#include "cli_support.h"

#include <fmt/format.h>

#include <csignal>

#include "rotorlab/sim/gain_check.h"

namespace rotorlab::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void HandleStopSignal(int /*signal*/) {
  g_stop.store(true);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

void PrintGainWarnings(std::string_view file, const ScenarioParams& scenario) {
  for (const GainShortfall& g : SwitchingGainShortfalls(scenario)) {
    fmt::print(stderr, "{}: warning: {}\n", file, FormatShortfall(g));
  }
}

std::atomic<bool>& StopOnSignal::Flag() {
  return g_stop;
}

StopOnSignal::StopOnSignal() {
  g_stop.store(false);
  old_int_ = std::signal(SIGINT, HandleStopSignal);
  old_term_ = std::signal(SIGTERM, HandleStopSignal);
  installed_ = true;
}

StopOnSignal::~StopOnSignal() {
  Restore();
}

void StopOnSignal::Restore() {
  if (!installed_) return;
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
  installed_ = false;
}

}  // namespace rotorlab::cli
