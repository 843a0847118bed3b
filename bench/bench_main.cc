// The suite's main (issue 8, bench/README.md): Google Benchmark's own flags, plus
// --rotorlab_cli=PATH for the CLI the memory benchmark runs, and a few lines of context in the
// output (the build this suite measures, the machine's load when it started).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "bench_support.h"

namespace {

std::filesystem::path DefaultCliPath() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("rotorlab") : self.parent_path() / "rotorlab";
}

// The 1-, 5- and 15-minute load averages: timings on a busy machine say so.
std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  if (!(in >> one >> five >> fifteen)) return "unknown";
  return one + " " + five + " " + fifteen;
}

}  // namespace

int main(int argc, char** argv) {
  constexpr std::string_view kCliFlag = "--rotorlab_cli=";
  std::filesystem::path cli = DefaultCliPath();
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with(kCliFlag)) {
      cli = std::string(arg.substr(kCliFlag.size()));
    } else {
      args.push_back(argv[i]);
    }
  }
  rotorlab::bench::SetCliPath(cli);
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);

  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::AddCustomContext("rotorlab_build_type", ROTORLAB_BENCH_BUILD_TYPE);
  benchmark::AddCustomContext("rotorlab_cxx_flags", ROTORLAB_BENCH_CXX_FLAGS);
  benchmark::AddCustomContext("rotorlab_cli", cli.string());
  benchmark::AddCustomContext("load_average_at_start", LoadAverage());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
