#pragma once
// Internal to the config module: the one YAML loader of the scenario, experiment and controller
// readers, and of --set values, with the limits of docs/scenario-format.md "Limits": one document,
// nesting at most kMaxYamlDepth levels, tags of the YAML core schema only, no alias to a node that
// contains it. Every problem is a ConfigError naming the file, the line and the key.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/config/config_error.h"

namespace rotorlab::config_internal {

// The deepest nesting of mappings and lists a YAML input may have (a scenario needs 4).
inline constexpr int kMaxYamlDepth = 64;

// A node that a YAML alias makes appear in two places (its anchor's place and each alias's):
// writing into it (a --set) would change every place at once.
struct SharedNode {
  std::string key;  // dotted key, as the readers spell it ("controller.x", "studies[0].params.a")
  int line = 0;     // 1-based line of the anchor or the alias
  int anchor_line = 0;  // 1-based line of the anchor the node shares
};

struct YamlDocument {
  YAML::Node root;                 // null for an empty document
  std::vector<SharedNode> shared;  // the anchored nodes that are aliased, and the aliases
};

// Parses `text` as exactly one YAML document. `what` names the file in messages ("scenario" ->
// "empty scenario file", "more than one YAML document (one scenario per file)").
YamlDocument LoadYamlDocument(std::string_view text, const std::string& source,
                              std::string_view what);

// A --set value: exactly one YAML scalar or flow collection (`3`, `[1, 2]`, `{name: pd}`), empty
// for null; a block collection, a second document (`---`), an anchor, an alias or a non-core tag is
// refused. Errors are ConfigError("--set", 0, key, reason).
YAML::Node ParseOverrideValue(std::string_view text, const std::string& key);

// One entry of a mapping, in file order.
struct MapEntry {
  std::string name;
  YAML::Node key;
  YAML::Node value;
};

// The error for the offending node, its dotted key and the reason (each reader places it its way).
using EntryFailure =
    std::function<ConfigError(const YAML::Node& at, const std::string& key, std::string reason)>;

// The entries of the mapping `map` at dotted key `path`: keys must be plain scalars and unique
// (yaml-cpp keeps duplicates; silently taking one would hide a typo).
std::vector<MapEntry> MapEntries(const YAML::Node& map, const std::string& path,
                                 const EntryFailure& fail);

}  // namespace rotorlab::config_internal
