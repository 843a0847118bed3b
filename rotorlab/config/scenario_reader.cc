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
#include "rotorlab/config/yaml_text.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/core/params.h"

namespace rotorlab {
namespace {

using config_internal::Describe;
using config_internal::IndexKey;
using config_internal::IsUnder;
using config_internal::JoinKey;
using config_internal::JoinNames;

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

using Entries = std::vector<std::pair<std::string, YAML::Node>>;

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

  [[noreturn]] void Fail(std::string_view key, std::string reason) const {
    Location loc = Where(key);
    throw ConfigError(std::move(loc.file), loc.line, std::string(key), std::move(reason));
  }

  void Record(const std::string& key, const YAML::Mark& mark) {
    if (IsOverridden(key) || mark.is_null()) {
      where_[key] = {std::string(kOverrideSource), 0};
    } else {
      where_[key] = {source_, mark.line + 1};
    }
  }

  // The entries of a mapping in file order, with each key's line recorded. Keys must be plain
  // scalars and unique (yaml-cpp keeps duplicates; silently taking one would hide a typo).
  Entries MapEntries(const YAML::Node& map, const std::string& path) {
    Entries out;
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!it->first.IsScalar()) {
        Fail(path, fmt::format("keys must be plain names, got {}", Describe(it->first)));
      }
      const std::string& name = it->first.Scalar();
      const std::string key = JoinKey(path, name);
      for (const auto& [seen, value] : out) {
        if (seen == name) {
          const int first_line = Where(key).line;
          Record(key, it->first.Mark());
          Fail(key, first_line > 0
                        ? fmt::format("duplicate key (first given on line {})", first_line)
                        : std::string("duplicate key"));
        }
      }
      Record(key, it->first.Mark());
      out.emplace_back(name, it->second);
    }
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
    for (const auto& [name, value] : entries) {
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
        Fail(key, fmt::format("unknown value '{}'; valid values: {}", text, JoinNames(names)));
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
    for (const auto& [name, value] : entries) {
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
    Fail(key,
         fmt::format("unknown {} preset '{}'; valid presets: {}", f.key, name, JoinNames(names)));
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
           by_type
               ? fmt::format("unknown {} type '{}'; valid types: {}", role, name,
                             registry.NameList())
               : fmt::format("unknown {} '{}'; valid names: {}", role, name, registry.NameList()));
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
    std::string_view digits = text;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    const bool negative = !digits.empty() && digits[0] == '-';
    if (negative && std::is_unsigned_v<T>) {
      Fail(key, fmt::format("must be a non-negative integer, got {}", text));
    }
    T value{};
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) {
      Fail(key, fmt::format("integer {} out of range [{}, {}]", text, std::numeric_limits<T>::min(),
                            std::numeric_limits<T>::max()));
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
    if (kind == NumberText::kNonFinite) Fail(key, fmt::format("{} must be finite", text));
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
        Fail(key, fmt::format("{} must be finite (it overflows a double)", text));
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
    for (const auto& [name, value] : entries) {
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
  std::vector<std::variant<std::string, std::size_t>> parts;
  std::string canonical;  // "disturbances[0].start_s"
};

[[noreturn]] void FailOverride(std::string_view key, std::string reason) {
  throw ConfigError(std::string(kOverrideSource), 0, std::string(key), std::move(reason));
}

// "a.b.0.c" or "a.b[0].c".
OverridePath ParseOverrideKey(std::string_view key) {
  OverridePath path;
  std::string normalized(key);
  for (char& c : normalized) {
    if (c == '[') c = '.';
  }
  std::string_view rest = normalized;
  while (true) {
    const std::size_t dot = rest.find('.');
    std::string_view part = rest.substr(0, dot);
    if (!part.empty() && part.back() == ']') part.remove_suffix(1);
    if (part.empty() || part.find(']') != std::string_view::npos) {
      FailOverride(key, "malformed key (expected dotted.key=value, e.g. airframe.mass_kg=3)");
    }
    if (std::all_of(part.begin(), part.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
      if (ec != std::errc{} || end != part.data() + part.size()) FailOverride(key, "bad index");
      path.parts.emplace_back(index);
      path.canonical = IndexKey(path.canonical, index);
    } else {
      path.parts.emplace_back(std::string(part));
      path.canonical = JoinKey(path.canonical, part);
    }
    if (dot == std::string_view::npos) break;
    rest = rest.substr(dot + 1);
  }
  return path;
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

// Applies one "key=value" to the tree; returns the canonical key it set.
std::string ApplyOverride(YAML::Node& root, std::string_view spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string_view::npos) {
    FailOverride(spec, "expected dotted.key=value (e.g. airframe.mass_kg=3)");
  }
  const std::string_view key_text = spec.substr(0, eq);
  const std::string value_text(spec.substr(eq + 1));
  const OverridePath path = ParseOverrideKey(key_text);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    FailOverride(path.canonical, fmt::format("YAML syntax error in the value: {}", e.msg));
  }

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
  const std::string value = list ? fmt::format("[{}]", issue.value) : issue.value;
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
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(std::string(yaml_text));
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                      "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source, 0, "", "YAML error: " + e.msg);
  }
  if (documents.empty() || (documents.size() == 1 && documents[0].IsNull())) {
    throw ConfigError(source, 0, "", "empty scenario file");
  }
  if (documents.size() > 1) {
    throw ConfigError(source, config_internal::LineOf(documents[1]), "",
                      "more than one YAML document (one scenario per file)");
  }
  YAML::Node root = documents[0];
  if (!root.IsMap()) {
    throw ConfigError(
        source, root.Mark().line + 1, "",
        fmt::format("the top level must be a mapping of keys, got {}", Describe(root)));
  }
  std::vector<std::string> overridden;
  for (const auto& spec : overrides) overridden.push_back(ApplyOverride(root, spec));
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
                      fmt::format("unknown controller '{}' (valid: {})", controller,
                                  ControllerKind::Registry().NameList()));
  }
  // A different controller starts from its own defaults; the overrides may then tune it.
  std::vector<std::string> all = {fmt::format("controller={{name: {}}}", controller)};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return LoadScenarioSource(file_or_name, all);
}

}  // namespace rotorlab
