// ScenarioParams -> YAML text with every key (docs/scenario-format.md). Written by hand rather than
// with YAML::Emitter so that numbers come out in shortest round-trip form ("0.1", not
// "0.10000000000000001") and the text is byte-stable across yaml-cpp versions.

#include <fmt/format.h>

#include <Eigen/Core>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "rotorlab/config/params_text.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/core/params.h"

namespace rotorlab {
namespace config_internal {

std::string FormatDouble(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", value);
}

// A YAML double-quoted scalar; escapes everything outside printable ASCII except UTF-8 bytes.
std::string Quote(std::string_view text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          out += fmt::format("\\x{:02X}", c);
        } else {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

std::string FormatScalarField(const ParamField& f, const void* object) {
  void* obj = const_cast<void*>(object);
  switch (f.type) {
    case ParamType::kReal:
      return FormatDouble(f.Ref<double>(obj));
    case ParamType::kOptionalReal: {
      const auto& v = f.Ref<std::optional<double>>(obj);
      return v ? FormatDouble(*v) : "null";
    }
    case ParamType::kInteger:
      return fmt::format("{}", f.Ref<int>(obj));
    case ParamType::kUnsigned:
      return fmt::format("{}", f.Ref<std::uint64_t>(obj));
    case ParamType::kBool:
      return f.Ref<bool>(obj) ? "true" : "false";
    case ParamType::kString:
      return Quote(f.Ref<std::string>(obj));
    case ParamType::kVector:
    case ParamType::kMatrix: {
      // Eigen stores column-major: entry (r, c) is at r + c * rows.
      const double* v = static_cast<const double*>(f.address(obj));
      auto row = [&](int r) {
        std::string list = "[";
        for (int c = 0; c < f.cols; ++c) {
          if (c > 0) list += ", ";
          list += FormatDouble(v[r + c * f.rows]);
        }
        return list + "]";
      };
      if (f.type == ParamType::kMatrix) {
        std::string out = "[";
        for (int r = 0; r < f.rows; ++r) out += (r > 0 ? ", " : "") + row(r);
        return out + "]";
      }
      std::string list = "[";
      for (int i = 0; i < f.rows; ++i) {
        if (i > 0) list += ", ";
        list += FormatDouble(v[i]);
      }
      return list + "]";
    }
    case ParamType::kEnum: {
      const int value = f.get_enum(object);
      for (const EnumOption& o : f.options) {
        if (o.value == value) return o.name;
      }
      return "null";  // not reachable for a value of the enum
    }
    case ParamType::kSection:
    case ParamType::kPreset:
    case ParamType::kKind:
    case ParamType::kKindList:
      break;
  }
  return "";
}

}  // namespace config_internal

namespace {

using config_internal::Quote;

class Writer {
 public:
  std::string& text() { return out_; }

  void Body(int indent, const ParamSchema& schema, const void* object) {
    for (const ParamField& f : schema.fields()) Write(indent, f, object);
  }

 private:
  void Write(int indent, const ParamField& f, const void* object) {
    void* obj = const_cast<void*>(object);  // the access functions take void*; nothing is written
    switch (f.type) {
      case ParamType::kSection:
        Header(indent, f.key);
        Body(indent + 2, *f.section, f.address(obj));
        return;
      case ParamType::kPreset:
        // The preset only names the starting point: every field follows, so the values are exact
        // whatever preset is written.
        Header(indent, f.key);
        Line(indent + 2, f.selector, Quote(f.preset_name(object)));
        Body(indent + 2, *f.section, f.address(obj));
        return;
      case ParamType::kKind: {
        const auto& value = *static_cast<const ParamsValue*>(f.address(obj));
        Header(indent, f.key);
        Line(indent + 2, f.selector, value.info().written_name);
        Body(indent + 2, *value.info().schema, value.data());
        return;
      }
      case ParamType::kKindList: {
        const std::size_t n = f.list_size(object);
        if (n == 0) {
          Line(indent, f.key, "[]");
          return;
        }
        Header(indent, f.key);
        for (std::size_t i = 0; i < n; ++i) {
          const ParamsValue& value = *f.list_at(obj, i);
          out_ += std::string(static_cast<std::size_t>(indent) + 2, ' ');
          out_ += fmt::format("- {}: {}\n", f.selector, value.info().written_name);
          Body(indent + 4, *value.info().schema, value.data());
        }
        return;
      }
      default:
        Line(indent, f.key, config_internal::FormatScalarField(f, object));
        return;
    }
  }

  void Line(int indent, std::string_view key, std::string_view value) {
    out_ += std::string(static_cast<std::size_t>(indent), ' ');
    out_ += key;
    out_ += ": ";
    out_ += value;
    out_ += '\n';
  }
  void Header(int indent, std::string_view key) {
    out_ += std::string(static_cast<std::size_t>(indent), ' ');
    out_ += key;
    out_ += ":\n";
  }

  std::string out_;
};

}  // namespace

std::string DumpScenarioYaml(const ScenarioParams& scenario) {
  Writer writer;
  writer.text() =
      "# Fully resolved scenario written by rotorlab: every key with the value that was used.\n"
      "# Format: docs/scenario-format.md. Any command that takes a scenario file reads it back.\n";
  writer.Body(0, SchemaOf<ScenarioParams>(), &scenario);
  return std::move(writer.text());
}

}  // namespace rotorlab
