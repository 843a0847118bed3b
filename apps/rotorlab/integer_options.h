#pragma once
// Integer options parsed exactly (README "The command line"): decimal digits only, no sign, hex,
// fraction, exponent or spaces, within [min, max]. CLI11's own conversion accepts 0x10, -1 (then
// wrapped into an unsigned) and clamps an overflow; these options take the text and parse it here.
// Anything else is bad input (a ConfigError, one line, exit 2) naming the option and the range:
//   --seed: '0x10' is not a decimal integer from 0 to 18446744073709551615
//   --jobs: -1 is out of range: valid values are 0 to 2147483647

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <concepts>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "rotorlab/config/config_error.h"

namespace rotorlab::cli {

// `text` as an integer in [min, max]; ConfigError("--name: ...") otherwise. A negative decimal
// number is out of range (every option counts from 0 or 1), any other non-digit text is not a
// decimal integer.
inline std::uint64_t ParseDecimalOption(const std::string& option, std::string_view text,
                                        std::uint64_t min, std::uint64_t max) {
  auto all_digits = [](std::string_view s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
  };
  const bool negative = text.size() > 1 && text[0] == '-' && all_digits(text.substr(1));
  const bool digits = all_digits(text);
  std::uint64_t value = 0;
  const auto [end, ec] = digits ? std::from_chars(text.data(), text.data() + text.size(), value)
                                : std::from_chars_result{text.data(), std::errc::invalid_argument};
  const ConfigError::Location where{option, 0, ""};
  if (negative ||
      (digits && (ec == std::errc::result_out_of_range || value < min || value > max))) {
    throw ConfigError(where, fmt::format("{} is out of range: valid values are {} to {}",
                                         EchoValue(text), min, max));
  }
  if (!digits || ec != std::errc{}) {
    throw ConfigError(where, fmt::format("'{}' is not a decimal integer from {} to {}",
                                         EchoValue(text), min, max));
  }
  return value;
}

template <std::integral T>
constexpr std::uint64_t MaxOf() {
  return static_cast<std::uint64_t>(std::numeric_limits<T>::max());
}

// An option whose value is stored in `out` (an integer, or an optional one set only when given).
template <class T>
CLI::Option* AddDecimalOption(CLI::App* cmd, const std::string& name, T& out,
                              const std::string& help, std::uint64_t min, std::uint64_t max) {
  return cmd
      ->add_option_function<std::string>(
          name,
          [&out, name, min, max](const std::string& text) {
            const std::uint64_t value = ParseDecimalOption(name, text, min, max);
            if constexpr (std::integral<T>) {
              out = static_cast<T>(value);
            } else {
              out = static_cast<typename T::value_type>(value);
            }
          },
          help)
      ->type_name("N");
}

}  // namespace rotorlab::cli
