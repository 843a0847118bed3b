#pragma once
// Subcommands of the rotorlab CLI. Each Register* adds its CLI11 subcommand; the callback sets the
// process exit code. Exit codes: 0 success, 1 internal/IO failure, 2 bad input (one line on stderr).

#include <CLI/CLI.hpp>

namespace rotorlab::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

void RegisterList(CLI::App& app, int& exit_code);
void RegisterValidate(CLI::App& app, int& exit_code);
void RegisterSimulate(CLI::App& app, int& exit_code);

}  // namespace rotorlab::cli
