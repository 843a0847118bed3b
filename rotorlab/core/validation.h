#pragma once
// Parameter validation shared by every *Params::Validate(). A problem names the key (dotted, relative
// to the params struct; the config layer prefixes the section), the offending value and the reason,
// including the valid range where there is one. Validation never throws: it returns a list.

#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/core/types.h"

namespace rotorlab {

struct ValidationIssue {
  std::string key;     // e.g. "mass_kg"
  std::string value;   // the offending value as text
  std::string reason;  // e.g. "must be in (0, 1000]"
};

using ValidationIssues = std::vector<ValidationIssue>;

// Prefix every key in `inner` with `prefix` + "." and append to `out`.
void AppendWithPrefix(ValidationIssues& out, std::string_view prefix, const ValidationIssues& inner);

// Formats one issue as "key = value: reason".
std::string FormatIssue(const ValidationIssue& issue);

// Interval checks. `lo_open`/`hi_open` select ( or [. Non-finite values always fail with
// "must be finite". Each returns true when the value passed.
struct Interval {
  double lo;
  double hi;
  bool lo_open = false;
  bool hi_open = false;
};
bool CheckInterval(ValidationIssues& out, std::string_view key, double value, Interval range);
bool CheckPositive(ValidationIssues& out, std::string_view key, double value);     // (0, inf)
bool CheckNonNegative(ValidationIssues& out, std::string_view key, double value);  // [0, inf)
bool CheckFinite(ValidationIssues& out, std::string_view key, double value);

// The same checks on each entry of a vector, keyed "key[0]", "key[1]", "key[2]" as the config
// layer spells vector entries. Each returns true when every entry passed.
bool CheckEachInterval(ValidationIssues& out, std::string_view key, const Vec3& v, Interval range);
bool CheckEachFinite(ValidationIssues& out, std::string_view key, const Vec3& v);
bool CheckEachNonNegative(ValidationIssues& out, std::string_view key, const Vec3& v);

// Text of an interval, e.g. "(0, 1]" or "[0, inf)".
std::string FormatInterval(Interval range);
std::string FormatNumber(double value);

}  // namespace rotorlab
