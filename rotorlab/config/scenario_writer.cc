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

#include "rotorlab/config/kinds.h"
#include "rotorlab/config/params_fields.h"
#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {
namespace {

using config_internal::EnumNames;
using config_internal::HasFields;
using config_internal::VisitFields;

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

class Writer {
 public:
  std::string& text() { return out_; }

  template <class P>
  void Body(int indent, P& params) {
    auto writer = [&](std::string_view key, auto& field) { Write(indent, key, field); };
    VisitFields(writer, params);
  }

  void Write(int indent, std::string_view key, double value) {
    Line(indent, key, FormatDouble(value));
  }
  void Write(int indent, std::string_view key, const std::optional<double>& value) {
    Line(indent, key, value ? FormatDouble(*value) : "null");
  }
  template <std::integral T>
  requires(!std::same_as<T, bool>) void Write(int indent, std::string_view key, T value) {
    Line(indent, key, fmt::format("{}", value));
  }
  void Write(int indent, std::string_view key, bool value) {
    Line(indent, key, value ? "true" : "false");
  }
  void Write(int indent, std::string_view key, const std::string& value) {
    Line(indent, key, Quote(value));
  }
  // A vector as `[x, y, z]`, a matrix as the list of its rows `[[a, b, c], ...]` (the reader's
  // forms).
  template <int R, int C>
  void Write(int indent, std::string_view key, const Eigen::Matrix<double, R, C>& value) {
    if constexpr (C == 1) {
      Line(indent, key, List(R, [&](int i) { return FormatDouble(value(i, 0)); }));
    } else {
      Line(indent, key, List(R, [&](int i) {
             return List(C, [&](int j) { return FormatDouble(value(i, j)); });
           }));
    }
  }
  template <class E>
  requires std::is_enum_v<E>
  void Write(int indent, std::string_view key, E value) {
    for (const auto& [name, v] : EnumNames<E>::kValues) {
      if (v == value) {
        Line(indent, key, name);
        return;
      }
    }
    Line(indent, key, "null");  // not reachable for a value of the enum
  }
  template <HasFields P>
  void Write(int indent, std::string_view key, P& params) {
    Header(indent, key);
    Body(indent + 2, params);
  }
  void Write(int indent, std::string_view key, QuadrotorParams& params) {
    Header(indent, key);
    // The preset only names the airframe: every field follows, so the values are exact whatever
    // preset is written. An unregistered name cannot be read back and falls back to "paper".
    std::string_view preset = "paper";
    for (const auto& p : AirframePresets()) {
      if (p.name == params.name) preset = p.name;
    }
    Line(indent + 2, "preset", Quote(preset));
    Body(indent + 2, params);
  }
  void Write(int indent, std::string_view key, TrajectoryParams& params) {
    Header(indent, key);
    Line(indent + 2, "type", config_internal::TrajectoryTypeName(params));
    std::visit([&](auto& p) { Body(indent + 2, p); }, params);
  }
  void Write(int indent, std::string_view key, std::vector<DisturbanceParams>& list) {
    if (list.empty()) {
      Line(indent, key, "[]");
      return;
    }
    Header(indent, key);
    for (auto& params : list) {
      out_ += std::string(static_cast<std::size_t>(indent) + 2, ' ');
      out_ += fmt::format("- type: {}\n", config_internal::DisturbanceTypeName(params));
      std::visit([&](auto& p) { Body(indent + 4, p); }, params);
    }
  }
  void Write(int indent, std::string_view key, ControllerParams& params) {
    Header(indent, key);
    Line(indent + 2, "name", ControllerName(params));
    std::visit([&](auto& p) { Body(indent + 2, p); }, params);
  }

 private:
  // "[a, b, c]" of item(0) ... item(n - 1).
  template <class Item>
  static std::string List(int n, Item item) {
    std::string list = "[";
    for (int i = 0; i < n; ++i) {
      if (i > 0) list += ", ";
      list += item(i);
    }
    return list + "]";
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
  ScenarioParams copy = scenario;  // VisitFields takes non-const references
  Writer writer;
  writer.text() =
      "# Fully resolved scenario written by rotorlab: every key with the value that was used.\n"
      "# Format: docs/scenario-format.md. Any command that takes a scenario file reads it back.\n";
  writer.Body(0, copy);
  return std::move(writer.text());
}

}  // namespace rotorlab
