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
  return SettleTimeOf(
      t.first(std::min(t.size(), s.size())), [s](std::size_t k) { return s[k]; }, threshold);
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

TrackingErrors::TrackingErrors(const SimLog& log) {
  constexpr ErrorChannel kChannels[] = {ErrorChannel::kX, ErrorChannel::kY, ErrorChannel::kZ,
                                        ErrorChannel::kPsi};
  for (const ErrorChannel c : kChannels) {
    actual_[static_cast<int>(c)] = log.column(ActualColumn(c)).data();
    reference_[static_cast<int>(c)] = log.column(ReferenceColumn(c)).data();
  }
}

double ChannelError(const SimLog& log, std::size_t row, ErrorChannel channel) {
  return TrackingErrors(log).Channel(row, channel);
}

double PositionErrorNorm(const SimLog& log, std::size_t row) {
  return TrackingErrors(log).PositionNorm(row);
}

std::vector<double> ErrorSeries(const SimLog& log, ErrorSignal signal, RowRange rows) {
  const TrackingErrors errors(log);
  std::vector<double> out(rows.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = errors.Signal(rows.first + k, signal);
  return out;
}

}  // namespace rotorlab
