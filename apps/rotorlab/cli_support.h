#pragma once
// Pieces shared by the subcommands that run many simulations (run, reproduce, sweep, tune, merge).

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rotorlab {
struct ScenarioParams;
namespace io {
class OutputFolder;
}  // namespace io
}  // namespace rotorlab

namespace rotorlab::cli {

// One stderr line per channel whose sliding-mode switching gain is below the disturbance bound of
// the scenario (sim/gain_check.h): "FILE: warning: controller.x.k = 0.5 m/s^2 is below ...". A
// warning, not an error: validate and analyze still exit 0.
void PrintGainWarnings(std::string_view file, const ScenarioParams& scenario);

// An exception's message for the user. A std::filesystem::filesystem_error becomes "PATH: what
// failed: OS reason" (libstdc++'s own text puts the path last, in brackets); any other is what().
std::string DescribeIoError(const std::exception& e);

// The memory this process may use: the physical memory, or the address-space limit (RLIMIT_AS,
// `ulimit -v`) when that is lower.
std::uint64_t MemoryLimitBytes();

// "12.3 GB", "45.0 MB": bytes in decimal units, for messages.
std::string FormatBytes(std::uint64_t bytes);

// Empty when `runs_at_once` runs of `scenario` held at once (one per worker thread) fit within
// MemoryLimitBytes(); otherwise why not: the bytes needed, from horizon_s, rates.log_hz and the
// log's columns (docs/log-format.md#memory), and the limit.
std::string RunMemoryShortfall(const ScenarioParams& scenario, std::uint64_t runs_at_once);

// Bad input found before anything is written: one line on stderr, exit 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Opens a command's output folder with `open` (io/output_folder.h). A refusal is printed as
// "rotorlab COMMAND: reason" and sets `exit_code` to 2, any other failure to 1; null then.
std::unique_ptr<io::OutputFolder> OpenOutputFolder(
    std::string_view command, int& exit_code,
    const std::function<std::unique_ptr<io::OutputFolder>()>& open);

// While one is alive, SIGINT, SIGTERM, SIGHUP and SIGUSR1 set Flag() (runners poll it and stop
// after the runs in flight, so finished results are kept); a second signal ends the process the
// usual way. Restore() (or the destructor) puts the previous handlers back.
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
  Handler old_hup_ = nullptr;
  Handler old_usr1_ = nullptr;
  bool installed_ = false;
};

}  // namespace rotorlab::cli
