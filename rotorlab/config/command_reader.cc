#include "rotorlab/config/command_reader.h"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "rotorlab/config/read_text.h"

namespace rotorlab {
namespace {

constexpr std::array<std::string_view, 5> kColumns = {"t", "cmd1", "cmd2", "cmd3", "cmd4"};

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> out;
  while (true) {
    const std::size_t comma = line.find(',');
    out.push_back(Trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  return out;
}

// A decimal number as CSV writers produce it (from_chars: no leading '+', hex or spaces), or
// nullopt; non-finite spellings (nan, inf) parse and are caught by the caller.
std::optional<double> ParseDouble(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || end != text.data() + text.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    // Underflow is a (tiny) number; overflow is not finite.
    const double v = std::strtod(std::string(text).c_str(), nullptr);
    return v;
  }
  if (ec != std::errc{}) return std::nullopt;
  return value;
}

}  // namespace

RotorCommandSchedule ParseRotorCommands(std::string_view text, std::string_view source_name,
                                        double horizon_s) {
  const std::string source(source_name);
  auto fail = [&](int line, std::string_view key, std::string reason) {
    throw ConfigError(source, line, std::string(key), std::move(reason));
  };

  RotorCommandSchedule out;
  std::array<std::size_t, kColumns.size()> index{};
  std::size_t header_fields = 0;
  bool have_header = false;
  int line_no = 0;
  int first_line = 0, last_line = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = text.substr(0, nl);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    ++line_no;
    if (Trim(line).empty()) continue;
    const std::vector<std::string_view> fields = SplitFields(line);
    if (!have_header) {
      have_header = true;
      header_fields = fields.size();
      for (std::size_t c = 0; c < kColumns.size(); ++c) {
        std::optional<std::size_t> found;
        for (std::size_t f = 0; f < fields.size(); ++f) {
          if (fields[f] != kColumns[c]) continue;
          if (found) {
            fail(line_no, "header",
                 fmt::format("column '{}' is named twice (fields {} and {})", kColumns[c],
                             *found + 1, f + 1));
          }
          found = f;
        }
        if (!found) {
          fail(line_no, "header",
               fmt::format("no column '{}' (the header must name t, cmd1, cmd2, cmd3, cmd4; "
                           "other columns are ignored)",
                           kColumns[c]));
        }
        index[c] = *found;
      }
      continue;
    }
    if (fields.size() < header_fields) {
      fail(
          line_no, "",
          fmt::format("expected {} fields as in the header, got {}", header_fields, fields.size()));
    }
    std::array<double, kColumns.size()> values{};
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      const std::string_view field = fields[index[c]];
      const std::optional<double> v = ParseDouble(field);
      if (!v)
        fail(line_no, kColumns[c], fmt::format("expected a number, got '{}'", EchoValue(field)));
      if (!std::isfinite(*v))
        fail(line_no, kColumns[c], fmt::format("{} must be finite", EchoValue(field)));
      values[c] = *v;
    }
    if (!out.t_s.empty() && !(values[0] > out.t_s.back())) {
      fail(line_no, "t",
           fmt::format("{} is not after the previous row's t = {} (times must increase)", values[0],
                       out.t_s.back()));
    }
    if (out.t_s.empty()) first_line = line_no;
    last_line = line_no;
    out.t_s.push_back(values[0]);
    out.command_radps.emplace_back(values[1], values[2], values[3], values[4]);
  }
  if (!have_header) {
    fail(0, "", "empty file (expected a CSV header naming t, cmd1, cmd2, cmd3, cmd4)");
  }
  if (out.t_s.empty()) fail(0, "", "no command rows after the header");
  if (out.t_s.front() > 0.0) {
    fail(first_line, "t",
         fmt::format("the first command is at t = {} s; the commands must start at or before "
                     "t = 0",
                     out.t_s.front()));
  }
  if (out.t_s.back() < horizon_s) {
    fail(last_line, "t",
         fmt::format("the last row is at t = {} s, before the end of the horizon, {} s: the rows "
                     "must cover [0, horizon_s] (each command is held until the next row's t)",
                     out.t_s.back(), horizon_s));
  }
  return out;
}

RotorCommandSchedule LoadRotorCommands(const std::filesystem::path& path, double horizon_s) {
  return ParseRotorCommands(
      config_internal::ReadTextFile(path, config_internal::kMaxCommandFileBytes), path.string(),
      horizon_s);
}

}  // namespace rotorlab
