#include "rotorlab/core/params.h"

#include <fmt/format.h>

#include <cmath>

namespace rotorlab {

std::string ParamTypeText(ParamType type, int rows, int cols) {
  switch (type) {
    case ParamType::kReal:
      return "number";
    case ParamType::kOptionalReal:
      return "number or null";
    case ParamType::kInteger:
      return "integer";
    case ParamType::kUnsigned:
      return "unsigned integer";
    case ParamType::kBool:
      return "boolean";
    case ParamType::kString:
      return "string";
    case ParamType::kVector:
      return fmt::format("list of {} numbers", rows);
    case ParamType::kMatrix:
      return fmt::format("{} lists of {} numbers", rows, cols);
    case ParamType::kEnum:
      return "name";
    case ParamType::kSection:
      return "mapping";
    case ParamType::kPreset:
      return "preset name or mapping";
    case ParamType::kKind:
      return "name or mapping";
    case ParamType::kKindList:
      return "list of mappings";
  }
  return "value";
}

std::optional<Interval> ParamField::RangeOf(int i) const {
  if (!entry_ranges.empty()) {
    return entry_ranges[static_cast<std::size_t>(i) % entry_ranges.size()];
  }
  return range;
}

ParamSchema::ParamSchema(std::string type_name, std::vector<ParamField> fields,
                         std::function<ValidationIssues(const void*)> validate)
    : type_name_(std::move(type_name)),
      fields_(std::move(fields)),
      validate_(std::move(validate)) {}

const ParamField* ParamSchema::Find(std::string_view key) const {
  for (const ParamField& f : fields_) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

std::vector<std::string_view> ParamSchema::Keys() const {
  std::vector<std::string_view> keys;
  keys.reserve(fields_.size());
  for (const ParamField& f : fields_) keys.emplace_back(f.key);
  return keys;
}

namespace {

void CheckNumber(ValidationIssues& out, const std::string& key, double value,
                 const std::optional<Interval>& range) {
  if (range) {
    CheckInterval(out, key, value, *range);
  } else {
    CheckFinite(out, key, value);
  }
}

}  // namespace

ValidationIssues CheckDeclared(const ParamSchema& schema, const void* object) {
  ValidationIssues out;
  void* obj = const_cast<void*>(object);  // the access functions take void*; nothing is written
  for (const ParamField& f : schema.fields()) {
    if (f.checked_when && !f.checked_when(object)) continue;
    switch (f.type) {
      case ParamType::kReal:
        CheckNumber(out, f.key, f.Ref<double>(obj), f.range);
        break;
      case ParamType::kOptionalReal:
        if (const auto& v = f.Ref<std::optional<double>>(obj)) CheckNumber(out, f.key, *v, f.range);
        break;
      case ParamType::kInteger:
        if (f.range) CheckInterval(out, f.key, f.Ref<int>(obj), *f.range);
        break;
      case ParamType::kUnsigned:
        if (f.range) {
          CheckInterval(out, f.key, static_cast<double>(f.Ref<std::uint64_t>(obj)), *f.range);
        }
        break;
      case ParamType::kBool:
        break;
      case ParamType::kString:
        if (f.non_empty && f.Ref<std::string>(obj).empty()) {
          out.push_back({f.key, "\"\"", "must not be empty"});
        }
        break;
      case ParamType::kVector: {
        const double* v = static_cast<const double*>(f.address(obj));
        for (int i = 0; i < f.rows; ++i) {
          CheckNumber(out, fmt::format("{}[{}]", f.key, i), v[i], f.RangeOf(i));
        }
        break;
      }
      case ParamType::kMatrix: {
        // Eigen's default storage is column-major: entry (r, c) is at r + c * rows.
        const double* v = static_cast<const double*>(f.address(obj));
        for (int r = 0; r < f.rows; ++r) {
          for (int c = 0; c < f.cols; ++c) {
            CheckNumber(out, fmt::format("{}[{}][{}]", f.key, r, c), v[r + c * f.rows],
                        f.RangeOf(c));
          }
        }
        break;
      }
      case ParamType::kEnum: {
        const int value = f.get_enum(object);
        bool known = false;
        for (const EnumOption& o : f.options) known |= o.value == value;
        if (!known) {
          std::string names;
          for (const EnumOption& o : f.options) names += (names.empty() ? "" : ", ") + o.name;
          out.push_back({f.key, fmt::format("{}", value), "must be one of " + names});
        }
        break;
      }
      case ParamType::kSection:
      case ParamType::kPreset:
        AppendWithPrefix(out, f.key, f.section->Validate(f.address(obj)));
        break;
      case ParamType::kKind: {
        const auto* value = static_cast<const ParamsValue*>(f.address(obj));
        if (value->empty()) {
          out.push_back({f.key, "none", "must name a " + f.registry->role()});
        } else {
          AppendWithPrefix(out, f.key, value->Validate());
        }
        break;
      }
      case ParamType::kKindList: {
        const std::size_t n = f.list_size(object);
        for (std::size_t i = 0; i < n; ++i) {
          const ParamsValue* value = f.list_at(obj, i);
          const std::string key = fmt::format("{}[{}]", f.key, i);
          if (value->empty()) {
            out.push_back({key, "none", "must name a " + f.registry->role()});
          } else {
            AppendWithPrefix(out, key, value->Validate());
          }
        }
        break;
      }
    }
  }
  return out;
}

}  // namespace rotorlab
