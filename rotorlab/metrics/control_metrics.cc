#include "rotorlab/metrics/control_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "rotorlab/core/rotation.h"
#include "rotorlab/metrics/signal_ops.h"

namespace rotorlab {
namespace {

// ComputeMaxTilt skips acos for a row whose cosine exceeds that of the current maximum by more than
// this: acos falls at least as fast as its argument rises (|acos'| >= 1) and its result is within
// an ulp (< 4.5e-16 below pi), so such a row's computed tilt is strictly below the maximum.
constexpr double kTiltCosineSlack = 1e-14;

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

  // The moving average is (C[k+h] - C[k-h]) / (t[k+h] - t[k-h]) with C = CumulativeTrapezoid(t, f);
  // the two C values come from two running sums of the same recurrence, so no array is needed and
  // the bits are those of the array.
  Ripple Evaluate(std::span<const double> f) const {
    const std::size_t n = t_.size();
    const std::size_t m = n - 2 * h_;
    double c_lead = 0.0;  // C[2h]
    for (std::size_t i = 1; i <= 2 * h_; ++i) {
      c_lead = c_lead + 0.5 * (f[i - 1] + f[i]) * (t_[i] - t_[i - 1]);
    }
    double c_trail = 0.0;  // C[0]
    TrapezoidSum mean, sq;
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t k = j + h_;
      if (j > 0) {
        const std::size_t lead = k + h_, trail = k - h_;
        c_lead = c_lead + 0.5 * (f[lead - 1] + f[lead]) * (t_[lead] - t_[lead - 1]);
        c_trail = c_trail + 0.5 * (f[trail - 1] + f[trail]) * (t_[trail] - t_[trail - 1]);
      }
      const double mean_k = (c_lead - c_trail) / (t_[k + h_] - t_[k - h_]);
      const double r = f[k] - mean_k;
      mean.Add(t_[k], mean_k);
      sq.Add(t_[k], r * r);
    }
    return {*mean.TimeAverage(), *sq.TimeAverage()};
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
  const std::span<const double> omega[4] = {
      log.column(kRotorColumns[0]), log.column(kRotorColumns[1]), log.column(kRotorColumns[2]),
      log.column(kRotorColumns[3])};
  const auto ax = log.column(LogColumn::kAxRef), ay = log.column(LogColumn::kAyRef),
             az = log.column(LogColumn::kAzRef);
  TrapezoidSum power, ref_power;
  // pow() is most of the cost, and T_ref repeats from row to row (hover, or the constant |a_ref| of
  // a helix or circle up to rounding): reuse the last value when its argument is the same.
  double last_base = std::numeric_limits<double>::quiet_NaN(), last_pow = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const std::size_t row = rows->first + k;
    double p = 0.0;
    for (const auto& column : omega) {
      const double w = std::abs(column[row]);
      p += w * w * w;
    }
    power.Add(t[k], kd * p);
    const Vec3 a(ax[row], ay[row], az[row] + airframe.gravity_mps2);
    const double t_ref = airframe.mass_kg * a.norm();
    const double base = t_ref / (4.0 * kt);
    if (!(base == last_base)) {
      last_base = base;
      last_pow = std::pow(base, 1.5);
    }
    ref_power.Add(t[k], 4.0 * kd * last_pow);
  }
  ControlEnergy out;
  out.energy_J = power.integral();
  out.reference_energy_J = ref_power.integral();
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
  TrapezoidSum input_sq;
  for (std::size_t k = 0; k < t.size(); ++k) {
    double sum = 0.0;
    for (LogColumn c : kInputColumns) {
      const double u = log.at(rows->first + k, c);
      sum += u * u;
    }
    input_sq.Add(t[k], sum);
  }
  return input_sq.integral();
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
  const auto phi = log.column(LogColumn::kPhi), theta = log.column(LogColumn::kTheta);
  // TiltAngle = acos(clip(cos phi cos theta)) per row, acos only where it can raise the maximum.
  double tilt = 0.0;
  double cos_at_max = 1.0;
  for (std::size_t row = rows->first; row <= rows->last; ++row) {
    const double c = std::clamp(std::cos(phi[row]) * std::cos(theta[row]), -1.0, 1.0);
    if (!(c <= cos_at_max + kTiltCosineSlack)) continue;
    const double v = std::acos(c);
    if (v > tilt) {
      tilt = v;
      cos_at_max = c;
    }
  }
  return tilt;
}

}  // namespace rotorlab
