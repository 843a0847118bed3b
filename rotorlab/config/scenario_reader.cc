// YAML -> ScenarioParams (docs/scenario-format.md). Strict: unknown keys, wrong types, non-finite
// numbers and unknown names are errors; ranges are left to ScenarioParams::Validate(). Every error
// names the line of the offending key, which the reader remembers while converting (the YAML tree
// keeps a mark per node, but Validate() reports keys, not nodes).

#include "rotorlab/config/scenario_reader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "rotorlab/config/builtin.h"
#include "rotorlab/config/config_error.h"
#include "rotorlab/config/read_text.h"
#include "rotorlab/config/yaml_document.h"
#include "rotorlab/config/yaml_text.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/core/override_key.h"
#include "rotorlab/core/params.h"

namespace rotorlab {
namespace {

using config_internal::Describe;
using config_internal::IndexKey;
using config_internal::IsUnder;
using config_internal::JoinKey;
using config_internal::JoinNames;
using config_internal::MapEntry;

constexpr std::string_view kOverrideSource = "--set";

// The key one level up: "a.b[2]" -> "a.b" -> "a" -> "".
std::string_view ParentKey(std::string_view key) {
  const std::size_t pos = key.find_last_of(".[");
  return pos == std::string_view::npos ? std::string_view{} : key.substr(0, pos);
}

// ---- scalars (YAML 1.2 core schema, stricter: quoted text is never a number) ----

bool IsQuoted(const YAML::Node& node) {
  return node.Tag() == "!";
}

enum class NumberText { kNumber, kNonFinite, kNotANumber };

// [-+]? ( digits [. digits?] | . digits ) ([eE] [-+]? digits)?  or an infinity / NaN spelling.
NumberText ClassifyNumber(std::string_view s) {
  std::string_view body = s;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) body.remove_prefix(1);
  std::string lower(body);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == ".inf" || lower == "inf" || lower == "infinity" || lower == ".nan" ||
      lower == "nan") {
    return NumberText::kNonFinite;
  }
  std::size_t i = 0;
  auto digits = [&]() {
    const std::size_t start = i;
    while (i < body.size() && body[i] >= '0' && body[i] <= '9') ++i;
    return i - start;
  };
  const std::size_t int_digits = digits();
  std::size_t frac_digits = 0;
  if (i < body.size() && body[i] == '.') {
    ++i;
    frac_digits = digits();
  }
  if (int_digits == 0 && frac_digits == 0) return NumberText::kNotANumber;
  if (i < body.size() && (body[i] == 'e' || body[i] == 'E')) {
    ++i;
    if (i < body.size() && (body[i] == '+' || body[i] == '-')) ++i;
    if (digits() == 0) return NumberText::kNotANumber;
  }
  return i == body.size() ? NumberText::kNumber : NumberText::kNotANumber;
}

// ---- the converter ----

struct Location {
  std::string file;
  int line = 0;
};

using Entries = std::vector<MapEntry>;

class Reader {
 public:
  Reader(std::string source, std::vector<std::string> overridden)
      : source_(std::move(source)), overridden_(std::move(overridden)) {}

  // Where `key` was written: the line of the key itself, else of the nearest enclosing key that
  // was recorded; "--set" when it came from an override.
  Location Where(std::string_view key) const {
    for (std::string_view k = key; !k.empty(); k = ParentKey(k)) {
      const auto it = where_.find(k);
      if (it != where_.end()) return it->second;
    }
    return {IsOverridden(key) ? std::string(kOverrideSource) : source_, 0};
  }

  ConfigError Error(std::string_view key, std::string reason) const {
    Location loc = Where(key);
    return ConfigError(std::move(loc.file), loc.line, std::string(key), std::move(reason));
  }

  [[noreturn]] void Fail(std::string_view key, std::string reason) const {
    throw Error(key, std::move(reason));
  }

  void Record(const std::string& key, const YAML::Mark& mark) {
    if (IsOverridden(key) || mark.is_null()) {
      where_[key] = {std::string(kOverrideSource), 0};
    } else {
      where_[key] = {source_, mark.line + 1};
    }
  }

  // The entries of a mapping in file order (config_internal::MapEntries: plain, unique keys), with
  // each key's line recorded.
  Entries MapEntries(const YAML::Node& map, const std::string& path) {
    Entries out = config_internal::MapEntries(
        map, path, [&](const YAML::Node& at, const std::string& key, std::string reason) {
          if (!key.empty()) Record(key, at.Mark());
          return Error(key, std::move(reason));
        });
    for (const MapEntry& e : out) Record(JoinKey(path, e.name), e.key.Mark());
    return out;
  }

  Entries RequireMap(const YAML::Node& node, const std::string& key, std::string_view what) {
    if (!node.IsMap()) Fail(key, fmt::format("expected {}, got {}", what, Describe(node)));
    return MapEntries(node, key);
  }

  // Reads every entry of `entries` into the field of `object` (a struct `schema` declares) with
  // that key. `reserved` keys (the section's type/preset/name selector) were handled by the caller.
  void ReadFields(const Entries& entries, const std::string& path, const ParamSchema& schema,
                  void* object, std::string_view reserved, std::string_view what) {
    for (const auto& [name, key_node, value] : entries) {
      if (name == reserved) continue;
      const ParamField* field = schema.Find(name);
      if (field == nullptr) {
        std::vector<std::string_view> keys;
        if (!reserved.empty()) keys.push_back(reserved);
        for (const std::string_view k : schema.Keys()) keys.push_back(k);
        Fail(JoinKey(path, name),
             fmt::format("unknown key; valid keys {}: {}", what, JoinNames(keys)));
      }
      ReadField(value, JoinKey(path, name), *field, object);
    }
  }

  // The whole file.
  void ReadScenario(const YAML::Node& root, ScenarioParams& out) {
    ReadFields(MapEntries(root, ""), "", SchemaOf<ScenarioParams>(), &out, {}, "at the top level");
  }

 private:
  // ---- one case per declared field type ----
  void ReadField(const YAML::Node& node, const std::string& key, const ParamField& f,
                 void* object) {
    switch (f.type) {
      case ParamType::kReal:
        f.Ref<double>(object) = ReadNumber(node, key);
        return;
      case ParamType::kOptionalReal: {
        auto& out = f.Ref<std::optional<double>>(object);
        if (node.IsNull()) {
          out.reset();
        } else {
          out = ReadNumber(node, key);
        }
        return;
      }
      case ParamType::kInteger:
        f.Ref<int>(object) = ReadInteger<int>(node, key);
        return;
      case ParamType::kUnsigned:
        f.Ref<std::uint64_t>(object) = ReadInteger<std::uint64_t>(node, key);
        return;
      case ParamType::kBool:
        f.Ref<bool>(object) = ReadBool(node, key);
        return;
      case ParamType::kString:
        f.Ref<std::string>(object) = ScalarText(node, key, "a string");
        return;
      case ParamType::kVector:
        ReadNumbers(node, key, f.rows, static_cast<double*>(f.address(object)), 1);
        return;
      case ParamType::kMatrix: {
        if (!node.IsSequence() || node.size() != static_cast<std::size_t>(f.rows)) {
          const std::string got =
              node.IsSequence() ? fmt::format("a list of {}", node.size()) : Describe(node);
          Fail(key, fmt::format("expected a list of {} lists of {} numbers, got {}", f.rows, f.cols,
                                got));
        }
        // Eigen stores column-major: row r starts at r and its entries are `rows` apart.
        double* data = static_cast<double*>(f.address(object));
        for (int r = 0; r < f.rows; ++r) {
          ReadNumbers(node[static_cast<std::size_t>(r)], IndexKey(key, static_cast<std::size_t>(r)),
                      f.cols, data + r, f.rows);
        }
        return;
      }
      case ParamType::kEnum: {
        const std::string text = ScalarText(node, key, "a name");
        for (const EnumOption& option : f.options) {
          if (option.name == text) {
            f.set_enum(object, option.value);
            return;
          }
        }
        std::vector<std::string_view> names;
        for (const EnumOption& option : f.options) names.push_back(option.name);
        Fail(key, fmt::format("unknown value '{}'; valid values: {}", EchoValue(text),
                              JoinNames(names)));
      }
      case ParamType::kSection:
        ReadFields(RequireMap(node, key, "a mapping"), key, *f.section, f.address(object), {},
                   "in " + key);
        return;
      case ParamType::kPreset:
        ReadPreset(node, key, f, object);
        return;
      case ParamType::kKind:
        *static_cast<ParamsValue*>(f.address(object)) = ReadKind(node, key, f);
        return;
      case ParamType::kKindList: {
        f.list_clear(object);
        if (node.IsNull()) return;  // `disturbances:` with nothing after it
        if (!node.IsSequence()) {
          Fail(key,
               fmt::format("expected a list of {}s, got {}", f.registry->role(), Describe(node)));
        }
        for (std::size_t i = 0; i < node.size(); ++i) {
          const YAML::Node item = node[i];
          const std::string item_key = IndexKey(key, i);
          Record(item_key, item.Mark());
          f.list_append(object, ReadKind(item, item_key, f));
        }
        return;
      }
    }
  }

  // `airframe: paper` or `airframe: {preset: paper, mass_kg: 3, ...}`; a mapping without
  // `preset` starts from the first preset.
  void ReadPreset(const YAML::Node& node, const std::string& key, const ParamField& f,
                  void* object) {
    if (node.IsScalar()) {
      ApplyPreset(node.Scalar(), key, f, object);
      return;
    }
    const Entries entries = RequireMap(node, key, "a preset name or a mapping");
    std::string preset = f.presets().front().name;
    std::string preset_key = key;
    for (const auto& [name, key_node, value] : entries) {
      if (name == f.selector) {
        preset_key = JoinKey(key, name);
        preset = ScalarText(value, preset_key, "a preset name");
      }
    }
    ApplyPreset(preset, preset_key, f, object);
    ReadFields(entries, key, *f.section, f.address(object), f.selector, "in " + key);
  }

  void ApplyPreset(const std::string& name, const std::string& key, const ParamField& f,
                   void* object) {
    if (f.apply_preset(object, name)) return;
    std::vector<std::string> names;
    for (const PresetOption& p : f.presets()) names.push_back(p.name);
    Fail(key, fmt::format("unknown {} preset '{}'; valid presets: {}", f.key, EchoValue(name),
                          JoinNames(names)));
  }

  // A registered kind: `controller: pd` (where the role allows it) or a mapping with the
  // selector, whose other keys are that kind's parameters over its defaults.
  ParamsValue ReadKind(const YAML::Node& node, const std::string& key, const ParamField& f) {
    const KindRegistryBase& registry = *f.registry;
    const std::string& role = registry.role();
    Entries entries;
    std::string name;
    if (node.IsScalar() && f.scalar_shorthand) {
      name = node.Scalar();
    } else {
      entries = RequireMap(node, key,
                           f.scalar_shorthand
                               ? fmt::format("a {} name or a mapping with a '{}'", role, f.selector)
                               : fmt::format("a mapping with a '{}'", f.selector));
      name = SelectorText(entries, key, f.selector);
    }
    const KindInfo* kind = registry.FindInfo(name);
    const bool by_type = f.selector == "type";
    if (kind == nullptr) {
      Fail(node.IsScalar() ? key : JoinKey(key, f.selector),
           by_type ? fmt::format("unknown {} type '{}'; valid types: {}", role, EchoValue(name),
                                 registry.NameList())
                   : fmt::format("unknown {} '{}'; valid names: {}", role, EchoValue(name),
                                 registry.NameList()));
    }
    ParamsValue value(*kind);
    const std::string what = by_type ? fmt::format("for a {} {}", kind->name, role)
                                     : fmt::format("for {} {}", role, kind->name);
    ReadFields(entries, key, *kind->schema, value.data(), f.selector, what);
    return value;
  }

  // ---- scalars ----

  template <class T>
  T ReadInteger(const YAML::Node& node, const std::string& key) {
    const std::string text = ScalarText(node, key, "an integer");
    constexpr T kMin = std::numeric_limits<T>::min();
    constexpr T kMax = std::numeric_limits<T>::max();
    std::string_view digits = text;
    // An unsigned key (a seed) takes decimal digits only: no sign, as for --seed.
    if constexpr (std::is_unsigned_v<T>) {
      if (!digits.empty() && digits[0] == '-') {
        Fail(key, fmt::format("must be a non-negative integer, got {} (valid: {} to {})",
                              EchoValue(text), kMin, kMax));
      }
      if (IsQuoted(node) || digits.empty() ||
          digits.find_first_not_of("0123456789") != std::string_view::npos) {
        Fail(key, fmt::format("expected a decimal integer from {} to {}, got {}", kMin, kMax,
                              Describe(node)));
      }
    } else if (!digits.empty() && digits[0] == '+') {
      digits.remove_prefix(1);
    }
    T value{};
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) {
      Fail(key, fmt::format("integer {} out of range [{}, {}]", EchoValue(text), kMin, kMax));
    }
    if (ec != std::errc{} || end != digits.data() + digits.size() || IsQuoted(node)) {
      Fail(key, fmt::format("expected an integer, got {}", Describe(node)));
    }
    return value;
  }

  bool ReadBool(const YAML::Node& node, const std::string& key) {
    const std::string text = ScalarText(node, key, "true or false");
    if (!IsQuoted(node) && (text == "true" || text == "True" || text == "TRUE")) return true;
    if (!IsQuoted(node) && (text == "false" || text == "False" || text == "FALSE")) return false;
    Fail(key, fmt::format("expected true or false, got {}", Describe(node)));
  }

  // A list of exactly `n` numbers into out[0], out[stride], ...
  void ReadNumbers(const YAML::Node& node, const std::string& key, int n, double* out, int stride) {
    if (!node.IsSequence() || node.size() != static_cast<std::size_t>(n)) {
      const std::string got =
          node.IsSequence() ? fmt::format("a list of {}", node.size()) : Describe(node);
      Fail(key, fmt::format("expected a list of {} numbers, got {}", n, got));
    }
    for (int i = 0; i < n; ++i) {
      out[i * stride] =
          ReadNumber(node[static_cast<std::size_t>(i)], IndexKey(key, static_cast<std::size_t>(i)));
    }
  }

  bool IsOverridden(std::string_view key) const {
    return std::any_of(overridden_.begin(), overridden_.end(),
                       [&](const std::string& o) { return IsUnder(key, o); });
  }

  std::string ScalarText(const YAML::Node& node, const std::string& key, std::string_view what) {
    if (!node.IsScalar()) Fail(key, fmt::format("expected {}, got {}", what, Describe(node)));
    return node.Scalar();
  }

  double ReadNumber(const YAML::Node& node, const std::string& key) {
    const std::string text = ScalarText(node, key, "a number");
    const NumberText kind = IsQuoted(node) ? NumberText::kNotANumber : ClassifyNumber(text);
    if (kind == NumberText::kNonFinite) {
      Fail(key, fmt::format("{} must be finite", EchoValue(text)));
    }
    if (kind == NumberText::kNotANumber) {
      Fail(key, fmt::format("expected a number, got {}", Describe(node)));
    }
    std::string_view digits = text;
    if (digits[0] == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) {
      // from_chars also reports underflow as out of range; only overflow is an error.
      if (std::abs(std::strtod(text.c_str(), nullptr)) > 1.0) {
        Fail(key, fmt::format("{} must be finite (it overflows a double)", EchoValue(text)));
      }
      value = std::strtod(text.c_str(), nullptr);
    } else if (ec != std::errc{} || end != digits.data() + digits.size()) {
      Fail(key, fmt::format("expected a number, got {}", Describe(node)));
    }
    return value;
  }

  // The required selector key of a section ("type", "name").
  std::string SelectorText(const Entries& entries, const std::string& key,
                           std::string_view selector) {
    for (const auto& [name, key_node, value] : entries) {
      if (name == selector) return ScalarText(value, JoinKey(key, name), "a name");
    }
    Fail(key, fmt::format("missing required key '{}'", selector));
  }

  std::string source_;
  std::vector<std::string> overridden_;
  std::map<std::string, Location, std::less<>> where_;
};

// ---- overrides ----

struct OverridePath {
  std::vector<OverrideKeyPart> parts;
  std::string canonical;  // "disturbances[0].start_s"
};

[[noreturn]] void FailOverride(std::string_view key, std::string reason) {
  throw ConfigError(std::string(kOverrideSource), 0, std::string(key), std::move(reason));
}

// The sections that accept a scalar shorthand (`airframe: paper`, `controller: pd`), and the key
// the scalar stands for; empty for any other key. Sections nest through plain sections only.
std::string_view ShorthandKey(std::string_view key) {
  const ParamSchema* schema = &SchemaOf<ScenarioParams>();
  while (true) {
    const std::size_t dot = key.find('.');
    const ParamField* f = schema->Find(key.substr(0, dot));
    if (f == nullptr) return {};
    if (dot == std::string_view::npos) {
      return f->scalar_shorthand ? std::string_view(f->selector) : std::string_view{};
    }
    if (f->type != ParamType::kSection) return {};
    schema = f->section;
    key.remove_prefix(dot + 1);
  }
}

bool HasKey(const YAML::Node& map, const std::string& name) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == name) return true;
  }
  return false;
}

// An override must not write into a node that a YAML alias shares (it would change every place
// the alias puts it): refused, naming the anchor's and the alias's lines.
void CheckNotShared(const std::string& canonical,
                    const std::vector<config_internal::SharedNode>& shared,
                    const std::string& source) {
  for (const config_internal::SharedNode& node : shared) {
    if (!IsUnder(canonical, node.key)) continue;
    const std::string where =
        node.line == node.anchor_line
            ? fmt::format("anchored on line {} of {}", node.line, source)
            : fmt::format("an alias on line {} of {} to the anchor on line {}", node.line, source,
                          node.anchor_line);
    FailOverride(canonical,
                 fmt::format("'{}' is shared through a YAML alias ({}); --set would change every "
                             "copy: write the value out in the file instead of the alias",
                             node.key.empty() ? std::string("the top level") : node.key, where));
  }
}

// Applies one "key=value" to the tree; returns the canonical key it set.
std::string ApplyOverride(YAML::Node& root, std::string_view spec,
                          const std::vector<config_internal::SharedNode>& shared,
                          const std::string& source) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string_view::npos) {
    FailOverride(spec, "expected dotted.key=value (e.g. airframe.mass_kg=3)");
  }
  const std::string_view key_text = spec.substr(0, eq);
  const std::optional<std::vector<OverrideKeyPart>> parts = ParseOverrideKey(key_text);
  if (!parts) {
    FailOverride(key_text, "malformed key (expected dotted.key=value, e.g. airframe.mass_kg=3)");
  }
  const OverridePath path{*parts, JoinOverrideKey(*parts)};
  CheckNotShared(path.canonical, shared, source);
  const YAML::Node value = config_internal::ParseOverrideValue(spec.substr(eq + 1), path.canonical);

  // yaml-cpp nodes are references: `cur.reset(child)` moves the cursor, `cur = x` would overwrite
  // the node it points at.
  YAML::Node cur;
  cur.reset(root);
  std::string here;  // canonical key of `cur`
  for (std::size_t i = 0; i < path.parts.size(); ++i) {
    const bool last = i + 1 == path.parts.size();
    if (const auto* index = std::get_if<std::size_t>(&path.parts[i])) {
      if (!cur.IsSequence()) {
        FailOverride(path.canonical, fmt::format("'{}' is not a list", here));
      }
      if (*index >= cur.size()) {
        FailOverride(path.canonical, fmt::format("index {} out of range: '{}' has {} entries",
                                                 *index, here, cur.size()));
      }
      here = IndexKey(here, *index);
      if (last) {
        cur[*index] = value;
      } else {
        YAML::Node next;
        next.reset(cur[*index]);
        cur.reset(next);
      }
      continue;
    }
    const std::string& name = std::get<std::string>(path.parts[i]);
    if (cur.IsNull()) {
      cur = YAML::Node(YAML::NodeType::Map);  // `plant:` with nothing after it
    } else if (cur.IsScalar() && !ShorthandKey(here).empty()) {
      YAML::Node expanded(YAML::NodeType::Map);
      expanded[std::string(ShorthandKey(here))] = cur;  // keeps the scalar's line
      cur = expanded;
    }
    if (!cur.IsMap()) {
      FailOverride(path.canonical, fmt::format("'{}' is {}, not a mapping", here,
                                               cur.IsSequence() ? "a list" : "a value"));
    }
    here = JoinKey(here, name);
    if (last) {
      cur[name] = value;
    } else {
      if (!HasKey(cur, name)) {
        if (std::holds_alternative<std::size_t>(path.parts[i + 1])) {
          FailOverride(path.canonical,
                       fmt::format("'{}' is not in the file, so it has no entries to index; set "
                                   "the whole list instead ({}=[...])",
                                   here, here));
        }
        cur[name] = YAML::Node(YAML::NodeType::Map);
      }
      YAML::Node next;
      next.reset(cur[name]);
      cur.reset(next);
    }
  }
  return path.canonical;
}

// "-1 must be in (0, 1000]"; "[0.01, 0.01, 0.5]: principal moments must satisfy ...".
std::string IssueReason(const ValidationIssue& issue) {
  if (issue.value.empty()) return issue.reason;
  const bool list = issue.value.find(',') != std::string::npos;
  const std::string value =
      list ? fmt::format("[{}]", EchoValue(issue.value)) : EchoValue(issue.value);
  if (issue.reason.starts_with("must")) return fmt::format("{} {}", value, issue.reason);
  return fmt::format("{}: {}", value, issue.reason);
}

ScenarioParams Convert(const YAML::Node& root, const std::string& source,
                       const std::vector<std::string>& overridden) {
  Reader reader(source, overridden);
  ScenarioParams scenario;
  reader.ReadScenario(root, scenario);

  const ValidationIssues issues = scenario.Validate();
  if (issues.empty()) return scenario;
  std::vector<std::string> messages;
  for (const auto& issue : issues) {
    const Location loc = reader.Where(issue.key);
    messages.push_back(ConfigError::Format(loc.file, loc.line, issue.key, IssueReason(issue)));
  }
  const ValidationIssue& first = issues.front();
  const Location loc = reader.Where(first.key);
  throw ConfigError(loc.file, loc.line, first.key, IssueReason(first), std::move(messages));
}

}  // namespace

ScenarioParams ParseScenario(std::string_view yaml_text, std::string_view source_name,
                             const std::vector<std::string>& overrides) {
  const std::string source(source_name);
  config_internal::YamlDocument document =
      config_internal::LoadYamlDocument(yaml_text, source, "scenario");
  YAML::Node root = document.root;
  if (!root.IsMap()) {
    throw ConfigError(
        source, root.Mark().line + 1, "",
        fmt::format("the top level must be a mapping of keys, got {}", Describe(root)));
  }
  std::vector<std::string> overridden;
  for (const auto& spec : overrides) {
    overridden.push_back(ApplyOverride(root, spec, document.shared, source));
  }
  try {
    return Convert(root, source, overridden);
  } catch (const YAML::Exception& e) {
    // Not expected (the reader checks node types before it reads), but never let a yaml-cpp
    // exception escape as something other than a ConfigError.
    throw ConfigError(source, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML error: " + e.msg);
  }
}

ScenarioParams LoadScenarioFile(const std::filesystem::path& path,
                                const std::vector<std::string>& overrides) {
  return ParseScenario(config_internal::ReadTextFile(path), path.string(), overrides);
}

ScenarioParams LoadScenarioSource(const std::string& file_or_name,
                                  const std::vector<std::string>& overrides) {
  if (!std::filesystem::exists(file_or_name)) {
    if (const BuiltinText* builtin = FindBuiltinScenario(file_or_name)) {
      return ParseScenario(builtin->yaml, fmt::format("builtin:{}", builtin->name), overrides);
    }
  }
  return LoadScenarioFile(file_or_name, overrides);
}

ScenarioParams LoadScenarioWithController(const std::string& file_or_name,
                                          const std::string& controller,
                                          const std::vector<std::string>& overrides) {
  if (controller.empty() ||
      ControllerName(LoadScenarioSource(file_or_name, {}).controller) == controller) {
    return LoadScenarioSource(file_or_name, overrides);
  }
  if (FindController(controller) == nullptr) {
    throw ConfigError(ConfigError::Location{"--controller", 0, "controller"},
                      fmt::format("unknown controller '{}' (valid: {})", EchoValue(controller),
                                  ControllerKind::Registry().NameList()));
  }
  // A different controller starts from its own defaults; the overrides may then tune it.
  std::vector<std::string> all = {fmt::format("controller={{name: {}}}", controller)};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return LoadScenarioSource(file_or_name, all);
}

}  // namespace rotorlab
