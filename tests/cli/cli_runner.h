#pragma once
// Running build/bin/rotorlab as a user would, for the CLI tests: a fresh temporary folder per
// test, the exit code, stdout and stderr of each command, and small file helpers.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rotorlab::cli_test {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Regular files called `name` anywhere under `dir` (0 when `dir` does not exist).
inline int CountFiles(const fs::path& dir, const std::string& name) {
  if (!fs::exists(dir)) return 0;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() == name) ++n;
  }
  return n;
}

inline int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += (c == '\n');
  return n;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id keeps concurrent test runs (other build trees, ctest -j) apart.
    dir_ = fs::temp_directory_path() / ("rotorlab-" + std::string(info->test_suite_name()) + "-" +
                                        info->name() + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // `args` after the program name, as a shell would split them; stdin is /dev/null.
  Result Run(const std::string& args) { return RunShell(std::string(ROTORLAB_CLI) + " " + args); }

  // A whole shell command line (a wrapper such as mpirun in front of the CLI, say), its output
  // kept in `name`-stdout.txt and `name`-stderr.txt; stdin is /dev/null.
  Result RunShell(const std::string& command, const std::string& name = "") {
    const std::string prefix = name.empty() ? "" : name + "-";
    const fs::path out = dir_ / (prefix + "stdout.txt"), err = dir_ / (prefix + "stderr.txt");
    const std::string cmd = command + " >" + out.string() + " 2>" + err.string() + " </dev/null";
    const int status = std::system(cmd.c_str());
    Result r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = ReadFile(out);
    r.err = ReadFile(err);
    return r;
  }

  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  fs::path dir_;
};

}  // namespace rotorlab::cli_test
