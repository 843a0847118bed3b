#pragma once
// Internal to the config module: a whole input file as text, or a ConfigError "FILE: cannot read:
// REASON" (missing, a directory, unreadable).

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "rotorlab/config/config_error.h"

namespace rotorlab::config_internal {

inline std::string ReadTextFile(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::FILE* file = std::fopen(source.c_str(), "rb");
  if (file == nullptr) {
    throw ConfigError(source, 0, "", fmt::format("cannot read: {}", std::strerror(errno)));
  }
  std::string text;
  char buffer[65536];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
  const bool failed = std::ferror(file) != 0;
  const int error = errno;
  std::fclose(file);
  if (failed) {
    throw ConfigError(source, 0, "", fmt::format("cannot read: {}", std::strerror(error)));
  }
  return text;
}

}  // namespace rotorlab::config_internal
