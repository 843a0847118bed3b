#include "rotorlab/config/config_error.h"

#include <fmt/format.h>

#include <utility>

namespace rotorlab {

std::string EchoValue(std::string_view text) {
  std::string out;
  std::size_t shown = 0;  // characters (UTF-8 sequences count once) written so far
  std::size_t i = 0;
  for (; i < text.size() && shown < kMaxEchoChars; ++shown) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      // One whole UTF-8 sequence (a lead byte and its continuation bytes), never half of one.
      out += text[i];
      while (i + 1 < text.size() && (static_cast<unsigned char>(text[i + 1]) & 0xC0) == 0x80) {
        out += text[++i];
      }
    }
    ++i;
  }
  if (i < text.size()) out += fmt::format("... ({} bytes)", text.size());
  return out;
}

std::string ConfigError::Format(const std::string& file, int line, const std::string& key,
                                const std::string& reason) {
  // fmt rather than operator+ chains: GCC 12 -O3 raises a false -Wrestrict on the latter.
  const std::string where = line > 0 ? fmt::format("{}:{}", file, line) : file;
  if (key.empty()) return fmt::format("{}: {}", where, reason);
  // A key can be the user's text too (a --set without '='): cut like any echoed value.
  return fmt::format("{}: {}: {}", where, EchoValue(key), reason);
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
