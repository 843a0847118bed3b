#include "cli_support.h"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <limits>

#include "commands.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/io/output_folder.h"
#include "rotorlab/sim/gain_check.h"
#include "rotorlab/sim/run_memory.h"

namespace rotorlab::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void HandleStopSignal(int /*signal*/) {
  g_stop.store(true);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::signal(SIGHUP, SIG_DFL);
  std::signal(SIGUSR1, SIG_DFL);
}

}  // namespace

void PrintGainWarnings(std::string_view file, const ScenarioParams& scenario) {
  for (const GainShortfall& g : SwitchingGainShortfalls(scenario)) {
    fmt::print(stderr, "{}: warning: {}\n", file, FormatShortfall(g));
  }
}

std::string DescribeIoError(const std::exception& e) {
  const auto* fe = dynamic_cast<const std::filesystem::filesystem_error*>(&e);
  if (fe == nullptr) return e.what();
  // libstdc++: "filesystem error: WHAT: REASON [PATH1] [PATH2]".
  std::string what = fe->what();
  constexpr std::string_view kPrefix = "filesystem error: ";
  if (what.starts_with(kPrefix)) what.erase(0, kPrefix.size());
  if (!fe->path1().empty()) {
    const std::size_t bracket = what.find(" [");
    if (bracket != std::string::npos) what.erase(bracket);
    return fmt::format("{}: {}", fe->path1().string(), what);
  }
  return what;
}

std::uint64_t MemoryLimitBytes() {
  std::uint64_t limit = std::numeric_limits<std::uint64_t>::max();
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) {
    limit = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
  }
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    limit = std::min<std::uint64_t>(limit, as.rlim_cur);
  }
  return limit;
}

std::string FormatBytes(std::uint64_t bytes) {
  const double b = static_cast<double>(bytes);
  if (b >= 1e9) return fmt::format("{:.1f} GB", b / 1e9);
  if (b >= 1e6) return fmt::format("{:.1f} MB", b / 1e6);
  return fmt::format("{:.1f} kB", b / 1e3);
}

std::string RunMemoryShortfall(const ScenarioParams& scenario, std::uint64_t runs_at_once) {
  const RunMemory m = RunMemoryOf(scenario);
  const std::uint64_t limit = MemoryLimitBytes();
  const std::uint64_t per_run = m.total();
  const bool overflow =
      runs_at_once > 0 && per_run > std::numeric_limits<std::uint64_t>::max() / runs_at_once;
  const std::uint64_t need = overflow ? std::numeric_limits<std::uint64_t>::max()
                                      : per_run * std::max<std::uint64_t>(runs_at_once, 1);
  if (need <= limit) return {};
  const std::string log = fmt::format(
      "horizon_s = {} s at rates.log_hz = {} Hz is a log of {} rows x {} columns x 8 bytes = {}",
      scenario.horizon_s, scenario.rates.log_hz, m.log_rows, kLogColumnCount,
      FormatBytes(m.log_bytes));
  const std::string who =
      runs_at_once > 1
          ? fmt::format("{} runs at once (one per worker thread) need {} ({} each; {})",
                        runs_at_once, FormatBytes(need), FormatBytes(per_run), log)
          : fmt::format("the run needs {} ({})", FormatBytes(need), log);
  return fmt::format(
      "{}, more than the {} this process may use (physical memory, or ulimit -v); shorten "
      "horizon_s or lower rates.log_hz{}",
      who, FormatBytes(limit), runs_at_once > 1 ? " or --jobs" : "");
}

std::unique_ptr<io::OutputFolder> OpenOutputFolder(
    std::string_view command, int& exit_code,
    const std::function<std::unique_ptr<io::OutputFolder>()>& open) {
  try {
    return open();
  } catch (const io::FolderRefused& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    exit_code = kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab {}: {}\n", command, e.what());
    exit_code = kExitFailure;
  }
  return nullptr;
}

std::atomic<bool>& StopOnSignal::Flag() {
  return g_stop;
}

StopOnSignal::StopOnSignal() {
  g_stop.store(false);
  old_int_ = std::signal(SIGINT, HandleStopSignal);
  old_term_ = std::signal(SIGTERM, HandleStopSignal);
  old_hup_ = std::signal(SIGHUP, HandleStopSignal);  // a closed terminal or ssh session
  // What mpirun forwards to every rank (it aborts the job on SIGINT and SIGTERM itself, and then
  // exits 1 whatever the ranks return), and what Slurm's --signal sends before a time limit.
  old_usr1_ = std::signal(SIGUSR1, HandleStopSignal);
  installed_ = true;
}

StopOnSignal::~StopOnSignal() {
  Restore();
}

void StopOnSignal::Restore() {
  if (!installed_) return;
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
  std::signal(SIGHUP, old_hup_);
  std::signal(SIGUSR1, old_usr1_);
  installed_ = false;
}

}  // namespace rotorlab::cli
