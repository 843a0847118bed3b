#include "rotorlab/metrics/signal_ops.h"

#include <algorithm>
#include <cmath>

#include "rotorlab/core/rotation.h"

namespace rotorlab {

// The casts below rely on these orders.
static_assert(static_cast<int>(ErrorSignal::kPsi) == static_cast<int>(ErrorChannel::kPsi));
static_assert(static_cast<int>(LogColumn::kDPsi) - static_cast<int>(LogColumn::kDx) == 5);
static_assert(static_cast<int>(LogColumn::kDhatPsi) - static_cast<int>(LogColumn::kDhatX) == 5);

std::optional<RowRange> ResolveWindow(const SimLog& log, TimeWindow window) {
  if (log.rows() == 0 || !(window.begin_s <= window.end_s)) return std::nullopt;
  const auto t = log.column(LogColumn::kT);
  const auto first = std::lower_bound(t.begin(), t.end(), window.begin_s - kTimeTolerance);
  const auto past = std::upper_bound(first, t.end(), window.end_s + kTimeTolerance);
  if (first == past) return std::nullopt;
  return RowRange{static_cast<std::size_t>(first - t.begin()),
                  static_cast<std::size_t>(past - t.begin()) - 1};
}

std::optional<double> SampleInterval(const SimLog& log) {
  if (log.rows() < 2) return std::nullopt;
  const auto t = log.column(LogColumn::kT);
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(dt > 0.0) || !std::isfinite(dt)) return std::nullopt;
  return dt;
}

std::size_t HalfWindowSamples(double window_s, double dt) {
  const double h = std::round(0.5 * window_s / dt);
  return h > 0.0 && std::isfinite(h) ? static_cast<std::size_t>(h) : 0;
}

std::span<const double> Slice(std::span<const double> column, RowRange rows) {
  return column.subspan(rows.first, rows.size());
}

double TrapezoidIntegral(std::span<const double> t, std::span<const double> f) {
  double sum = 0.0;
  for (std::size_t k = 1; k < t.size(); ++k) sum += 0.5 * (f[k - 1] + f[k]) * (t[k] - t[k - 1]);
  return sum;
}

std::optional<double> TimeAverage(std::span<const double> t, std::span<const double> f) {
  if (t.size() < 2) return std::nullopt;
  const double duration = t.back() - t.front();
  if (!(duration > 0.0)) return std::nullopt;
  return TrapezoidIntegral(t, f) / duration;
}

std::vector<double> CumulativeTrapezoid(std::span<const double> t, std::span<const double> f) {
  std::vector<double> c(t.size(), 0.0);
  for (std::size_t k = 1; k < t.size(); ++k) {
    c[k] = c[k - 1] + 0.5 * (f[k - 1] + f[k]) * (t[k] - t[k - 1]);
  }
  return c;
}

std::vector<double> CentredMovingAverage(std::span<const double> t, std::span<const double> f,
                                         std::size_t half_width) {
  const std::size_t n = t.size();
  std::vector<double> out(f.begin(), f.end());
  if (n < 3 || half_width == 0) return out;
  const std::vector<double> c = CumulativeTrapezoid(t, f);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const std::size_t h = std::min({half_width, k, n - 1 - k});
    const double span = t[k + h] - t[k - h];
    if (span > 0.0) out[k] = (c[k + h] - c[k - h]) / span;
  }
  return out;
}

std::optional<double> SettleTime(std::span<const double> t, std::span<const double> s,
                                 double threshold) {
  if (t.empty()) return std::nullopt;
  std::size_t k = s.size();
  while (k > 0 && s[k - 1] <= threshold) --k;
  if (k == 0) return t.front();            // never above the threshold
  if (k == s.size()) return std::nullopt;  // above it at the end
  const std::size_t above = k - 1;         // last sample above; s[k] <= threshold
  const double drop = s[above] - s[k];
  const double frac = drop > 0.0 ? (s[above] - threshold) / drop : 1.0;
  return t[above] + frac * (t[k] - t[above]);
}

LogColumn ActualColumn(ErrorChannel channel) {
  switch (channel) {
    case ErrorChannel::kX:
      return LogColumn::kX;
    case ErrorChannel::kY:
      return LogColumn::kY;
    case ErrorChannel::kZ:
      return LogColumn::kZ;
    case ErrorChannel::kPsi:
      return LogColumn::kPsi;
  }
  return LogColumn::kX;
}

LogColumn ReferenceColumn(ErrorChannel channel) {
  switch (channel) {
    case ErrorChannel::kX:
      return LogColumn::kXRef;
    case ErrorChannel::kY:
      return LogColumn::kYRef;
    case ErrorChannel::kZ:
      return LogColumn::kZRef;
    case ErrorChannel::kPsi:
      return LogColumn::kPsiRef;
  }
  return LogColumn::kXRef;
}

LogColumn DisturbanceColumn(DisturbanceChannel channel) {
  return static_cast<LogColumn>(static_cast<int>(LogColumn::kDx) + static_cast<int>(channel));
}

LogColumn DisturbanceEstimateColumn(DisturbanceChannel channel) {
  return static_cast<LogColumn>(static_cast<int>(LogColumn::kDhatX) + static_cast<int>(channel));
}

double ChannelError(const SimLog& log, std::size_t row, ErrorChannel channel) {
  const double e = log.at(row, ReferenceColumn(channel)) - log.at(row, ActualColumn(channel));
  return channel == ErrorChannel::kPsi ? WrapAngle(e) : e;
}

double PositionErrorNorm(const SimLog& log, std::size_t row) {
  const double ex = ChannelError(log, row, ErrorChannel::kX);
  const double ey = ChannelError(log, row, ErrorChannel::kY);
  const double ez = ChannelError(log, row, ErrorChannel::kZ);
  return std::sqrt(ex * ex + ey * ey + ez * ez);
}

std::vector<double> ErrorSeries(const SimLog& log, ErrorSignal signal, RowRange rows) {
  std::vector<double> out(rows.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    const std::size_t row = rows.first + k;
    out[k] = signal == ErrorSignal::kPositionNorm
                 ? PositionErrorNorm(log, row)
                 : ChannelError(log, row, static_cast<ErrorChannel>(static_cast<int>(signal)));
  }
  return out;
}

}  // namespace rotorlab
