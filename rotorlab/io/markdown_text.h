#pragma once
// How summary.md writes numbers and labels (docs/experiment-output.md "Numbers"), shared by the
// summary writer (experiment_writer.cc) and the findings writer (findings_writer.cc) so that a
// number reads the same in a table and in a sentence.

#include <optional>
#include <string>
#include <string_view>

namespace rotorlab::io::md {

// `sig` significant digits: fixed notation from 1e-3 to below 1e6, scientific outside; "0" for
// zero; a value that rounds to zero is shown unsigned.
std::string Sig(double x, int sig = 3);

// Decimals that show a 95 % half-width with two significant digits; nullopt when that would need
// more than six decimals (the numbers then go in scientific notation).
std::optional<int> CiDecimals(double half_width);

// x with `decimals` decimals, a value that rounds to zero unsigned.
std::string Fixed(double x, int decimals);

// mean ± half-width of the 95 % interval, the mean rounded to the half-width's precision; the
// plain mean without an interval.
std::string MeanCi(double mean, const std::optional<double>& low,
                   const std::optional<double>& high);

// A paired difference as "mean" and " [low, high]" (empty without an interval), so the unit can
// go between them; both at the interval's precision.
struct DiffText {
  std::string mean;
  std::string interval;
};
DiffText Diff(double mean, const std::optional<double>& low, const std::optional<double>& high);

// "12.3 %" of a fraction 0.123.
std::string Percent(double fraction);

// A label in a code span; '|' escaped (GFM ends a table cell on it even there).
std::string Code(std::string_view label);

// A unit such as "m^2*s" in plain table text ('*', '|', '_' escaped).
std::string UnitText(std::string_view unit);

}  // namespace rotorlab::io::md
