#include "rotorlab/core/validation.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace rotorlab {

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

std::string FormatInterval(Interval range) {
  return fmt::format("{}{}, {}{}", range.lo_open ? '(' : '[', FormatNumber(range.lo),
                     FormatNumber(range.hi), range.hi_open ? ')' : ']');
}

void AppendWithPrefix(ValidationIssues& out, std::string_view prefix, const ValidationIssues& inner) {
  for (const auto& issue : inner) {
    out.push_back({prefix.empty() ? issue.key : fmt::format("{}.{}", prefix, issue.key),
                   issue.value, issue.reason});
  }
}

std::string FormatIssue(const ValidationIssue& issue) {
  return fmt::format("{} = {}: {}", issue.key, issue.value, issue.reason);
}

bool CheckFinite(ValidationIssues& out, std::string_view key, double value) {
  if (std::isfinite(value)) return true;
  out.push_back({std::string(key), FormatNumber(value), "must be finite"});
  return false;
}

bool CheckInterval(ValidationIssues& out, std::string_view key, double value, Interval range) {
  if (!CheckFinite(out, key, value)) return false;
  const bool lo_ok = range.lo_open ? value > range.lo : value >= range.lo;
  const bool hi_ok = range.hi_open ? value < range.hi : value <= range.hi;
  if (lo_ok && hi_ok) return true;
  out.push_back({std::string(key), FormatNumber(value),
                 fmt::format("must be in {}", FormatInterval(range))});
  return false;
}

bool CheckPositive(ValidationIssues& out, std::string_view key, double value) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return CheckInterval(out, key, value, {0.0, kInf, true, true});
}

bool CheckNonNegative(ValidationIssues& out, std::string_view key, double value) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return CheckInterval(out, key, value, {0.0, kInf, false, true});
}

namespace {

template <class Check>
bool CheckEach(ValidationIssues& out, std::string_view key, const Vec3& v, Check check) {
  bool ok = true;
  for (int i = 0; i < 3; ++i) ok &= check(out, fmt::format("{}[{}]", key, i), v[i]);
  return ok;
}

}  // namespace

bool CheckEachInterval(ValidationIssues& out, std::string_view key, const Vec3& v, Interval range) {
  return CheckEach(out, key, v, [range](ValidationIssues& o, std::string_view k, double x) {
    return CheckInterval(o, k, x, range);
  });
}

bool CheckEachFinite(ValidationIssues& out, std::string_view key, const Vec3& v) {
  return CheckEach(out, key, v, CheckFinite);
}

bool CheckEachNonNegative(ValidationIssues& out, std::string_view key, const Vec3& v) {
  return CheckEach(out, key, v, CheckNonNegative);
}

}  // namespace rotorlab
