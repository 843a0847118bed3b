#pragma once
// Pieces shared by the subcommands that run many simulations (run, reproduce, sweep, tune, merge).

#include <atomic>
#include <stdexcept>
#include <string_view>

namespace rotorlab {
struct ScenarioParams;
}  // namespace rotorlab

namespace rotorlab::cli {

// One stderr line per channel whose sliding-mode switching gain is below the disturbance bound of
// the scenario (sim/gain_check.h): "FILE: warning: controller.x.k = 0.5 m/s^2 is below ...". A
// warning, not an error: validate and analyze still exit 0.
void PrintGainWarnings(std::string_view file, const ScenarioParams& scenario);

// Bad input found before anything is written: one line on stderr, exit 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// While one is alive, SIGINT and SIGTERM set Flag() (runners poll it and stop after the runs in
// flight, so finished results are kept); a second signal ends the process the usual way.
// Restore() (or the destructor) puts the previous handlers back.
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  static std::atomic<bool>& Flag();
  void Restore();

 private:
  using Handler = void (*)(int);
  Handler old_int_ = nullptr;
  Handler old_term_ = nullptr;
  bool installed_ = false;
};

}  // namespace rotorlab::cli
