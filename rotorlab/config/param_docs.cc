#include "rotorlab/config/param_docs.h"

#include <fmt/format.h>

#include <stdexcept>

#include "rotorlab/config/params_text.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/disturbance/disturbance_registry.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/trajectory/trajectory_registry.h"

namespace rotorlab {
namespace {

std::string Join(const std::vector<std::string>& parts, std::string_view sep) {
  std::string out;
  for (const auto& p : parts) {
    if (!out.empty()) out += sep;
    out += p;
  }
  return out;
}

std::vector<std::string> Split(std::string_view text, char sep) {
  std::vector<std::string> out;
  while (true) {
    const std::size_t pos = text.find(sep);
    out.emplace_back(text.substr(0, pos));
    if (pos == std::string_view::npos) return out;
    text.remove_prefix(pos + 1);
  }
}

std::string Bound(double v) {
  if (v == std::numeric_limits<double>::infinity()) return "∞";
  if (v == -std::numeric_limits<double>::infinity()) return "−∞";
  return FormatNumber(v);
}

std::string IntervalText(const Interval& r) {
  return fmt::format("{}{}, {}{}", r.lo_open ? '(' : '[', Bound(r.lo), Bound(r.hi),
                     r.hi_open ? ')' : ']');
}

std::string ValidText(const ParamField& f) {
  std::string out;
  switch (f.type) {
    case ParamType::kReal:
    case ParamType::kOptionalReal:
      out = f.range ? IntervalText(*f.range) : "finite";
      break;
    case ParamType::kInteger:
    case ParamType::kUnsigned:
      out = f.range ? IntervalText(*f.range) : "any";
      break;
    case ParamType::kVector:
    case ParamType::kMatrix:
      if (!f.entry_ranges.empty()) {
        std::vector<std::string> parts;
        for (const Interval& r : f.entry_ranges) parts.push_back(IntervalText(r));
        out = Join(parts, ", ");
      } else {
        out = f.range ? "each " + IntervalText(*f.range) : "finite";
      }
      break;
    case ParamType::kEnum: {
      std::vector<std::string> names;
      for (const EnumOption& o : f.options) names.push_back(o.name);
      out = Join(names, ", ");
      break;
    }
    case ParamType::kBool:
      out = "true, false";
      break;
    case ParamType::kString:
      out = f.non_empty ? "not empty" : "any";
      break;
    case ParamType::kSection:
      out = "a mapping of its keys";
      break;
    case ParamType::kPreset: {
      std::vector<std::string> names;
      for (const PresetOption& p : f.presets()) names.push_back(p.name);
      out = "a preset (" + Join(names, ", ") + ") or a mapping";
      break;
    }
    case ParamType::kKind:
      out = "a registered " + f.registry->role() + ": " + f.registry->NameList();
      break;
    case ParamType::kKindList:
      out = "entries of: " + f.registry->NameList();
      break;
  }
  if (!f.range_note.empty()) {
    out += (f.range_note.starts_with("and ") ? " " : "; ") + f.range_note;
  }
  if (!f.checked_when_note.empty()) out += ", checked only " + f.checked_when_note;
  return out;
}

std::string DefaultText(const ParamField& f, const void* object) {
  void* obj = const_cast<void*>(object);
  switch (f.type) {
    case ParamType::kSection:
      return "–";
    case ParamType::kPreset:
      return f.preset_name(object);
    case ParamType::kKind:
      return static_cast<const ParamsValue*>(f.address(obj))->name();
    case ParamType::kKindList: {
      std::vector<std::string> names;
      for (std::size_t i = 0; i < f.list_size(object); ++i)
        names.push_back(f.list_at(obj, i)->name());
      return "[" + Join(names, ", ") + "]";
    }
    default:
      return config_internal::FormatScalarField(f, object);
  }
}

void Describe(const ParamSchema& schema, const void* object, bool flatten,
              const std::string& prefix, std::vector<ParamRow>& out) {
  void* obj = const_cast<void*>(object);
  for (const ParamField& f : schema.fields()) {
    const std::string key = prefix.empty() ? f.key : prefix + "." + f.key;
    const bool nested = f.type == ParamType::kSection || f.type == ParamType::kPreset;
    if (flatten && nested) {
      if (f.type == ParamType::kPreset) {
        out.push_back({key + "." + f.selector, "name", "", f.preset_name(object), ValidText(f),
                       "the preset the section starts from; " + f.description});
      }
      Describe(*f.section, f.address(obj), flatten, key, out);
      continue;
    }
    out.push_back({key, ParamTypeText(f.type, f.rows, f.cols), f.unit, DefaultText(f, object),
                   ValidText(f), f.description});
  }
}

// A table cell: pipes escaped, empty shown as a dash.
std::string Cell(std::string_view text) {
  if (text.empty()) return "–";
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

// The unit column of the docs also says what a non-number is.
std::string UnitCell(const ParamRow& row, const ParamField& f) {
  if (!row.unit.empty()) return Cell(row.unit);
  switch (f.type) {
    case ParamType::kBool:
      return "boolean";
    case ParamType::kEnum:
      return "name";
    case ParamType::kString:
      return "string";
    case ParamType::kInteger:
    case ParamType::kUnsigned:
      return "integer";
    case ParamType::kSection:
      return "mapping";
    case ParamType::kPreset:
      return "preset or mapping";
    case ParamType::kKind:
      return "name or mapping";
    case ParamType::kKindList:
      return "list";
    default:
      return "–";
  }
}

struct Column {
  std::string label;
  const void* object;
};

// The struct `path` ("estimation.observer") leads to from (schema, object).
std::pair<const ParamSchema*, const void*> Descend(const ParamSchema* schema, const void* object,
                                                   std::string_view path, std::string_view spec) {
  if (path.empty()) return {schema, object};
  for (const std::string& part : Split(path, '.')) {
    const ParamField* f = schema->Find(part);
    if (f == nullptr || (f->type != ParamType::kSection && f->type != ParamType::kPreset)) {
      throw std::invalid_argument(fmt::format("params table '{}': '{}' is not a section of {}",
                                              spec, part, schema->type_name()));
    }
    object = f->address(const_cast<void*>(object));
    schema = f->section;
  }
  return {schema, object};
}

}  // namespace

std::vector<ParamRow> DescribeParams(const ParamSchema& schema, const void* defaults,
                                     bool flatten) {
  std::vector<ParamRow> rows;
  Describe(schema, defaults, flatten, "", rows);
  return rows;
}

const KindRegistryBase* RegistryOfRole(std::string_view role) {
  if (role == "controller") return &ControllerKind::Registry();
  if (role == "trajectory") return &TrajectoryKind::Registry();
  if (role == "disturbance") return &DisturbanceKind::Registry();
  return nullptr;
}

std::string RenderParamTable(std::string_view spec) {
  static const ScenarioParams kDefaults;
  const std::size_t slash = spec.find('/');
  const std::string_view root = spec.substr(0, slash);
  const std::string_view sections =
      slash == std::string_view::npos ? std::string_view{} : spec.substr(slash + 1);

  std::vector<Column> roots;
  const ParamSchema* schema = nullptr;
  if (root == "scenario") {
    schema = &SchemaOf<ScenarioParams>();
    roots.push_back({"default", &kDefaults});
  } else {
    const std::size_t colon = root.find(':');
    const KindRegistryBase* registry =
        colon == std::string_view::npos ? nullptr : RegistryOfRole(root.substr(0, colon));
    if (registry == nullptr) {
      throw std::invalid_argument(fmt::format(
          "params table '{}': expected scenario or controller|trajectory|disturbance:NAME", spec));
    }
    for (const std::string& name : Split(root.substr(colon + 1), ',')) {
      const KindInfo* kind = registry->FindInfo(name);
      if (kind == nullptr) {
        throw std::invalid_argument(
            fmt::format("params table '{}': unknown {} '{}'", spec, registry->role(), name));
      }
      if (schema != nullptr && kind->schema != schema) {
        throw std::invalid_argument(
            fmt::format("params table '{}': the kinds do not share one struct", spec));
      }
      schema = kind->schema;
      roots.push_back({"`" + name + "`", kind->defaults});
    }
  }

  std::vector<Column> columns;
  const ParamSchema* table_schema = nullptr;
  const std::vector<std::string> paths =
      sections.empty() ? std::vector<std::string>{""} : Split(sections, ',');
  if (paths.size() > 1 && roots.size() > 1) {
    throw std::invalid_argument(
        fmt::format("params table '{}': several kinds and several sections at once", spec));
  }
  for (const Column& r : roots) {
    for (const std::string& path : paths) {
      const auto [s, object] = Descend(schema, r.object, path, spec);
      if (table_schema != nullptr && s != table_schema) {
        throw std::invalid_argument(
            fmt::format("params table '{}': the sections do not share one struct", spec));
      }
      table_schema = s;
      columns.push_back({paths.size() > 1 ? "`" + path + "`" : r.label, object});
    }
  }

  // One default column per distinct set of defaults; identical ones share a column.
  std::vector<std::vector<ParamRow>> rows;
  for (const Column& c : columns) rows.push_back(DescribeParams(*table_schema, c.object, false));
  std::vector<std::string> labels;
  std::vector<std::size_t> representative;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    bool merged = false;
    for (std::size_t k = 0; k < representative.size(); ++k) {
      bool same = true;
      for (std::size_t i = 0; i < rows[c].size(); ++i) {
        same &= rows[c][i].default_value == rows[representative[k]][i].default_value;
      }
      if (same) {
        labels[k] += ", " + columns[c].label;
        merged = true;
        break;
      }
    }
    if (!merged) {
      labels.push_back(columns[c].label);
      representative.push_back(c);
    }
  }
  if (labels.size() == 1) labels[0] = "default";

  std::string out = "| key | unit |";
  for (const std::string& l : labels) out += " " + l + " |";
  out += " valid | meaning |\n|---|---|";
  for (std::size_t k = 0; k < labels.size(); ++k) out += "---|";
  out += "---|---|\n";
  const std::span<const ParamField> fields = table_schema->fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const ParamRow& row = rows[0][i];
    out += fmt::format("| `{}` | {} |", row.key, UnitCell(row, fields[i]));
    for (const std::size_t c : representative) {
      const std::string& d = rows[c][i].default_value;
      out += d == "–" ? std::string(" – |") : fmt::format(" `{}` |", Cell(d));
    }
    out += fmt::format(" {} | {} |\n", Cell(row.valid), Cell(row.description));
  }
  return out;
}

std::string RenderDocTables(std::string_view text) {
  constexpr std::string_view kBegin = "<!-- BEGIN params ";
  constexpr std::string_view kEnd = "<!-- END params -->";
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t begin = text.find(kBegin, pos);
    if (begin == std::string_view::npos) break;
    const std::size_t close = text.find("-->", begin);
    const std::size_t line_end = text.find('\n', begin);
    if (close == std::string_view::npos || line_end == std::string_view::npos || close > line_end) {
      throw std::invalid_argument("params table marker without '-->' on its line");
    }
    std::string_view spec = text.substr(begin + kBegin.size(), close - begin - kBegin.size());
    while (!spec.empty() && spec.back() == ' ') spec.remove_suffix(1);
    const std::size_t end = text.find(kEnd, line_end);
    if (end == std::string_view::npos) {
      throw std::invalid_argument(fmt::format("params table '{}' has no '{}'", spec, kEnd));
    }
    out += text.substr(pos, line_end + 1 - pos);
    out += RenderParamTable(spec);
    pos = end;
  }
  out += text.substr(pos);
  return out;
}

}  // namespace rotorlab
