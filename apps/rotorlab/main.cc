// rotorlab: simulate, compare and tune quadrotor flight controllers under disturbances.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>
#include <vector>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "rotorlab/config/config_error.h"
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

// "list, describe, validate, ...": the subcommands, in the order --help shows them.
std::string CommandNames(const CLI::App& app) {
  std::string out;
  for (const CLI::App* cmd : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (!out.empty()) out += ", ";
    out += cmd->get_name();
  }
  return out;
}

// The first word of the command line that is not an option (nor --plugin's PATH): the command.
// Empty when there is none.
std::string CommandWord(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") return i + 1 < argc ? argv[i + 1] : "";
    if (arg == "--plugin") {
      ++i;
      continue;
    }
    if (!arg.empty() && arg[0] == '-') continue;
    return std::string(arg);
  }
  return "";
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
  // CLI11 would answer `rotorlab bogus` with only "A subcommand is required".
  const std::string word = CommandWord(argc, argv);
  if (!word.empty() &&
      app.get_subcommands([&](const CLI::App* cmd) { return cmd->check_name(word); }).empty()) {
    fmt::print(stderr, "rotorlab: unknown command '{}'; commands: {}\n", rotorlab::EchoValue(word),
               CommandNames(app));
    return rotorlab::cli::kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const rotorlab::ConfigError& e) {
    // An option's value refused while parsing (integer_options.h): bad input, in the one-line
    // form every other bad input has.
    fmt::print(stderr, "{}\n", e.what());
    return rotorlab::cli::kExitBadInput;
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input: one line naming the problem, exit 2.
    if (word.empty() && app.get_subcommands().empty() &&
        dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
      fmt::print(stderr, "rotorlab: a command is required; commands: {} (rotorlab --help)\n",
                 CommandNames(app));
      return rotorlab::cli::kExitBadInput;
    }
    fmt::print(stderr, "rotorlab: {}\n", e.what());
    if (e.get_exit_code() == 0) return 0;
    return rotorlab::cli::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "rotorlab: {}\n", e.what());
    return rotorlab::cli::kExitFailure;
  }
  return exit_code;
}
