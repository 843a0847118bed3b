#pragma once
// The one parser of an override key ("dotted.key=value" in --set, --grid, --param and experiment
// files): list indices may be written "a.0.b" or "a[0].b"; the canonical form is "a[0].b", the form
// the scenario reader names keys in. Sweeps compare keys in it, the experiment reader reports them
// in it, the scenario reader walks the YAML tree along its parts.

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rotorlab {

// A key's parts: names and list indices ("a[0].b" -> "a", 0, "b").
using OverrideKeyPart = std::variant<std::string, std::size_t>;

// The key of "key=value" (all of `spec` when it has no '=').
inline std::string_view OverrideKeyOf(std::string_view spec) {
  return spec.substr(0, spec.find('='));
}

// The parts of `key`, or nullopt when it is malformed (an empty part, a stray ']', an index that
// does not fit a size_t).
inline std::optional<std::vector<OverrideKeyPart>> ParseOverrideKey(std::string_view key) {
  std::string normalized(key);
  std::replace(normalized.begin(), normalized.end(), '[', '.');
  std::vector<OverrideKeyPart> parts;
  std::string_view rest = normalized;
  while (true) {
    const std::size_t dot = rest.find('.');
    std::string_view part = rest.substr(0, dot);
    if (!part.empty() && part.back() == ']') part.remove_suffix(1);
    if (part.empty() || part.find(']') != std::string_view::npos) return std::nullopt;
    if (std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
      if (ec != std::errc{} || end != part.data() + part.size()) return std::nullopt;
      parts.emplace_back(index);
    } else {
      parts.emplace_back(std::string(part));
    }
    if (dot == std::string_view::npos) break;
    rest = rest.substr(dot + 1);
  }
  return parts;
}

// "a.b" + index 2 -> "a.b[2]"; parts joined as the readers name keys.
inline std::string JoinOverrideKey(const std::vector<OverrideKeyPart>& parts) {
  std::string out;
  for (const OverrideKeyPart& part : parts) {
    if (const auto* index = std::get_if<std::size_t>(&part)) {
      out += '[';
      out += std::to_string(*index);
      out += ']';
    } else {
      if (!out.empty()) out += '.';
      out += std::get<std::string>(part);
    }
  }
  return out;
}

// The canonical spelling of `key`; a malformed key is returned as written (the reader that applies
// it reports it).
inline std::string CanonicalOverrideKey(std::string_view key) {
  const std::optional<std::vector<OverrideKeyPart>> parts = ParseOverrideKey(key);
  return parts ? JoinOverrideKey(*parts) : std::string(key);
}

}  // namespace rotorlab
