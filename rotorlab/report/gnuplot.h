#pragma once
// Running gnuplot (Debian gnuplot-nox; the pngcairo and svg terminals) on the report's figure
// scripts as child processes, a few at a time. The report's only external program.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rotorlab::report {

// gnuplot is missing or failed: not bad input, an environment or internal problem (exit code 1).
class ToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `name` looked up on PATH (a name containing '/' is taken as a path); nullopt when there is no
// such executable file.
std::optional<std::filesystem::path> FindProgram(std::string_view name);

// Runs `program` on `scripts` (file names in `dir`, which is the children's working directory),
// spread over at most `jobs` processes that each run their share in one gnuplot session. Throws
// ToolError when a process cannot start, is killed or exits non-zero, with the script and the
// first lines gnuplot wrote to stderr. gnuplot's warnings (exit 0) are returned, one per line.
std::vector<std::string> RunGnuplot(const std::filesystem::path& program,
                                    const std::filesystem::path& dir,
                                    const std::vector<std::string>& scripts, int jobs);

}  // namespace rotorlab::report
