#pragma once
// The rules every report figure follows (issue 17, docs/report.md#figure-rules), as functions the
// figure code calls instead of per-figure choices:
//   * words, not identifiers: a metric's title and axis name (DescribeMetric), units in the usual
//     notation (PrettyUnit: "m^2*s" -> "m²·s");
//   * axes that mean something: a position panel spans at least kMinPositionSpanM, so millimetre
//     ripple is not blown up to fill the panel (PaddedRange);
//   * every series visible: series that coincide are found (Coincide) and drawn wide under thin;
//     more than kMaxOverlaid series become small multiples;
//   * one qualitative palette for controllers only (kControllerPalette); every other series is
//     black, grey or a neutral tone (kNeutral);
//   * intervals only where runs differ (Spread);
//   * labels never clipped: text widths are estimated (TextWidthPx) and margins made from them.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rotorlab::report {

// Twenty colours for controllers, and for nothing else.
extern const std::array<std::string_view, 20> kControllerPalette;
// Other series: the reference or true value, a measurement, neutral bands and lines.
inline constexpr std::string_view kInk = "#000000";
inline constexpr std::string_view kMuted = "#555555";
inline constexpr std::string_view kNeutral = "#4d4d4d";
inline constexpr std::string_view kNeutralBand = "#b3b3b3";
inline constexpr std::string_view kContext = "#c8c8c8";  // the other series of a small multiple

// A position panel (x, y, z against the reference) spans at least this much: a hover held to a
// millimetre is drawn as the flat line it is.
inline constexpr double kMinPositionSpanM = 0.5;

// "m^2*s" -> "m²·s", "rad/s^2" -> "rad/s²", "N*m" -> "N·m"; "1" (dimensionless) -> "".
std::string PrettyUnit(std::string_view unit);

// "RMSE [m]"; the quantity alone when `unit` is dimensionless.
std::string AxisLabel(std::string_view quantity, std::string_view unit);

struct MetricText {
  std::string title;  // "RMS position error"
  std::string axis;   // "RMSE" (the y label, with the unit added)
};
// The words for a metric of docs/metrics.md; an unknown name is spelt out from its identifier.
MetricText DescribeMetric(std::string_view metric);

// An explicit [lo, hi] holding [data.first, data.second] with a margin, at least `min_span` wide
// (centred on the data) and never empty.
std::pair<double, double> PaddedRange(std::pair<double, double> data, double min_span = 0.0,
                                      double pad_fraction = 0.06);

// 1, 2, 2.5 or 5 times a power of ten, the nearest at or above `raw` (> 0).
double NiceStep(double raw);

// A bar chart's top: `largest` plus headroom, rounded up to a tick step, so that no bar or
// whisker touches the frame.
double BarTop(double largest);

// Two series drawn on the same axes coincide when they differ by at most `fraction` of the
// panel's span everywhere (compared over their common length; non-finite points skipped).
bool Coincide(std::span<const double> a, std::span<const double> b, double span,
              double fraction = 0.004);

// Statistics over seeds: whether the runs differ at all (a noise-free scenario gives identical
// runs, whose "95 % interval" would claim a spread that is not there).
struct Spread {
  std::optional<double> low, high;  // the 95 % interval, when there is one and it has width
  bool any() const { return low.has_value(); }
};
Spread IntervalIfRunsDiffer(std::optional<double> sd, std::optional<double> ci_low,
                            std::optional<double> ci_high);

// Estimated width in pixels of `text` in DejaVu Sans at `font_px` (an em): the layouts use it to
// make room for tick labels and legends instead of letting them run off the canvas.
double TextWidthPx(std::string_view text, double font_px);

}  // namespace rotorlab::report
