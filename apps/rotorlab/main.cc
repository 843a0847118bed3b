// rotorlab: simulate, compare and tune quadrotor flight controllers under disturbances.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "rotorlab/plugin/plugin_loader.h"
#include "rotorlab/version.h"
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

// The plugins named by ROTORLAB_PLUGIN_PATH and by every `--plugin PATH` / `--plugin=PATH` on the
// command line, before or after the subcommand. They load before CLI11 parses anything, so that
// every command (list, describe, validate, simulate, run, sweep, tune, ...) sees their kinds.
void LoadPlugins(int argc, char** argv) {
  if (const char* env = std::getenv("ROTORLAB_PLUGIN_PATH"); env != nullptr && *env != '\0') {
    rotorlab::LoadPluginPath(env);
  }
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg == "--plugin") {
      if (i + 1 >= argc) throw rotorlab::PluginError("--plugin: a PATH is required");
      rotorlab::LoadPlugin(argv[++i]);
    } else if (arg.starts_with("--plugin=")) {
      rotorlab::LoadPlugin(arg.substr(std::strlen("--plugin=")));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  TuneAllocatorForBatchRuns();
  try {
    LoadPlugins(argc, argv);
  } catch (const rotorlab::PluginError& e) {
    // A bad plugin is bad input: one line naming the file and the reason, nothing written.
    fmt::print(stderr, "rotorlab: {}\n", e.what());
    return rotorlab::cli::kExitBadInput;
  }
  CLI::App app{"rotorlab: simulate, compare and tune quadrotor flight controllers"};
  app.set_version_flag("--version", std::string("rotorlab ") + rotorlab::VersionString() + " (" +
                                        ROTORLAB_GIT_DESCRIBE + ", " + ROTORLAB_COMPILER + ")");
  app.require_subcommand(1);
  // Loaded above; declared here so that CLI11 accepts it anywhere and lists it in --help.
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins,
                 "load a plugin (a shared library registering controllers, trajectories or "
                 "disturbances); repeatable, before or after the subcommand; also "
                 "ROTORLAB_PLUGIN_PATH (colon-separated files or folders of .so)")
      ->type_name("PATH");
  app.fallthrough();
  int exit_code = rotorlab::cli::kExitOk;
  rotorlab::cli::RegisterList(app, exit_code);
  rotorlab::cli::RegisterDescribe(app, exit_code);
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
  rotorlab::cli::RegisterView(app, exit_code);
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
