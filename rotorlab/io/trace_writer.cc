#include "rotorlab/io/trace_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <optional>
#include <span>

#include "rotorlab/experiment/run_scoring.h"
#include "rotorlab/io/file_writer.h"

namespace rotorlab::io {
namespace {

using C = LogColumn;

constexpr std::array kSampled = {C::kX,    C::kY,     C::kZ,    C::kVx,    C::kVy,    C::kVz,
                                 C::kXRef, C::kYRef,  C::kZRef, C::kVxRef, C::kVyRef, C::kVzRef,
                                 C::kZHat, C::kVzHat, C::kGpsZ, C::kPhi,   C::kTheta, C::kPsi};
constexpr std::array kMeaned = {C::kDx,     C::kDy,      C::kDz,        C::kDPhi,
                                C::kDTheta, C::kDPsi,    C::kDhatX,     C::kDhatY,
                                C::kDhatZ,  C::kDhatPhi, C::kDhatTheta, C::kDhatPsi};
constexpr std::array kEnveloped = {C::kU1,     C::kU2,     C::kU3,     C::kU4,
                                   C::kOmega1, C::kOmega2, C::kOmega3, C::kOmega4};

using Buffer = fmt::memory_buffer;

void Append(Buffer& out, std::string_view text) {
  out.append(text.data(), text.data() + text.size());
}

void AppendValue(Buffer& out, double value) {
  fmt::format_to(std::back_inserter(out), ",{:.6g}", value);
}

struct BinStats {
  double min = 0.0;
  double mean = 0.0;
  double max = 0.0;
};

BinStats Stats(std::span<const double> values) {
  const double nan = std::nan("");
  BinStats s{values[0], 0.0, values[0]};
  double sum = 0.0;
  for (const double v : values) {
    if (!std::isfinite(v)) return {nan, nan, nan};
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
    sum += v;
  }
  s.mean = sum / static_cast<double>(values.size());
  return s;
}

}  // namespace

std::size_t TraceStride(const SimLog& log, const TraceOptions& options) {
  if (log.rows() < 2 || !(options.trace_hz > 0.0)) return 1;
  const std::span<const double> t = log.column(C::kT);
  const double dt = (t.back() - t.front()) / static_cast<double>(log.rows() - 1);
  if (!(dt > 0.0)) return 1;
  const double stride = std::round(1.0 / (dt * options.trace_hz));
  return stride >= 1.0 ? static_cast<std::size_t>(stride) : 1;
}

std::string FormatTraceCsv(const SimLog& log, const TraceOptions& options) {
  Buffer out;
  Append(out, "t");
  for (const C c : kSampled) fmt::format_to(std::back_inserter(out), ",{}", ColumnName(c));
  for (const C c : kMeaned) fmt::format_to(std::back_inserter(out), ",{}_mean", ColumnName(c));
  for (const C c : kEnveloped) {
    const std::string_view name = ColumnName(c);
    fmt::format_to(std::back_inserter(out), ",{0}_min,{0}_mean,{0}_max", name);
  }
  out.push_back('\n');

  const std::size_t stride = TraceStride(log, options);
  const std::size_t rows = log.rows();
  const std::size_t half = stride / 2;
  for (std::size_t r = 0; r < rows; r += stride) {
    // The bin [r - half, r - half + stride), the first one from row 0 and the last one to the end
    // of the log, so that every log row is in exactly one bin.
    const std::size_t begin = r >= half ? r - half : 0;
    const std::size_t end = r + stride >= rows ? rows : r + stride - half;
    fmt::format_to(std::back_inserter(out), "{}", log.at(r, C::kT));
    for (const C c : kSampled) AppendValue(out, log.at(r, c));
    for (const C c : kMeaned) {
      AppendValue(out, Stats(log.column(c).subspan(begin, end - begin)).mean);
    }
    for (const C c : kEnveloped) {
      const BinStats s = Stats(log.column(c).subspan(begin, end - begin));
      AppendValue(out, s.min);
      AppendValue(out, s.mean);
      AppendValue(out, s.max);
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

TraceWindow DefaultTraceWindow(const ScenarioParams& scenario, double log_end_s,
                               const TraceOptions& options) {
  const std::optional<double> onset = DisturbanceOnset(scenario);
  double begin = onset ? *onset - options.window_lead_s : 0.0;
  begin = std::max(0.0, std::min(begin, log_end_s - options.window_s));
  return {begin, begin + options.window_s};
}

std::string FormatTraceWindowCsv(const SimLog& log, const TraceWindow& window) {
  constexpr double kSlack = 1e-9;  // as the metric windows: a bound computed in floating point
  Buffer out;
  Append(out, "t,U1,U2,U3,U4,Omega1,Omega2,Omega3,Omega4\n");
  const std::span<const double> t = log.column(C::kT);
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (t[r] < window.begin_s - kSlack || t[r] > window.end_s + kSlack) continue;
    fmt::format_to(std::back_inserter(out), "{}", t[r]);
    for (const C c : kEnveloped) AppendValue(out, log.at(r, c));
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

void WriteRunTraces(const std::filesystem::path& dir, const ScenarioParams& scenario,
                    const SimLog& log, const TraceOptions& options) {
  const double end_s = log.rows() > 0 ? log.column(C::kT).back() : 0.0;
  WriteFileAtomic(dir / "trace.csv", FormatTraceCsv(log, options));
  WriteFileAtomic(dir / "trace_window.csv",
                  FormatTraceWindowCsv(log, DefaultTraceWindow(scenario, end_s, options)));
}

}  // namespace rotorlab::io
