#include "rotorlab/metrics/control_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rotorlab/core/rotation.h"
#include "rotorlab/metrics/signal_ops.h"

namespace rotorlab {
namespace {

constexpr std::array<LogColumn, 4> kInputColumns = {LogColumn::kU1, LogColumn::kU2, LogColumn::kU3,
                                                    LogColumn::kU4};
constexpr std::array<LogColumn, 4> kRotorColumns = {LogColumn::kOmega1, LogColumn::kOmega2,
                                                    LogColumn::kOmega3, LogColumn::kOmega4};

// Time means over the evaluation rows of the moving average and of the squared residual.
struct Ripple {
  double mean = 0.0;
  double mean_square_residual = 0.0;
};

// The evaluation set: rows [h, n-1-h] of the window, where the full centred window fits.
class RippleEvaluator {
 public:
  RippleEvaluator(std::span<const double> t, double window_s) : t_(t) {
    if (t.size() < 2) return;
    const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    if (!(dt > 0.0)) return;
    h_ = HalfWindowSamples(window_s, dt);
    // At least two evaluation rows so that the time means span time.
    valid_ = h_ >= 1 && t.size() >= 2 * h_ + 2;
  }
  bool valid() const { return valid_; }

  Ripple Evaluate(std::span<const double> f) const {
    const std::vector<double> c = CumulativeTrapezoid(t_, f);
    const std::size_t n = t_.size();
    const std::size_t m = n - 2 * h_;
    std::vector<double> mean(m), sq(m);
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t k = j + h_;
      mean[j] = (c[k + h_] - c[k - h_]) / (t_[k + h_] - t_[k - h_]);
      const double r = f[k] - mean[j];
      sq[j] = r * r;
    }
    const auto te = t_.subspan(h_, m);
    return {*TimeAverage(te, mean), *TimeAverage(te, sq)};
  }

 private:
  std::span<const double> t_;
  std::size_t h_ = 0;
  bool valid_ = false;
};

}  // namespace

std::optional<double> ComputeChattering(const SimLog& log, const MetricOptions& options,
                                        TimeWindow window) {
  const auto rows = ResolveWindow(log, window);
  if (!rows) return std::nullopt;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
  const RippleEvaluator eval(t, options.chattering_window_s);
  if (!eval.valid()) return std::nullopt;
  double mean = 0.0, mean_sq = 0.0;
  for (LogColumn c : kRotorColumns) {
    const Ripple r = eval.Evaluate(Slice(log.column(c), *rows));
    mean += 0.25 * r.mean;
    mean_sq += 0.25 * r.mean_square_residual;
  }
  if (!(mean > 0.0)) return std::nullopt;
  return 100.0 * std::sqrt(mean_sq) / mean;
}

std::array<double, 4> DefaultRippleScales(const AirframeConstants& airframe) {
  const double thrust = airframe.mass_kg * airframe.gravity_mps2;
  const double yaw =
      airframe.thrust_coeff > 0.0 ? airframe.drag_coeff / airframe.thrust_coeff * thrust : 0.0;
  return {thrust, thrust, thrust, yaw};
}

PerInput ComputeInputRipple(const SimLog& log, const std::array<double, 4>& scales,
                            const MetricOptions& options, TimeWindow window) {
  PerInput out;
  const auto rows = ResolveWindow(log, window);
  if (!rows) return out;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
  const RippleEvaluator eval(t, options.chattering_window_s);
  if (!eval.valid()) return out;
  for (std::size_t j = 0; j < 4; ++j) {
    if (!(scales[j] > 0.0) || !std::isfinite(scales[j])) continue;
    const Ripple r = eval.Evaluate(Slice(log.column(kInputColumns[j]), *rows));
    out[j] = 100.0 * std::sqrt(r.mean_square_residual) / scales[j];
  }
  return out;
}

PerInput ComputeTotalVariation(const SimLog& log, TimeWindow window) {
  PerInput out;
  const auto rows = ResolveWindow(log, window);
  if (!rows || rows->size() < 2) return out;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
  const double duration = t.back() - t.front();
  if (!(duration > 0.0)) return out;
  for (std::size_t j = 0; j < 4; ++j) {
    const auto u = Slice(log.column(kInputColumns[j]), *rows);
    double sum = 0.0;
    for (std::size_t k = 1; k < u.size(); ++k) sum += std::abs(u[k] - u[k - 1]);
    out[j] = sum / duration;
  }
  return out;
}

std::optional<ControlEnergy> ComputeControlEnergy(const SimLog& log,
                                                  const AirframeConstants& airframe,
                                                  TimeWindow window) {
  if (!airframe.Validate().empty()) return std::nullopt;
  const auto rows = ResolveWindow(log, window);
  if (!rows || rows->size() < 2) return std::nullopt;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
  if (!(t.back() > t.front())) return std::nullopt;
  const double kd = airframe.drag_coeff, kt = airframe.thrust_coeff;
  std::vector<double> power(t.size()), ref_power(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const std::size_t row = rows->first + k;
    double p = 0.0;
    for (LogColumn c : kRotorColumns) {
      const double w = std::abs(log.at(row, c));
      p += w * w * w;
    }
    power[k] = kd * p;
    const Vec3 a(log.at(row, LogColumn::kAxRef), log.at(row, LogColumn::kAyRef),
                 log.at(row, LogColumn::kAzRef) + airframe.gravity_mps2);
    const double t_ref = airframe.mass_kg * a.norm();
    ref_power[k] = 4.0 * kd * std::pow(t_ref / (4.0 * kt), 1.5);
  }
  ControlEnergy out;
  out.energy_J = TrapezoidIntegral(t, power);
  out.reference_energy_J = TrapezoidIntegral(t, ref_power);
  if (out.reference_energy_J > 0.0) {
    out.excess_pct = 100.0 * (out.energy_J - out.reference_energy_J) / out.reference_energy_J;
  }
  return out;
}

std::optional<double> ComputeInputSquareIntegral(const SimLog& log, TimeWindow window) {
  const auto rows = ResolveWindow(log, window);
  if (!rows || rows->size() < 2) return std::nullopt;
  const auto t = Slice(log.column(LogColumn::kT), *rows);
  if (!(t.back() > t.front())) return std::nullopt;
  std::vector<double> input_sq(t.size(), 0.0);
  for (std::size_t k = 0; k < t.size(); ++k) {
    for (LogColumn c : kInputColumns) {
      const double u = log.at(rows->first + k, c);
      input_sq[k] += u * u;
    }
  }
  return TrapezoidIntegral(t, input_sq);
}

std::optional<double> ComputeSaturationFraction(const SimLog& log, TimeWindow window) {
  const auto rows = ResolveWindow(log, window);
  if (!rows) return std::nullopt;
  const auto s = Slice(log.column(LogColumn::kSaturated), *rows);
  double sum = 0.0;
  for (double v : s) sum += v != 0.0 ? 1.0 : 0.0;
  return sum / static_cast<double>(s.size());
}

std::optional<double> ComputeMaxTilt(const SimLog& log, TimeWindow window) {
  const auto rows = ResolveWindow(log, window);
  if (!rows) return std::nullopt;
  double tilt = 0.0;
  for (std::size_t row = rows->first; row <= rows->last; ++row) {
    tilt = std::max(
        tilt, TiltAngle(Vec3(log.at(row, LogColumn::kPhi), log.at(row, LogColumn::kTheta), 0.0)));
  }
  return tilt;
}

}  // namespace rotorlab
