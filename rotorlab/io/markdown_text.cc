#include "rotorlab/io/markdown_text.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rotorlab::io::md {
namespace {

// "-0.00" reads as a sign error in a table; a value that rounds to zero is shown unsigned.
std::string DropNegativeZero(std::string s) {
  if (!s.empty() && s[0] == '-' && s.find_first_not_of("0.", 1) == std::string::npos) {
    s.erase(0, 1);
  }
  return s;
}

// Decimal exponent of |x| after rounding to `sig` significant digits (9.996 at 3 digits is 10.0,
// exponent 1), so the number of decimals follows the digits actually shown.
int RoundedExponent(double x, int sig) {
  const std::string e = fmt::format("{:.{}e}", x, sig - 1);
  return std::atoi(e.c_str() + e.find('e') + 1);
}

}  // namespace

std::string Sig(double x, int sig) {
  if (!std::isfinite(x)) return fmt::format("{}", x);
  if (x == 0.0) return "0";
  const int e = RoundedExponent(x, sig);
  if (e < -3 || e >= 6) return fmt::format("{:.{}e}", x, sig - 1);
  return DropNegativeZero(fmt::format("{:.{}f}", x, std::max(0, sig - 1 - e)));
}

std::optional<int> CiDecimals(double half_width) {
  if (!(half_width > 0.0) || !std::isfinite(half_width)) return std::nullopt;
  const int decimals = std::max(0, 1 - RoundedExponent(half_width, 2));
  if (decimals > 6) return std::nullopt;
  return decimals;
}

std::string Fixed(double x, int decimals) {
  return DropNegativeZero(fmt::format("{:.{}f}", x, decimals));
}

std::string MeanCi(double mean, const std::optional<double>& low,
                   const std::optional<double>& high) {
  if (!low || !high) return Sig(mean);
  const double half_width = 0.5 * (*high - *low);
  const std::optional<int> decimals = CiDecimals(half_width);
  if (!decimals) return fmt::format("{} ± {}", Sig(mean), Sig(half_width, 2));
  return fmt::format("{} ± {}", Fixed(mean, *decimals), Fixed(half_width, *decimals));
}

DiffText Diff(double mean, const std::optional<double>& low, const std::optional<double>& high) {
  if (!low || !high) return {Sig(mean), ""};
  const std::optional<int> decimals = CiDecimals(0.5 * (*high - *low));
  if (!decimals) return {Sig(mean), fmt::format(" [{}, {}]", Sig(*low), Sig(*high))};
  return {Fixed(mean, *decimals),
          fmt::format(" [{}, {}]", Fixed(*low, *decimals), Fixed(*high, *decimals))};
}

std::string Percent(double fraction) {
  return fmt::format("{} %", Sig(100.0 * fraction));
}

std::string Code(std::string_view label) {
  std::string escaped;
  for (const char c : label) {
    if (c == '|') escaped += '\\';
    escaped += c;
  }
  const std::string_view fence = label.find('`') == std::string_view::npos ? "`" : "`` ";
  const std::string_view close = fence.size() == 1 ? "`" : " ``";
  return fmt::format("{}{}{}", fence, escaped, close);
}

std::string UnitText(std::string_view unit) {
  std::string out;
  for (const char c : unit) {
    if (c == '*' || c == '|' || c == '_') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace rotorlab::io::md
