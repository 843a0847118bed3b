#include "rotorlab/report/gnuplot.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace rotorlab::report {
namespace {

namespace fs = std::filesystem;

bool IsExecutableFile(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

std::vector<std::string> Lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

struct Child {
  pid_t pid = -1;
  fs::path log;
  std::vector<std::string> scripts;
};

}  // namespace

std::optional<std::filesystem::path> FindProgram(std::string_view name) {
  if (name.empty()) return std::nullopt;
  if (name.find('/') != std::string_view::npos) {
    const fs::path p(name);
    if (IsExecutableFile(p)) return fs::absolute(p);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::string_view dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  while (true) {
    const std::size_t colon = dirs.find(':');
    const std::string_view dir = dirs.substr(0, colon);
    const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / std::string(name);
    if (IsExecutableFile(candidate)) return fs::absolute(candidate);
    if (colon == std::string_view::npos) break;
    dirs.remove_prefix(colon + 1);
  }
  return std::nullopt;
}

std::vector<std::string> RunGnuplot(const std::filesystem::path& program,
                                    const std::filesystem::path& dir,
                                    const std::vector<std::string>& scripts, int jobs) {
  const std::size_t n = std::max<std::size_t>(
      1, std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)), scripts.size()));
  std::vector<Child> children(n);
  for (std::size_t i = 0; i < scripts.size(); ++i) children[i % n].scripts.push_back(scripts[i]);

  const auto reap = [&](std::size_t started) {
    for (std::size_t i = 0; i < started; ++i) {
      if (children[i].pid > 0) ::waitpid(children[i].pid, nullptr, 0);
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    Child& c = children[i];
    c.log = dir / fmt::format(".gnuplot-{}.log", i);
    // Everything the child needs is prepared here: between fork and exec it only calls
    // async-signal-safe functions.
    std::vector<std::string> args = {program.string()};
    args.insert(args.end(), c.scripts.begin(), c.scripts.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int err = ::open(c.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int null = ::open("/dev/null", O_RDWR | O_CLOEXEC);
    if (err < 0 || null < 0) {
      const int e = errno;
      if (err >= 0) ::close(err);
      if (null >= 0) ::close(null);
      reap(i);
      throw ToolError(fmt::format("{}: cannot create: {}", c.log.string(), std::strerror(e)));
    }
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(dir.c_str()) != 0 || ::dup2(null, 0) < 0 || ::dup2(null, 1) < 0 ||
          ::dup2(err, 2) < 0) {
        ::_exit(126);
      }
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(err);
    ::close(null);
    if (pid < 0) {
      const int e = errno;
      reap(i);
      throw ToolError(fmt::format("cannot start {}: {}", program.string(), std::strerror(e)));
    }
    c.pid = pid;
  }

  std::string failure;
  std::vector<std::string> warnings;
  for (Child& c : children) {
    int status = 0;
    while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::vector<std::string> lines = Lines(c.log);
    std::error_code ec;
    fs::remove(c.log, ec);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (ok) {
      warnings.insert(warnings.end(), lines.begin(), lines.end());
      continue;
    }
    if (!failure.empty()) continue;
    std::string what;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
      what = fmt::format("cannot run {}", program.string());
    } else if (WIFSIGNALED(status)) {
      what = fmt::format("{} was killed by signal {}", program.string(), WTERMSIG(status));
    } else {
      what = fmt::format("{} failed (exit {})", program.string(),
                         WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    std::string detail;
    for (std::size_t k = 0; k < lines.size() && k < 3; ++k) {
      detail += (detail.empty() ? "" : " | ") + lines[k];
    }
    failure = fmt::format("{} on the figure scripts in {}{}{}", what, dir.string(),
                          detail.empty() ? "" : ": ", detail);
  }
  if (!failure.empty()) throw ToolError(failure);
  return warnings;
}

}  // namespace rotorlab::report
