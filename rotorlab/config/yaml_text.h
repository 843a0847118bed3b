#pragma once
// Internal to the config module: the dotted-key and message helpers that the scenario reader and
// the experiment reader share, so both spell keys, positions and values the same way in errors.

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>

#include "rotorlab/config/config_error.h"

namespace rotorlab::config_internal {

// "a" + "b" -> "a.b"; "" + "b" -> "b".
inline std::string JoinKey(std::string_view path, std::string_view name) {
  if (path.empty()) return std::string(name);
  return fmt::format("{}.{}", path, name);
}

// "a" + 2 -> "a[2]".
inline std::string IndexKey(std::string_view path, std::size_t index) {
  return fmt::format("{}[{}]", path, index);
}

// True when `key` is `prefix` or lies under it ("a.b" and "a[0]" lie under "a"; everything lies
// under "").
inline bool IsUnder(std::string_view key, std::string_view prefix) {
  if (!key.starts_with(prefix)) return false;
  if (key.size() == prefix.size()) return true;
  const char next = key[prefix.size()];
  return next == '.' || next == '[';
}

// A node as a message shows it: 'text' (cut to kMaxEchoChars), a list, a mapping, null.
inline std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return fmt::format("'{}'", EchoValue(node.Scalar()));
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

// 1-based line of a node, 0 when unknown.
inline int LineOf(const YAML::Node& node) {
  return node.Mark().is_null() ? 0 : node.Mark().line + 1;
}

// "a, b, c".
template <class Names>
std::string JoinNames(const Names& names) {
  std::string out;
  for (const auto& name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

}  // namespace rotorlab::config_internal
