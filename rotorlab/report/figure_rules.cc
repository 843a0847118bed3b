#include "rotorlab/report/figure_rules.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace rotorlab::report {

// Tableau 10 without its grey (grey and black are the reference and the measurements), then
// darker and further hues (Tableau 20b, Dark2, ColorBrewer Paired), chosen to stay apart on white.
const std::array<std::string_view, 20> kControllerPalette = {
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
    "#bcbd22", "#17becf", "#393b79", "#637939", "#b15928", "#6a3d9a", "#7b4173",
    "#1b9e77", "#fb9a99", "#7570b3", "#e7298a", "#e6ab02", "#000080"};

std::string PrettyUnit(std::string_view unit) {
  if (unit == "1" || unit.empty()) return "";
  std::string out;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    const char c = unit[i];
    if (c == '^' && i + 1 < unit.size()) {
      const char e = unit[i + 1];
      if (e == '2') out += "²";
      if (e == '3') out += "³";
      if (e == '-' && i + 2 < unit.size() && unit[i + 2] == '1') {
        out += "⁻¹";
        ++i;
      }
      if (e != '2' && e != '3' && e != '-') out += std::string("^") + e;
      ++i;
      continue;
    }
    if (c == '*') {
      out += "·";
      continue;
    }
    out += c;
  }
  return out;
}

std::string AxisLabel(std::string_view quantity, std::string_view unit) {
  const std::string u = PrettyUnit(unit);
  if (u.empty()) return std::string(quantity);
  return fmt::format("{} [{}]", quantity, u);
}

MetricText DescribeMetric(std::string_view m) {
  struct Entry {
    std::string_view name, title, axis;
  };
  static constexpr std::array<Entry, 22> kWords = {{
      {"rmse_pos_m", "RMS position error", "RMSE"},
      {"steady_state_error_m", "Steady-state error", "SSE"},
      {"steady_state_error_pct", "Steady-state error", "SSE"},
      {"chattering_pct", "Chattering (rotor-speed ripple)", "chattering"},
      {"control_energy_excess_pct", "Control energy above ideal tracking", "excess energy"},
      {"control_energy_J", "Control energy", "energy"},
      {"ise_pos", "Integrated squared position error", "ISE"},
      {"ise_pos_after_disturbance", "Integrated squared error after the onset", "ISE"},
      {"iae_pos", "Integrated absolute position error", "IAE"},
      {"itae_pos", "Time-weighted absolute position error", "ITAE"},
      {"deviated_time_s", "Time deviated beyond the threshold", "time"},
      {"deviation_count", "Deviations beyond the threshold", "deviations"},
      {"max_tilt_rad", "Largest tilt", "tilt"},
      {"max_error_m", "Largest position error", "error"},
      {"settling_time_s", "Settling time (2 % band)", "settling time"},
      {"overshoot_pct", "Overshoot (largest axis)", "overshoot"},
      {"saturation_fraction", "Time at a rotor limit", "fraction"},
      {"pe_delay_s", "Position estimator delay", "delay"},
      {"do_delay_s", "Disturbance observer delay", "delay"},
      {"first_deviation_s", "First deviation", "time"},
      {"first_return_s", "First return", "time"},
      {"remains_deviated", "Still deviated at the end", "share"},
  }};
  for (const Entry& e : kWords) {
    if (e.name == m) return {std::string(e.title), std::string(e.axis)};
  }
  // Spelt out: the unit suffix dropped, underscores as spaces, the first letter capital.
  std::string s(m);
  for (const std::string_view suffix : {"_m", "_s", "_pct", "_rad", "_mps", "_mps2", "_radps2"}) {
    if (s.size() > suffix.size() && s.ends_with(suffix)) {
      s.resize(s.size() - suffix.size());
      break;
    }
  }
  std::replace(s.begin(), s.end(), '_', ' ');
  std::string axis = s;
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return {s, axis};
}

std::pair<double, double> PaddedRange(std::pair<double, double> data, double min_span,
                                      double pad_fraction) {
  double lo = data.first, hi = data.second;
  double span = hi - lo;
  const double pad = span > 0.0 ? pad_fraction * span : std::max(1e-3 * std::abs(lo), 1e-6);
  lo -= pad;
  hi += pad;
  span = hi - lo;
  if (span < min_span) {
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * min_span;
    hi = mid + 0.5 * min_span;
  }
  return {lo, hi};
}

double NiceStep(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double scale = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * scale >= raw * (1.0 - 1e-9)) return m * scale;
  }
  return 10.0 * scale;
}

double BarTop(double largest) {
  if (!(largest > 0.0) || !std::isfinite(largest)) return 1.0;
  const double step = NiceStep(largest / 5.0);
  // Rounded to 12 digits, so that 3 steps of 0.1 read 0.3 in the script.
  return std::stod(fmt::format("{:.12g}", std::ceil(largest * 1.08 / step) * step));
}

bool Coincide(std::span<const double> a, std::span<const double> b, double span, double fraction) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n == 0 || !(span > 0.0)) return false;
  const double tol = fraction * span;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
    if (std::abs(a[i] - b[i]) > tol) return false;
  }
  return true;
}

Spread IntervalIfRunsDiffer(std::optional<double> sd, std::optional<double> ci_low,
                            std::optional<double> ci_high) {
  Spread s;
  if (!ci_low || !ci_high || !(*ci_high > *ci_low)) return s;
  if (sd && !(*sd > 0.0)) return s;
  s.low = ci_low;
  s.high = ci_high;
  return s;
}

double TextWidthPx(std::string_view text, double font_px) {
  // DejaVu Sans advances, in em: narrow punctuation and i/l/j about 0.3, capitals and m/w about
  // 0.8, the rest (lower case, digits) about 0.62. A UTF-8 continuation byte adds nothing.
  double em = 0.0;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c & 0xC0) == 0x80) continue;
    if (c == ' ' || c == '.' || c == ',' || c == ':' || c == ';' || c == 'i' || c == 'l' ||
        c == 'j' || c == '|' || c == '\'' || c == '(' || c == ')' || c == '[' || c == ']' ||
        c == 'f' || c == 't' || c == 'r') {
      em += 0.34;
    } else if ((c >= 'A' && c <= 'Z') || c == 'm' || c == 'w' || c == '%' || c >= 0xC0) {
      em += 0.8;
    } else {
      em += 0.62;
    }
  }
  return em * font_px;
}

}  // namespace rotorlab::report
