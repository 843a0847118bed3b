// rotorlab: simulate, compare and tune quadrotor flight controllers under disturbances.
#include <cstdio>
#include <exception>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "rotorlab_version.h"

namespace {

// Every run of an experiment allocates and frees the same large buffers (the 1-kHz log, the
// metrics' signal arrays: ~1 MB each). With glibc's defaults those come from fresh mmap'ed pages
// each time and half the run time went to page faults (measured: 20 S1 runs 4.05 s -> 2.15 s).
// Serving them from the heap and keeping freed memory mapped costs no extra peak memory.
void TuneAllocatorForBatchRuns() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  TuneAllocatorForBatchRuns();
  CLI::App app{"rotorlab: simulate, compare and tune quadrotor flight controllers"};
  app.set_version_flag("--version", std::string("rotorlab ") + ROTORLAB_VERSION + " (" +
                                        ROTORLAB_GIT_DESCRIBE + ", " + ROTORLAB_COMPILER + ")");
  app.require_subcommand(1);
  int exit_code = rotorlab::cli::kExitOk;
  rotorlab::cli::RegisterList(app, exit_code);
  rotorlab::cli::RegisterValidate(app, exit_code);
  rotorlab::cli::RegisterSimulate(app, exit_code);
  rotorlab::cli::RegisterReplay(app, exit_code);
  rotorlab::cli::RegisterAnalyze(app, exit_code);
  rotorlab::cli::RegisterExportFll(app, exit_code);
  rotorlab::cli::RegisterRun(app, exit_code);
  rotorlab::cli::RegisterReproduce(app, exit_code);
  rotorlab::cli::RegisterTune(app, exit_code);
  rotorlab::cli::RegisterSweep(app, exit_code);
  rotorlab::cli::RegisterMerge(app, exit_code);
  rotorlab::cli::RegisterReport(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input: one line naming the problem, exit 2.
    fmt::print(stderr, "rotorlab: {}\n", e.what());
    if (e.get_exit_code() == 0) return 0;
    return rotorlab::cli::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab: {}\n", e.what());
    return rotorlab::cli::kExitFailure;
  }
  return exit_code;
}
