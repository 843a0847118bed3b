// Experiment file -> ExperimentPlan (docs/experiment-format.md). The file is read into label
// definitions and studies first; then every (scenario, controller) group is resolved once through
// the scenario reader (which validates it) and copied per seed. A scenario-reader error is rethrown
// against the experiment entry that caused it, so the user is sent to the line they wrote.

#include "rotorlab/config/experiment_reader.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "rotorlab/config/builtin.h"
#include "rotorlab/config/comparability.h"
#include "rotorlab/config/read_text.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/config/yaml_document.h"
#include "rotorlab/config/yaml_text.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/core/fnv1a.h"
#include "rotorlab/core/override_key.h"
#include "rotorlab/experiment/tuning.h"
#include "rotorlab/optim/minimizer_registry.h"

namespace rotorlab {
namespace {

using config_internal::Describe;
using config_internal::IndexKey;
using config_internal::IsUnder;
using config_internal::JoinKey;
using config_internal::JoinNames;
using config_internal::LineOf;

// ---- the format's keys (also the "valid keys" of the error messages) ----

constexpr std::string_view kTopKeys[] = {"name", "description", "seeds",       "baseline",
                                         "set",  "scenarios",   "controllers", "studies"};
constexpr std::string_view kSeedRangeKeys[] = {"first", "count"};
constexpr std::string_view kScenarioEntryKeys[] = {"builtin", "file", "label", "set"};
constexpr std::string_view kControllerEntryKeys[] = {"label", "controller", "set", "file"};
// A controller file (`file:` in a controller entry, e.g. the tuned.yaml of `rotorlab tune`) holds
// one controller entry; it does not refer to another file.
constexpr std::string_view kControllerFileKeys[] = {"label", "controller", "set"};
constexpr std::string_view kStudyKeys[] = {"name",        "title",  "scenarios",
                                           "controllers", "design", "tuning"};
constexpr std::string_view kTuningKeys[] = {"objective",      "method", "budget",
                                            "optimizer_seed", "seeds",  "params"};
constexpr std::string_view kDesignKeys[] = {"factors", "cells", "gain"};
constexpr std::string_view kFactorKeys[] = {"name", "levels"};
constexpr std::string_view kGainKeys[] = {"from", "to"};

constexpr ExperimentKeySection kKeySections[] = {
    {"at the top level", kTopKeys},
    {"in seeds", kSeedRangeKeys},
    {"in a scenario entry", kScenarioEntryKeys},
    {"in a controller entry", kControllerEntryKeys},
    {"in a controller file", kControllerFileKeys},
    {"in a study", kStudyKeys},
    {"in a design", kDesignKeys},
    {"in a design factor", kFactorKeys},
    {"in a design gain", kGainKeys},
    {"in a tuning block", kTuningKeys},
};

// A run count this large is a typo, not an experiment; refusing it early avoids allocating it.
constexpr std::uint64_t kMaxSeedCount = 100000;

constexpr std::string_view kOverrideSource = "--set";  // the scenario reader's name for overrides

// ---- small helpers ----

// An override blamed for an error must share a key with it; an empty key shares none.
bool IsUnderKey(std::string_view key, std::string_view prefix) {
  return !prefix.empty() && IsUnder(key, prefix);
}

// Labels and names end up in output folder names, so they are kept to a portable set.
bool IsValidLabel(std::string_view label) {
  if (label.empty()) return false;
  auto alnum = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  };
  if (!alnum(label[0])) return false;
  return std::all_of(label.begin(), label.end(),
                     [&](char c) { return alnum(c) || c == '.' || c == '_' || c == '-'; });
}

std::string BuiltinScenarioList() {
  std::vector<std::string_view> names;
  for (const auto& entry : BuiltinScenarios()) names.push_back(entry.name);
  return JoinNames(names);
}

std::string ControllerList() {
  return ControllerKind::Registry().NameList();
}

// ---- what the file defines ----

// A place in the experiment file: its line and the entry's path ("studies[1].controllers[0]").
struct Origin {
  int line = 0;
  std::string key;
};

struct Override {
  std::string text;  // "dotted.key=value"
  Origin origin;
  bool from_cli = false;  // ExperimentLoadOptions::overrides
};

struct ScenarioDef {
  std::string label;
  bool builtin = true;
  std::string ref;  // the built-in name, or the file's path (relative to the working directory)
  std::vector<Override> set;
  Origin origin;      // the entry
  Origin ref_origin;  // its `builtin` / `file` (the entry itself for the scalar form)

  bool SameAs(const ScenarioDef& o) const {
    return builtin == o.builtin && ref == o.ref && SameSets(set, o.set);
  }
  static bool SameSets(const std::vector<Override>& a, const std::vector<Override>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const Override& x, const Override& y) { return x.text == y.text; });
  }
};

struct ControllerDef {
  std::string label;
  std::optional<std::string> controller;  // a registry name; absent: the scenario's own
  std::vector<Override> set;
  Origin origin;
  Origin controller_origin;

  bool SameAs(const ControllerDef& o) const {
    return controller == o.controller && ScenarioDef::SameSets(set, o.set);
  }
};

using Entry = config_internal::MapEntry;

class ExperimentReader {
 public:
  ExperimentReader(std::string source, std::filesystem::path base_dir,
                   const ExperimentLoadOptions& options)
      : source_(std::move(source)), base_dir_(std::move(base_dir)), options_(options) {}

  // The controller labels read so far (after Read(): all of them), in label order.
  std::vector<ControllerDefinition> ControllerDefinitions() const {
    std::vector<ControllerDefinition> out;
    for (const auto& [label, def] : controllers_) {
      ControllerDefinition d;
      d.label = label;
      d.controller = def.controller;
      for (const Override& o : def.set) d.set.push_back(o.text);
      out.push_back(std::move(d));
    }
    return out;
  }

  ExperimentPlan Read(const YAML::Node& root) {
    const std::vector<Entry> top = MapEntries(root, "", kTopKeys, "at the top level");
    const Entry* name = FindEntry(top, "name");
    if (name == nullptr) Fail(Origin{LineOf(root), ""}, "missing required key 'name'");
    plan_.name = ReadLabel(name->value, "name", "name");
    if (const Entry* e = FindEntry(top, "description")) {
      plan_.description = ReadString(e->value, "description");
    }
    plan_.seeds = {1};
    if (const Entry* e = FindEntry(top, "seeds")) plan_.seeds = ReadSeeds(e->value);
    if (const Entry* e = FindEntry(top, "set")) common_set_ = ReadSet(e->value, "set");

    const Entry* studies = FindEntry(top, "studies");
    const Entry* scenarios = FindEntry(top, "scenarios");
    const Entry* controllers = FindEntry(top, "controllers");
    if (studies != nullptr) {
      if (scenarios != nullptr || controllers != nullptr) {
        const Entry* other = scenarios != nullptr ? scenarios : controllers;
        Fail(Origin{LineOf(other->key), other->name},
             "give either 'studies' or top-level 'scenarios' and 'controllers', not both");
      }
      ReadStudies(studies->value);
    } else {
      if (scenarios == nullptr || controllers == nullptr) {
        Fail(Origin{LineOf(root), ""},
             fmt::format("missing required key '{}' (or give 'studies')",
                         scenarios == nullptr ? "scenarios" : "controllers"));
      }
      ExperimentStudy study;
      study.name = plan_.name;
      study.title = plan_.description.empty() ? plan_.name : plan_.description;
      study.scenarios = ReadScenarioList(scenarios->value, "scenarios");
      study.controllers = ReadControllerList(controllers->value, "controllers");
      plan_.studies.push_back(std::move(study));
    }

    AddExtraControllers();

    if (const Entry* e = FindEntry(top, "baseline")) {
      const std::string baseline = ReadString(e->value, "baseline");
      if (!controllers_.contains(baseline)) {
        std::vector<std::string_view> labels;
        for (const auto& study : plan_.studies) {
          for (const auto& label : study.controllers) {
            if (std::find(labels.begin(), labels.end(), label) == labels.end()) {
              labels.push_back(label);
            }
          }
        }
        Fail(Origin{LineOf(e->value), "baseline"},
             fmt::format("'{}' is not a controller label of this experiment; labels: {}",
                         EchoValue(baseline), JoinNames(labels)));
      }
      plan_.baseline = baseline;
    }

    if (options_.seed_count) {
      const int n = *options_.seed_count;
      if (n < 1 || static_cast<std::uint64_t>(n) > kMaxSeedCount) {
        throw ConfigError("--seeds", 0, "", fmt::format("{} must be in [1, {}]", n, kMaxSeedCount));
      }
      plan_.seeds.clear();
      for (int s = 1; s <= n; ++s) plan_.seeds.push_back(static_cast<std::uint64_t>(s));
    }
    if (options_.seeds) SetExplicitSeeds(*options_.seeds);

    BuildGroupsAndRuns();
    CheckTuning();
    FillComparability(plan_);
    return std::move(plan_);
  }

 private:
  // ---- errors ----

  [[noreturn]] void Fail(const Origin& where, std::string reason) const {
    throw ConfigError(source_, where.line, where.key, std::move(reason));
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key, std::string reason) const {
    Fail(Origin{LineOf(node), key}, std::move(reason));
  }

  // ---- YAML structure ----

  // The entries of a mapping in file order (config_internal::MapEntries: plain, unique keys);
  // every key must be one of `valid`.
  std::vector<Entry> MapEntries(const YAML::Node& map, const std::string& path,
                                std::span<const std::string_view> valid,
                                std::string_view what) const {
    std::vector<Entry> out = config_internal::MapEntries(
        map, path, [&](const YAML::Node& at, const std::string& key, std::string reason) {
          return ConfigError(source_, LineOf(at), key, std::move(reason));
        });
    for (const Entry& e : out) {
      if (std::find(valid.begin(), valid.end(), e.name) == valid.end()) {
        Fail(e.key, JoinKey(path, e.name),
             fmt::format("unknown key; valid keys {}: {}", what, JoinNames(valid)));
      }
    }
    return out;
  }

  static const Entry* FindEntry(const std::vector<Entry>& entries, std::string_view name) {
    for (const Entry& e : entries) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  // The entry `name` of the mapping `node` (at `key`), which must be there.
  const Entry& RequireEntry(const std::vector<Entry>& entries, std::string_view name,
                            const YAML::Node& node, const std::string& key) const {
    const Entry* e = FindEntry(entries, name);
    if (e == nullptr) Fail(node, key, fmt::format("missing required key '{}'", name));
    return *e;
  }

  std::string ReadString(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(node, key, fmt::format("expected a string, got {}", Describe(node)));
    return node.Scalar();
  }

  std::string ReadLabel(const YAML::Node& node, const std::string& key,
                        std::string_view what) const {
    std::string label = ReadString(node, key);
    if (!IsValidLabel(label)) {
      Fail(node, key,
           fmt::format("{} '{}' must be letters, digits, '.', '_' or '-', starting with a letter "
                       "or digit",
                       what, EchoValue(label)));
    }
    return label;
  }

  // A positive integer: decimal digits only (no sign, hex or fraction), not quoted (quoted text is
  // never a number, as in scenarios), at most 2^64-1.
  std::uint64_t ReadPositive(const YAML::Node& node, const std::string& key) const {
    constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
    if (!node.IsScalar()) {
      Fail(node, key, fmt::format("expected a positive integer, got {}", Describe(node)));
    }
    const std::string_view text = node.Scalar();
    std::uint64_t value = 0;
    const bool digits =
        !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (digits && node.Tag() != "!" && ec == std::errc::result_out_of_range) {
      Fail(node, key,
           fmt::format("integer {} out of range [1, {}]", EchoValue(node.Scalar()), kMax));
    }
    if (!digits || node.Tag() == "!" || ec != std::errc{} || end != text.data() + text.size()) {
      Fail(node, key,
           fmt::format("expected a positive decimal integer (1 to {}), got {}", kMax,
                       Describe(node)));
    }
    if (value == 0) Fail(node, key, "must be a positive integer, got 0");
    return value;
  }

  std::vector<std::uint64_t> ReadSeeds(const YAML::Node& node,
                                       const std::string& key = "seeds") const {
    std::vector<std::uint64_t> seeds;
    if (node.IsSequence()) {
      if (node.size() == 0) Fail(node, key, "must not be empty");
      std::set<std::uint64_t> seen;
      for (std::size_t i = 0; i < node.size(); ++i) {
        const std::string item = IndexKey(key, i);
        const std::uint64_t seed = ReadPositive(node[i], item);
        if (!seen.insert(seed).second) {
          Fail(node[i], item, fmt::format("seed {} is listed twice", seed));
        }
        seeds.push_back(seed);
      }
      return seeds;
    }
    if (!node.IsMap()) {
      Fail(node, key,
           fmt::format("expected a list of seeds or {{first, count}}, got {}", Describe(node)));
    }
    const std::vector<Entry> entries = MapEntries(node, key, kSeedRangeKeys, "in seeds");
    std::uint64_t first = 1;
    if (const Entry* e = FindEntry(entries, "first"))
      first = ReadPositive(e->value, JoinKey(key, "first"));
    const Entry* count_entry = FindEntry(entries, "count");
    if (count_entry == nullptr) Fail(node, key, "missing required key 'count'");
    const std::uint64_t count = ReadPositive(count_entry->value, JoinKey(key, "count"));
    if (count > kMaxSeedCount) {
      Fail(count_entry->value, JoinKey(key, "count"),
           fmt::format("{} must be in [1, {}]", count, kMaxSeedCount));
    }
    if (first > std::numeric_limits<std::uint64_t>::max() - (count - 1)) {
      Fail(count_entry->value, JoinKey(key, "count"), "first + count - 1 overflows a 64-bit seed");
    }
    for (std::uint64_t i = 0; i < count; ++i) seeds.push_back(first + i);
    return seeds;
  }

  // A list of "dotted.key=value" overrides. The text is checked here (shape and YAML value) so a
  // malformed one is reported at its own line; the key itself is checked when the runs load.
  std::vector<Override> ReadSet(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) {
      Fail(node, key,
           fmt::format("expected a list of dotted.key=value overrides, got {}", Describe(node)));
    }
    std::vector<Override> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item_key = IndexKey(key, i);
      const YAML::Node item = node[i];
      if (!item.IsScalar()) {
        Fail(item, item_key,
             fmt::format("expected a dotted.key=value string, got {} (quote it: \"key=[1, 2]\")",
                         Describe(item)));
      }
      const std::string& text = item.Scalar();
      const std::size_t eq = text.find('=');
      if (eq == std::string::npos || eq == 0) {
        Fail(item, item_key,
             fmt::format("'{}': expected dotted.key=value (e.g. horizon_s=60)", EchoValue(text)));
      }
      try {
        config_internal::ParseOverrideValue(std::string_view(text).substr(eq + 1),
                                            CanonicalOverrideKey(text.substr(0, eq)));
      } catch (const ConfigError& e) {
        Fail(item, item_key, fmt::format("'{}': {}", EchoValue(text), e.reason()));
      }
      out.push_back(Override{text, Origin{LineOf(item), item_key}, false});
    }
    return out;
  }

  void RequireList(const YAML::Node& node, const std::string& key, std::string_view what) const {
    if (!node.IsSequence()) {
      Fail(node, key, fmt::format("expected a list of {}, got {}", what, Describe(node)));
    }
    if (node.size() == 0) Fail(node, key, "must not be empty");
  }

  // ---- scenarios ----

  std::vector<std::string> ReadScenarioList(const YAML::Node& node, const std::string& key) {
    RequireList(node, key, "scenarios");
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item_key = IndexKey(key, i);
      const std::string label = ReadScenarioEntry(node[i], item_key);
      if (std::find(labels.begin(), labels.end(), label) != labels.end()) {
        Fail(node[i], item_key, fmt::format("scenario '{}' is listed twice in this study", label));
      }
      labels.push_back(label);
    }
    return labels;
  }

  // Defines (or refers to) one scenario label; returns the label.
  std::string ReadScenarioEntry(const YAML::Node& node, const std::string& key) {
    ScenarioDef def;
    def.origin = Origin{LineOf(node), key};
    if (node.IsScalar()) {
      const std::string& name = node.Scalar();
      if (FindBuiltinScenario(name) == nullptr) {
        // Not a built-in: a label defined by an earlier entry (a file, say) may be reused by name.
        if (scenarios_.contains(name)) return name;
        Fail(node, key,
             fmt::format("unknown built-in scenario '{}'; built-in scenarios: {} (or give "
                         "{{file: PATH}})",
                         EchoValue(name), BuiltinScenarioList()));
      }
      def.label = name;
      def.ref = name;
      def.ref_origin = def.origin;
    } else if (node.IsMap()) {
      const std::vector<Entry> entries =
          MapEntries(node, key, kScenarioEntryKeys, "in a scenario entry");
      const Entry* builtin = FindEntry(entries, "builtin");
      const Entry* file = FindEntry(entries, "file");
      if ((builtin == nullptr) == (file == nullptr)) {
        Fail(node, key, "a scenario entry needs exactly one of 'builtin' and 'file'");
      }
      if (builtin != nullptr) {
        const std::string bkey = JoinKey(key, "builtin");
        def.ref = ReadString(builtin->value, bkey);
        def.ref_origin = Origin{LineOf(builtin->value), bkey};
        if (FindBuiltinScenario(def.ref) == nullptr) {
          Fail(def.ref_origin, fmt::format("unknown built-in scenario '{}'; built-in scenarios: {}",
                                           EchoValue(def.ref), BuiltinScenarioList()));
        }
        def.label = def.ref;
      } else {
        const std::string fkey = JoinKey(key, "file");
        const std::string text = ReadString(file->value, fkey);
        if (text.empty()) Fail(file->value, fkey, "must not be empty");
        def.builtin = false;
        def.ref = (base_dir_ / text).lexically_normal().string();
        def.ref_origin = Origin{LineOf(file->value), fkey};
        def.label = std::filesystem::path(text).stem().string();
      }
      if (const Entry* e = FindEntry(entries, "label")) {
        def.label = ReadLabel(e->value, JoinKey(key, "label"), "label");
      } else if (!IsValidLabel(def.label)) {
        Fail(node, key,
             fmt::format("'{}' does not make a label (letters, digits, '.', '_', '-'); give a "
                         "'label'",
                         EchoValue(def.label)));
      }
      if (const Entry* e = FindEntry(entries, "set"))
        def.set = ReadSet(e->value, JoinKey(key, "set"));
    } else {
      Fail(node, key,
           fmt::format("expected a built-in scenario name or a mapping with 'builtin' or 'file', "
                       "got {}",
                       Describe(node)));
    }
    return Define(scenarios_, std::move(def), "scenario");
  }

  // ---- controllers ----

  std::vector<std::string> ReadControllerList(const YAML::Node& node, const std::string& key) {
    RequireList(node, key, "controllers");
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item_key = IndexKey(key, i);
      const std::string label = ReadControllerEntry(node[i], item_key);
      if (std::find(labels.begin(), labels.end(), label) != labels.end()) {
        Fail(node[i], item_key,
             fmt::format("controller '{}' is listed twice in this study", label));
      }
      labels.push_back(label);
    }
    return labels;
  }

  std::string ReadControllerEntry(const YAML::Node& node, const std::string& key) {
    ControllerDef def;
    def.origin = Origin{LineOf(node), key};
    if (node.IsScalar()) {
      const std::string& name = node.Scalar();
      if (FindController(name) == nullptr) {
        if (controllers_.contains(name)) return name;  // a label an earlier entry defined
        Fail(node, key,
             fmt::format("unknown controller '{}'; valid names: {}", EchoValue(name),
                         ControllerList()));
      }
      def.label = name;
      def.controller = name;
      def.controller_origin = def.origin;
    } else if (node.IsMap()) {
      const std::vector<Entry> entries =
          MapEntries(node, key, kControllerEntryKeys, "in a controller entry");
      if (const Entry* file = FindEntry(entries, "file")) {
        if (const Entry* e = FindEntry(entries, "controller")) {
          Fail(e->key, JoinKey(key, "controller"),
               "give either 'file' or 'controller', not both (the file names its controller)");
        }
        def = ReadControllerFile(file->value, JoinKey(key, "file"));
        def.origin = Origin{LineOf(node), key};
      }
      if (const Entry* e = FindEntry(entries, "controller")) {
        const std::string ckey = JoinKey(key, "controller");
        const std::string name = ReadString(e->value, ckey);
        if (FindController(name) == nullptr) {
          Fail(e->value, ckey,
               fmt::format("unknown controller '{}'; valid names: {}", EchoValue(name),
                           ControllerList()));
        }
        def.controller = name;
        def.controller_origin = Origin{LineOf(e->value), ckey};
        def.label = name;
      }
      if (const Entry* e = FindEntry(entries, "label")) {
        def.label = ReadLabel(e->value, JoinKey(key, "label"), "label");
      } else if (def.label.empty()) {
        Fail(node, key, "missing required key 'label' (or 'controller')");
      }
      if (const Entry* e = FindEntry(entries, "set")) {
        // After a file's own overrides: the entry adjusts what the file holds.
        std::vector<Override> more = ReadSet(e->value, JoinKey(key, "set"));
        def.set.insert(def.set.end(), more.begin(), more.end());
      }
    } else {
      Fail(node, key,
           fmt::format("expected a controller name or a mapping with a 'label', got {}",
                       Describe(node)));
    }
    return Define(controllers_, std::move(def), "controller");
  }

  // A controller file: its label, controller and overrides, checked like an entry, with errors
  // naming the file. Its overrides are attributed to the entry's `file` key, which is where the
  // experiment's own messages (a run's scenario rejecting an override) send the user.
  ControllerDef ReadControllerFile(const YAML::Node& file_value, const std::string& fkey) {
    const std::string text = ReadString(file_value, fkey);
    if (text.empty()) Fail(file_value, fkey, "must not be empty");
    const std::string path = (base_dir_ / text).lexically_normal().string();
    const Origin where{LineOf(file_value), fkey};
    std::string content;
    if (const std::optional<std::string> why =
            config_internal::TryReadTextFile(path, config_internal::kMaxYamlFileBytes, content)) {
      Fail(where, fmt::format("cannot read controller file '{}': {}", path, *why));
    }
    const YAML::Node root = config_internal::LoadYamlDocument(content, path, "controller").root;
    if (!root.IsMap()) {
      throw ConfigError(path, LineOf(root), "",
                        fmt::format("expected a mapping with 'label', 'controller' and 'set', "
                                    "got {}",
                                    Describe(root)));
    }
    ExperimentReader file_reader(path, base_dir_, options_);
    return file_reader.ReadControllerFileRoot(root, where);
  }

  ControllerDef ReadControllerFileRoot(const YAML::Node& root, const Origin& where) const {
    const std::vector<Entry> entries =
        MapEntries(root, "", kControllerFileKeys, "in a controller file");
    ControllerDef def;
    if (const Entry* e = FindEntry(entries, "controller")) {
      const std::string name = ReadString(e->value, "controller");
      if (FindController(name) == nullptr) {
        Fail(e->value, "controller",
             fmt::format("unknown controller '{}'; valid names: {}", EchoValue(name),
                         ControllerList()));
      }
      def.controller = name;
      def.controller_origin = where;
      def.label = name;
    }
    if (const Entry* e = FindEntry(entries, "label")) {
      def.label = ReadLabel(e->value, "label", "label");
    }
    if (const Entry* e = FindEntry(entries, "set")) {
      def.set = ReadSet(e->value, "set");
      for (Override& o : def.set) o.origin = where;
    }
    return def;
  }

  // Registers a label; a second definition must be the same as the first.
  template <class Def>
  std::string Define(std::map<std::string, Def>& table, Def def, std::string_view what) {
    const auto it = table.find(def.label);
    if (it == table.end()) {
      std::string label = def.label;
      table.emplace(label, std::move(def));
      return label;
    }
    if (!it->second.SameAs(def)) {
      const Origin& first = it->second.origin;
      Fail(def.origin, fmt::format("{} label '{}' is defined differently at line {} ({}); a label "
                                   "must mean one thing in the whole experiment",
                                   what, def.label, first.line, first.key));
    }
    return def.label;
  }

  // ---- what the caller adds ----

  // ExperimentLoadOptions::seeds: explicit seeds, checked like the file's.
  void SetExplicitSeeds(const std::vector<std::uint64_t>& seeds) {
    if (options_.seed_count) {
      throw ConfigError("seeds", 0, "", "give either a seed count or a list of seeds, not both");
    }
    if (seeds.empty()) throw ConfigError("seeds", 0, "", "the list of seeds is empty");
    if (seeds.size() > kMaxSeedCount) {
      throw ConfigError("seeds", 0, "",
                        fmt::format("{} seeds: at most {}", seeds.size(), kMaxSeedCount));
    }
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      if (seeds[i] < 1) {
        throw ConfigError("seeds", 0, IndexKey("seeds", i),
                          fmt::format("{} must be at least 1", seeds[i]));
      }
      if (std::find(seeds.begin(), seeds.begin() + static_cast<std::ptrdiff_t>(i), seeds[i]) !=
          seeds.begin() + static_cast<std::ptrdiff_t>(i)) {
        throw ConfigError("seeds", 0, IndexKey("seeds", i),
                          fmt::format("seed {} is listed twice", seeds[i]));
      }
    }
    plan_.seeds = seeds;
  }

  // ExperimentLoadOptions::extra_controllers: new labels, added to every study.
  void AddExtraControllers() {
    for (const ControllerDefinition& extra : options_.extra_controllers) {
      const std::string key = JoinKey("controllers", extra.label);
      if (!IsValidLabel(extra.label)) {
        throw ConfigError("controllers", 0, key,
                          fmt::format("label '{}' must be letters, digits, '.', '_' or '-', "
                                      "starting with a letter or digit",
                                      extra.label));
      }
      if (controllers_.contains(extra.label)) {
        throw ConfigError("controllers", 0, key,
                          fmt::format("'{}' is already a controller label of this experiment; "
                                      "choose another label",
                                      extra.label));
      }
      ControllerDef def;
      def.label = extra.label;
      def.origin = Origin{0, key};
      if (extra.controller) {
        if (FindController(*extra.controller) == nullptr) {
          throw ConfigError("controllers", 0, key,
                            fmt::format("unknown controller '{}'; valid names: {}",
                                        *extra.controller, ControllerList()));
        }
        def.controller = extra.controller;
        def.controller_origin = def.origin;
      }
      for (const std::string& text : extra.set) def.set.push_back(Override{text, def.origin, true});
      Define(controllers_, std::move(def), "controller");
      for (ExperimentStudy& study : plan_.studies) study.controllers.push_back(extra.label);
    }
  }

  // ---- studies ----

  void ReadStudies(const YAML::Node& node) {
    RequireList(node, "studies", "studies");
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string key = IndexKey("studies", i);
      const YAML::Node item = node[i];
      if (!item.IsMap()) {
        Fail(item, key,
             fmt::format("expected a mapping with 'name', 'scenarios' and "
                         "'controllers', got {}",
                         Describe(item)));
      }
      const std::vector<Entry> entries = MapEntries(item, key, kStudyKeys, "in a study");
      ExperimentStudy study;
      const Entry* name = &RequireEntry(entries, "name", item, key);
      study.name = ReadLabel(name->value, JoinKey(key, "name"), "study name");
      for (std::size_t j = 0; j < plan_.studies.size(); ++j) {
        if (plan_.studies[j].name == study.name) {
          Fail(name->value, JoinKey(key, "name"),
               fmt::format("study '{}' is defined twice (also studies[{}])", study.name, j));
        }
      }
      study.title = study.name;
      if (const Entry* e = FindEntry(entries, "title")) {
        study.title = ReadString(e->value, JoinKey(key, "title"));
      }
      const Entry* scenarios = &RequireEntry(entries, "scenarios", item, key);
      const Entry* controllers = &RequireEntry(entries, "controllers", item, key);
      study.scenarios = ReadScenarioList(scenarios->value, JoinKey(key, "scenarios"));
      study.controllers = ReadControllerList(controllers->value, JoinKey(key, "controllers"));
      if (const Entry* e = FindEntry(entries, "design")) {
        study.design = ReadDesign(e->value, JoinKey(key, "design"), study.controllers);
      }
      if (const Entry* e = FindEntry(entries, "tuning")) {
        study.tuning = ReadTuning(e->value, JoinKey(key, "tuning"), study.controllers);
        tuning_origins_.push_back(TuningOrigin{plan_.studies.size(), JoinKey(key, "tuning"),
                                               tuning_seeds_line_, tuning_param_lines_});
      }
      plan_.studies.push_back(std::move(study));
    }
  }

  // A factorial design over the study's controllers (docs/experiment-format.md "Factorial
  // designs"): every combination of levels is exactly one of the study's controller labels.
  FactorialDesign ReadDesign(const YAML::Node& node, const std::string& key,
                             const std::vector<std::string>& controllers) const {
    if (!node.IsMap()) {
      Fail(node, key,
           fmt::format("expected a mapping with 'factors' and 'cells', got {}", Describe(node)));
    }
    const std::vector<Entry> entries = MapEntries(node, key, kDesignKeys, "in a design");
    const Entry* factors = &RequireEntry(entries, "factors", node, key);
    const Entry* cells = &RequireEntry(entries, "cells", node, key);
    FactorialDesign design;
    const std::string fkey = JoinKey(key, "factors");
    RequireList(factors->value, fkey, "factors");
    for (std::size_t i = 0; i < factors->value.size(); ++i) {
      const std::string ikey = IndexKey(fkey, i);
      const YAML::Node item = factors->value[i];
      if (!item.IsMap()) {
        Fail(item, ikey,
             fmt::format("expected a mapping with 'name' and 'levels', got {}", Describe(item)));
      }
      const std::vector<Entry> fe = MapEntries(item, ikey, kFactorKeys, "in a design factor");
      const Entry* name = &RequireEntry(fe, "name", item, ikey);
      const Entry* levels = &RequireEntry(fe, "levels", item, ikey);
      DesignFactor factor;
      factor.name = ReadLabel(name->value, JoinKey(ikey, "name"), "factor name");
      for (const DesignFactor& seen : design.factors) {
        if (seen.name == factor.name) {
          Fail(name->value, JoinKey(ikey, "name"),
               fmt::format("factor '{}' is listed twice", factor.name));
        }
      }
      const std::string lkey = JoinKey(ikey, "levels");
      RequireList(levels->value, lkey, "levels");
      for (std::size_t j = 0; j < levels->value.size(); ++j) {
        const std::string level = ReadLabel(levels->value[j], IndexKey(lkey, j), "level");
        if (std::find(factor.levels.begin(), factor.levels.end(), level) != factor.levels.end()) {
          Fail(levels->value[j], IndexKey(lkey, j),
               fmt::format("level '{}' is listed twice", level));
        }
        factor.levels.push_back(level);
      }
      if (factor.levels.size() < 2) {
        Fail(levels->value, lkey, "a factor needs at least two levels");
      }
      design.factors.push_back(std::move(factor));
    }

    const std::string ckey = JoinKey(key, "cells");
    if (!cells->value.IsMap()) {
      Fail(cells->value, ckey,
           fmt::format("expected a mapping of controller label -> [level, ...], got {}",
                       Describe(cells->value)));
    }
    std::vector<std::optional<std::vector<std::size_t>>> by_controller(controllers.size());
    std::size_t combinations = 1;
    for (const DesignFactor& f : design.factors) combinations *= f.levels.size();
    for (auto it = cells->value.begin(); it != cells->value.end(); ++it) {
      const std::string label = ReadString(it->first, ckey);
      const std::string lkey = JoinKey(ckey, label);
      const auto pos = std::find(controllers.begin(), controllers.end(), label);
      if (pos == controllers.end()) {
        Fail(it->first, lkey,
             fmt::format("'{}' is not a controller of this study; controllers: {}",
                         EchoValue(label), JoinNames(controllers)));
      }
      auto& slot = by_controller[static_cast<std::size_t>(pos - controllers.begin())];
      if (slot) Fail(it->first, lkey, fmt::format("cell '{}' is given twice", label));
      // A copy (a Node is a handle): `it->second` belongs to a proxy that dies with this statement,
      // so a reference would dangle (found by fuzz_experiment_reader: stack-use-after-scope).
      const YAML::Node levels = it->second;
      if (!levels.IsSequence() || levels.size() != design.factors.size()) {
        Fail(levels, lkey,
             fmt::format("expected a list of {} levels (one per factor: {}), got {}",
                         design.factors.size(), FactorNames(design), Describe(levels)));
      }
      std::vector<std::size_t> index;
      for (std::size_t f = 0; f < design.factors.size(); ++f) {
        const std::string level = ReadString(levels[f], IndexKey(lkey, f));
        const auto& valid = design.factors[f].levels;
        const auto l = std::find(valid.begin(), valid.end(), level);
        if (l == valid.end()) {
          Fail(levels[f], IndexKey(lkey, f),
               fmt::format("unknown level '{}' of factor '{}'; levels: {}", EchoValue(level),
                           design.factors[f].name, JoinNames(valid)));
        }
        index.push_back(static_cast<std::size_t>(l - valid.begin()));
      }
      for (std::size_t c = 0; c < by_controller.size(); ++c) {
        if (by_controller[c] && *by_controller[c] == index) {
          Fail(levels, lkey,
               fmt::format("cell '{}' has the same levels as '{}'", label, controllers[c]));
        }
      }
      slot = std::move(index);
    }
    for (std::size_t c = 0; c < controllers.size(); ++c) {
      if (!by_controller[c]) {
        Fail(cells->value, ckey,
             fmt::format("controller '{}' of this study has no cell (a design's cells are the "
                         "study's controllers)",
                         controllers[c]));
      }
      design.cells.push_back(*by_controller[c]);
    }
    if (controllers.size() != combinations) {
      Fail(cells->value, ckey,
           fmt::format("{} cells for {} combinations of levels: a design must be a full factorial "
                       "(every combination exactly once)",
                       controllers.size(), combinations));
    }

    if (const Entry* gain = FindEntry(entries, "gain")) {
      const std::string gkey = JoinKey(key, "gain");
      if (!gain->value.IsMap()) {
        Fail(gain->value, gkey,
             fmt::format("expected a mapping with 'from' and 'to', got {}", Describe(gain->value)));
      }
      const std::vector<Entry> ge = MapEntries(gain->value, gkey, kGainKeys, "in a design gain");
      const Entry* from = &RequireEntry(ge, "from", gain->value, gkey);
      const Entry* to = &RequireEntry(ge, "to", gain->value, gkey);
      for (const auto& [entry, slot] :
           {std::pair{from, &design.gain_from}, std::pair{to, &design.gain_to}}) {
        const std::string k = JoinKey(gkey, entry->name);
        const std::string label = ReadString(entry->value, k);
        if (std::find(controllers.begin(), controllers.end(), label) == controllers.end()) {
          Fail(entry->value, k,
               fmt::format("'{}' is not a controller of this study; controllers: {}",
                           EchoValue(label), JoinNames(controllers)));
        }
        *slot = label;
      }
      if (*design.gain_from == *design.gain_to) {
        Fail(to->value, JoinKey(gkey, "to"), "must differ from 'from'");
      }
    }
    return design;
  }

  // A tuning block (docs/experiment-format.md "Tuned studies"). What needs the runs (the seeds
  // against the experiment's, the params against the resolved scenarios) is checked in
  // CheckTuning once the runs exist.
  StudyTuning ReadTuning(const YAML::Node& node, const std::string& key,
                         const std::vector<std::string>& controllers) {
    if (!node.IsMap()) {
      Fail(
          node, key,
          fmt::format("expected a mapping with 'objective', 'budget', 'seeds' and 'params', got {}",
                      Describe(node)));
    }
    const std::vector<Entry> entries = MapEntries(node, key, kTuningKeys, "in a tuning block");
    StudyTuning t;
    for (const char* required : {"objective", "budget", "seeds", "params"}) {
      (void)RequireEntry(entries, required, node, key);
    }
    const Entry* objective = FindEntry(entries, "objective");
    t.objective = ReadString(objective->value, JoinKey(key, "objective"));
    try {
      (void)Objective::Parse(t.objective);
    } catch (const ObjectiveError& e) {
      Fail(objective->value, JoinKey(key, "objective"), e.what());
    }
    if (const Entry* e = FindEntry(entries, "method")) {
      t.method = ReadString(e->value, JoinKey(key, "method"));
      if (!MakeMinimizer(t.method)) {
        std::vector<std::string> names;
        for (const MinimizerInfo& m : MinimizerMethods()) names.emplace_back(m.name);
        Fail(e->value, JoinKey(key, "method"),
             fmt::format("unknown method '{}'; valid methods: {}", EchoValue(t.method),
                         JoinNames(names)));
      }
    }
    const Entry* budget = FindEntry(entries, "budget");
    const std::uint64_t budget_value = ReadPositive(budget->value, JoinKey(key, "budget"));
    if (budget_value > kMaxTuningBudget) {
      Fail(budget->value, JoinKey(key, "budget"),
           fmt::format("{} must be in [1, {}]", budget_value, kMaxTuningBudget));
    }
    t.budget = static_cast<std::size_t>(budget_value);
    if (const Entry* e = FindEntry(entries, "optimizer_seed")) {
      t.optimizer_seed = ReadPositive(e->value, JoinKey(key, "optimizer_seed"));
    }
    const Entry* seeds = FindEntry(entries, "seeds");
    t.seeds = ReadSeeds(seeds->value, JoinKey(key, "seeds"));
    tuning_seeds_line_ = LineOf(seeds->value);

    const Entry* params = FindEntry(entries, "params");
    const std::string pkey = JoinKey(key, "params");
    if (!params->value.IsMap() || params->value.size() == 0) {
      Fail(params->value, pkey,
           fmt::format("expected a mapping of controller label -> [dotted.key=lo:hi, ...], got {}",
                       Describe(params->value)));
    }
    tuning_param_lines_.clear();
    const auto minimizer = MakeMinimizer(t.method);
    for (auto it = params->value.begin(); it != params->value.end(); ++it) {
      const std::string label = ReadString(it->first, pkey);
      const std::string lkey = JoinKey(pkey, label);
      if (std::find(controllers.begin(), controllers.end(), label) == controllers.end()) {
        Fail(it->first, lkey,
             fmt::format("'{}' is not a controller of this study; controllers: {}",
                         EchoValue(label), JoinNames(controllers)));
      }
      for (const TunedController& seen : t.controllers) {
        if (seen.label == label) Fail(it->first, lkey, "listed twice");
      }
      RequireList(it->second, lkey, "dotted.key=lo:hi ranges");
      TunedController c;
      c.label = label;
      std::set<std::string> keys;
      for (std::size_t i = 0; i < it->second.size(); ++i) {
        const std::string ikey = IndexKey(lkey, i);
        const std::string text = ReadString(it->second[i], ikey);
        try {
          const TuningParam param = ParseTuningParam(text);
          if (!keys.insert(param.key).second) {
            Fail(it->second[i], ikey, fmt::format("the key {} is given twice", param.key));
          }
        } catch (const std::invalid_argument& e) {
          Fail(it->second[i], ikey, e.what());
        }
        c.params.push_back(text);
      }
      const std::size_t minimum = minimizer->MinimumBudget(c.params.size());
      if (t.budget < minimum) {
        Fail(budget->value, JoinKey(key, "budget"),
             fmt::format("{} is below the {} evaluations {} needs for {} parameters of '{}'",
                         t.budget, minimum, t.method, c.params.size(), label));
      }
      tuning_param_lines_.push_back(LineOf(it->second));
      t.controllers.push_back(std::move(c));
    }
    return t;
  }

  // The checks that need the runs: the training seeds are not seeds of the experiment (else the
  // comparison would not be on held-out seeds), and every tuned key is one the resolved scenario
  // accepts at the centre of its range and at each bound (as `rotorlab tune` checks --param).
  void CheckTuning() {
    for (const TuningOrigin& origin : tuning_origins_) {
      ExperimentStudy& study = plan_.studies[origin.study];
      StudyTuning& t = *study.tuning;
      for (const std::uint64_t seed : t.seeds) {
        if (std::find(plan_.seeds.begin(), plan_.seeds.end(), seed) != plan_.seeds.end()) {
          Fail(Origin{origin.seeds_line, JoinKey(origin.key, "seeds")},
               fmt::format("training seed {} is also a seed of the experiment; the tuned "
                           "controllers must be compared on held-out seeds",
                           seed));
        }
      }
      for (std::size_t ci = 0; ci < t.controllers.size(); ++ci) {
        TunedController& c = t.controllers[ci];
        const Origin where{origin.param_lines[ci], JoinKey(JoinKey(origin.key, "params"), c.label)};
        std::vector<TuningParam> params;
        for (const std::string& text : c.params) params.push_back(ParseTuningParam(text));
        std::vector<std::string> yamls;
        for (const RunGroup& g : plan_.groups) {
          if (g.controller != c.label) continue;
          for (const RunSpec& run : plan_.runs) {
            if (run.scenario == g.scenario && run.controller == g.controller) {
              yamls.push_back(DumpScenarioYaml(run.params));
              break;
            }
          }
        }
        std::vector<double> centre;
        for (const TuningParam& p : params) centre.push_back(0.5 * (p.lower + p.upper));
        const auto apply = [&](const std::vector<double>& x, const std::string& what) {
          const std::vector<std::string> overrides = CandidateOverrides(params, x);
          for (const std::string& yaml : yamls) {
            try {
              ParseScenario(yaml, "tuning", overrides);
            } catch (const ConfigError& e) {
              const std::string m = e.what();
              const std::string prefix = "--set: ";
              Fail(where, fmt::format("{}: {}", what,
                                      m.starts_with(prefix) ? m.substr(prefix.size()) : m));
            }
          }
        };
        apply(centre, "at the centre of the ranges");
        for (std::size_t i = 0; i < params.size(); ++i) {
          for (const bool upper : {false, true}) {
            std::vector<double> x = centre;
            x[i] = upper ? params[i].upper : params[i].lower;
            apply(x, fmt::format("{} at its {} bound", params[i].key, upper ? "upper" : "lower"));
          }
        }
        const ControllerDef& def = controllers_.at(c.label);
        c.controller = def.controller;
        c.entry_set.clear();
        for (const Override& o : def.set) c.entry_set.push_back(o.text);
        c.start.clear();
        for (const TuningParam& p : params) {
          const std::optional<double> v =
              yamls.empty() ? std::nullopt : ScenarioNumberAt(yamls.front(), p.key);
          c.start.push_back(v && *v >= p.lower && *v <= p.upper ? *v : 0.5 * (p.lower + p.upper));
        }
      }
    }
  }

  static std::string FactorNames(const FactorialDesign& design) {
    std::vector<std::string> names;
    for (const DesignFactor& f : design.factors) names.push_back(f.name);
    return JoinNames(names);
  }

  // ---- expansion ----

  void BuildGroupsAndRuns() {
    std::map<std::pair<std::string, std::string>, std::size_t> group_index;
    for (ExperimentStudy& study : plan_.studies) {
      for (const std::string& s : study.scenarios) {
        for (const std::string& c : study.controllers) {
          auto [it, added] = group_index.emplace(std::make_pair(s, c), plan_.groups.size());
          if (added) plan_.groups.push_back(RunGroup{s, c});
          study.groups.push_back(it->second);
        }
      }
    }

    Fnv1a64 hash;
    hash.Add("rotorlab-experiment-1");
    hash.Add(plan_.name);
    for (const std::uint64_t seed : plan_.seeds) hash.Add(fmt::format("{}", seed));
    // Checked before anything is expanded: 300 x 300 labels x 100 seeds would otherwise allocate
    // 9 million resolved scenarios and die in std::bad_alloc without a word.
    if (plan_.groups.size() > kMaxExperimentRuns / std::max<std::size_t>(plan_.seeds.size(), 1)) {
      Fail(Origin{0, ""},
           fmt::format("{} scenario x controller pairs x {} seeds is more than the {} runs an "
                       "experiment may hold (each keeps its resolved scenario in memory); split it "
                       "into several experiments or use fewer seeds",
                       plan_.groups.size(), plan_.seeds.size(), kMaxExperimentRuns));
    }
    plan_.runs.reserve(plan_.groups.size() * plan_.seeds.size());
    for (const RunGroup& group : plan_.groups) {
      const ScenarioParams params =
          Resolve(scenarios_.at(group.scenario), controllers_.at(group.controller));
      for (const std::uint64_t seed : plan_.seeds) {
        const RunSpec& run = AddRun(plan_, group.scenario, group.controller, params, seed);
        hash.Add(run.scenario);
        hash.Add(run.controller);
        hash.Add(DumpScenarioYaml(run.params));
      }
    }
    // A tuned study's runs depend on its tuning (deterministic given the spec): hash the spec.
    for (const ExperimentStudy& study : plan_.studies) {
      if (!study.tuning) continue;
      const StudyTuning& t = *study.tuning;
      hash.Add("tuning");
      hash.Add(study.name);
      hash.Add(t.objective);
      hash.Add(t.method);
      hash.Add(fmt::format("{} {}", t.budget, t.optimizer_seed));
      for (const std::uint64_t seed : t.seeds) hash.Add(fmt::format("{}", seed));
      for (const TunedController& c : t.controllers) {
        hash.Add(c.label);
        for (const std::string& p : c.params) hash.Add(p);
      }
    }
    plan_.config_hash = hash.Hex();
  }

  const std::string& ScenarioText(const ScenarioDef& def) {
    if (def.builtin) {
      auto [it, added] = texts_.try_emplace(fmt::format("builtin:{}", def.ref));
      if (added) it->second = std::string(FindBuiltinScenario(def.ref)->yaml);
      return it->second;
    }
    auto [it, added] = texts_.try_emplace(def.ref);
    if (added) {
      if (const std::optional<std::string> why = config_internal::TryReadTextFile(
              def.ref, config_internal::kMaxYamlFileBytes, it->second)) {
        texts_.erase(it);
        Fail(def.ref_origin, fmt::format("cannot read scenario file '{}': {}", def.ref, *why));
      }
    }
    return it->second;
  }

  // The group's scenario with every override in the documented order, validated by the reader.
  ScenarioParams Resolve(const ScenarioDef& scenario, const ControllerDef& controller) {
    std::vector<Override> all = common_set_;
    all.insert(all.end(), scenario.set.begin(), scenario.set.end());
    if (controller.controller) {
      // Exactly what `rotorlab simulate --controller NAME` does: the controller's own defaults.
      all.push_back(Override{fmt::format("controller={{name: {}}}", *controller.controller),
                             controller.controller_origin, false});
    }
    all.insert(all.end(), controller.set.begin(), controller.set.end());
    for (const std::string& text : options_.overrides) {
      all.push_back(Override{text, Origin{}, true});
    }
    std::vector<std::string> texts;
    for (const Override& o : all) texts.push_back(o.text);

    const std::string source =
        scenario.builtin ? fmt::format("builtin:{}", scenario.ref) : scenario.ref;
    // Outside the try: an unreadable file is already reported against its entry.
    const std::string& text = ScenarioText(scenario);
    try {
      return ParseScenario(text, source, texts);
    } catch (const ConfigError& e) {
      Rethrow(e, all, scenario, controller);
    }
  }

  // Sends a scenario-reader error to the experiment entry behind it: the override that set the
  // offending key when the reader blames "--set", else the scenario entry.
  [[noreturn]] void Rethrow(const ConfigError& e, const std::vector<Override>& all,
                            const ScenarioDef& scenario, const ControllerDef& controller) const {
    const std::string run = fmt::format(" (run {} x {})", scenario.label, controller.label);
    const Override* culprit = nullptr;
    if (e.file() == kOverrideSource) {
      // The last override that wrote the key or a section around it: later ones replace earlier.
      for (auto it = all.rbegin(); it != all.rend() && culprit == nullptr; ++it) {
        const std::string_view key_text = std::string_view(it->text).substr(0, it->text.find('='));
        const std::string canonical = CanonicalOverrideKey(key_text);
        if (IsUnderKey(e.key(), canonical) || IsUnderKey(canonical, e.key()) ||
            e.key() == key_text || e.key() == it->text) {
          culprit = &*it;
        }
      }
    }
    std::vector<std::string> messages;
    if (culprit != nullptr && culprit->from_cli) {
      for (const std::string& m : e.messages()) messages.push_back(m + run);
      throw ConfigError(e.file(), e.line(), e.key(), e.reason() + run, std::move(messages));
    }
    // "--set: KEY: REASON" reads as "KEY: REASON" once it is placed at the override's own line.
    auto inner = [&](const std::string& m) {
      const std::string prefix = fmt::format("{}: ", kOverrideSource);
      return culprit != nullptr && m.starts_with(prefix) ? m.substr(prefix.size()) : m;
    };
    const Origin& where = culprit != nullptr ? culprit->origin : scenario.ref_origin;
    for (const std::string& m : e.messages()) {
      messages.push_back(ConfigError::Format(source_, where.line, where.key, inner(m) + run));
    }
    throw ConfigError(source_, where.line, where.key, inner(e.what()) + run, std::move(messages));
  }

  std::string source_;
  std::filesystem::path base_dir_;
  const ExperimentLoadOptions& options_;
  ExperimentPlan plan_;
  std::vector<Override> common_set_;
  std::map<std::string, ScenarioDef> scenarios_;
  std::map<std::string, ControllerDef> controllers_;
  std::map<std::string, std::string> texts_;  // scenario text by built-in name or path
  // Where each tuning block is, for CheckTuning's messages.
  struct TuningOrigin {
    std::size_t study = 0;
    std::string key;
    int seeds_line = 0;
    std::vector<int> param_lines;
  };
  std::vector<TuningOrigin> tuning_origins_;
  std::vector<int> tuning_param_lines_;
  int tuning_seeds_line_ = 0;
};

}  // namespace

std::span<const ExperimentKeySection> ExperimentFileKeys() {
  return kKeySections;
}

ExperimentDefinition ParseExperimentDefinition(std::string_view yaml_text,
                                               std::string_view source_name,
                                               const std::filesystem::path& base_dir,
                                               const ExperimentLoadOptions& options) {
  const std::string source(source_name);
  const YAML::Node root = config_internal::LoadYamlDocument(yaml_text, source, "experiment").root;
  if (!root.IsMap()) {
    throw ConfigError(
        source, LineOf(root), "",
        fmt::format("the top level must be a mapping of keys, got {}", Describe(root)));
  }
  try {
    ExperimentReader reader(source, base_dir, options);
    ExperimentDefinition out;
    out.plan = reader.Read(root);
    out.controllers = reader.ControllerDefinitions();
    return out;
  } catch (const YAML::Exception& e) {
    // Not expected (node types are checked before they are read), but never let a yaml-cpp
    // exception escape as something other than a ConfigError.
    throw ConfigError(source, e.mark.is_null() ? 0 : e.mark.line + 1, "",
                      fmt::format("YAML error: {}", e.msg));
  }
}

ExperimentPlan ParseExperiment(std::string_view yaml_text, std::string_view source_name,
                               const std::filesystem::path& base_dir,
                               const ExperimentLoadOptions& options) {
  return ParseExperimentDefinition(yaml_text, source_name, base_dir, options).plan;
}

ExperimentDefinition LoadExperimentDefinition(const std::filesystem::path& path,
                                              const ExperimentLoadOptions& options) {
  const std::string source = path.string();
  const std::string text = config_internal::ReadTextFile(path);
  const std::filesystem::path dir = path.parent_path();
  return ParseExperimentDefinition(text, source, dir.empty() ? std::filesystem::path(".") : dir,
                                   options);
}

ExperimentPlan LoadExperimentFile(const std::filesystem::path& path,
                                  const ExperimentLoadOptions& options) {
  return LoadExperimentDefinition(path, options).plan;
}

ExperimentDefinition LoadBuiltinExperimentDefinition(std::string_view name,
                                                     const ExperimentLoadOptions& options) {
  const BuiltinText* builtin = FindBuiltinExperiment(name);
  if (builtin == nullptr) {
    std::vector<std::string_view> names;
    for (const auto& entry : BuiltinExperiments()) names.push_back(entry.name);
    throw ConfigError(std::string(name), 0, "",
                      fmt::format("no built-in experiment of that name; built-in experiments: {}",
                                  JoinNames(names)));
  }
  // Built-in experiments name built-in scenarios only, so the folder is never used.
  return ParseExperimentDefinition(builtin->yaml, fmt::format("builtin:{}", builtin->name), ".",
                                   options);
}

ExperimentPlan LoadBuiltinExperiment(std::string_view name, const ExperimentLoadOptions& options) {
  return LoadBuiltinExperimentDefinition(name, options).plan;
}

}  // namespace rotorlab
