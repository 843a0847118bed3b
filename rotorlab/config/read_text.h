#pragma once
// Internal to the config module: a whole input file as text, or a ConfigError "FILE: cannot read:
// REASON". Only regular files are read (a FIFO would block for ever, /dev/zero would fill memory,
// a folder is not "empty"), and only up to a size limit (docs/scenario-format.md "Limits").

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>

#include "rotorlab/config/config_error.h"

namespace rotorlab::config_internal {

// The largest YAML file (scenario, experiment, controller file) rotorlab reads: far above any real
// one (the shipped ones are under 20 KiB), far below what a mistaken path (a log, a disk image)
// would cost to parse.
inline constexpr std::uintmax_t kMaxYamlFileBytes = std::uintmax_t{16} << 20;  // 16 MiB
// The largest rotor-command CSV (`replay --commands`): a 1-kHz hour of commands is ~200 MB.
inline constexpr std::uintmax_t kMaxCommandFileBytes = std::uintmax_t{512} << 20;  // 512 MiB

// "16 MiB" for the limits above.
inline std::string FormatByteLimit(std::uintmax_t bytes) {
  if (bytes % (std::uintmax_t{1} << 20) == 0) return fmt::format("{} MiB", bytes >> 20);
  return fmt::format("{} bytes", bytes);
}

// What a non-regular file is, for "cannot read: ..." messages.
inline std::string FileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(mode)) return "is a character device, not a regular file";
  if (S_ISBLK(mode)) return "is a block device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

// Reads the regular file `path` (at most `max_bytes`) into `text`; on failure returns the reason
// ("No such file or directory", "is a FIFO (named pipe), not a regular file", "is 20 MiB ...").
inline std::optional<std::string> TryReadTextFile(const std::filesystem::path& path,
                                                  std::uintmax_t max_bytes, std::string& text) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer; fstat then refuses
  // it. O_NOCTTY: a terminal device never becomes the controlling terminal.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return std::string(std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return std::string(std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return FileKind(st.st_mode);
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes) {
    return fmt::format("is {} bytes; the limit is {}", size, FormatByteLimit(max_bytes));
  }
  text.clear();
  text.reserve(static_cast<std::size_t>(size));
  char buffer[65536];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      return std::string(std::strerror(errno));
    }
    if (n == 0) break;
    // The file may grow while it is read: the limit holds for what is read, not for st_size.
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      return fmt::format("is over {} bytes; the limit is {}", max_bytes,
                         FormatByteLimit(max_bytes));
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return std::nullopt;
}

inline std::string ReadTextFile(const std::filesystem::path& path,
                                std::uintmax_t max_bytes = kMaxYamlFileBytes) {
  std::string text;
  if (const std::optional<std::string> why = TryReadTextFile(path, max_bytes, text)) {
    throw ConfigError(path.string(), 0, "", fmt::format("cannot read: {}", *why));
  }
  return text;
}

}  // namespace rotorlab::config_internal
