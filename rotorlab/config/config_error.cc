#include "rotorlab/config/config_error.h"

#include <fmt/format.h>

#include <utility>

namespace rotorlab {

std::string ConfigError::Format(const std::string& file, int line, const std::string& key,
                                const std::string& reason) {
  // fmt rather than operator+ chains: GCC 12 -O3 raises a false -Wrestrict on the latter.
  const std::string where = line > 0 ? fmt::format("{}:{}", file, line) : file;
  if (key.empty()) return fmt::format("{}: {}", where, reason);
  return fmt::format("{}: {}: {}", where, key, reason);
}

ConfigError::ConfigError(std::string file, int line, std::string key, std::string reason)
    : ConfigError(std::move(file), line, std::move(key), std::move(reason), {}) {}

ConfigError::ConfigError(Location where, std::string reason)
    : ConfigError(std::move(where.file), where.line, std::move(where.key), std::move(reason)) {}

ConfigError::ConfigError(std::string file, int line, std::string key, std::string reason,
                         std::vector<std::string> messages)
    : std::runtime_error(Format(file, line, key, reason)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      reason_(std::move(reason)),
      messages_(std::move(messages)) {
  if (messages_.empty()) messages_.push_back(what());
}

}  // namespace rotorlab
