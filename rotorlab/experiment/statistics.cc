#include "rotorlab/experiment/statistics.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

namespace rotorlab {
namespace {

struct MeanSd {
  double mean = 0.0;
  double sd = 0.0;
};

// Two passes: the squared deviations from the mean keep their precision when the values share a
// large offset (e.g. energies in the kJ that differ in the last digits between seeds).
MeanSd MeanAndSd(std::span<const double> values) {
  const double n = static_cast<double>(values.size());
  double sum = 0.0;
  for (const double v : values) sum += v;
  MeanSd out;
  out.mean = sum / n;
  if (values.size() < 2) return out;
  // Identical values (a noise-free scenario over several seeds): the mean is that value and the
  // spread exactly zero, not the rounding residue of sum / n.
  if (std::all_of(values.begin(), values.end(), [&](double v) { return v == values[0]; })) {
    out.mean = values[0];
    return out;
  }
  double ss = 0.0;
  for (const double v : values) ss += (v - out.mean) * (v - out.mean);
  out.sd = std::sqrt(ss / (n - 1.0));
  return out;
}

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// mean ± t_{0.975, n−1} sd/√n; callers leave it undefined for n < 2 (no dof).
Interval Ci95(const MeanSd& m, std::size_t n) {
  const double half = StudentTQuantile(0.975, static_cast<double>(n - 1)) * m.sd /
                      std::sqrt(static_cast<double>(n));
  return {m.mean - half, m.mean + half};
}

void RequireFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(what);
}

}  // namespace

std::optional<SampleStats> Summarize(std::span<const double> values, Better better) {
  if (values.empty()) return std::nullopt;
  for (const double v : values) RequireFinite(v, "Summarize: non-finite value");

  SampleStats s;
  s.n = values.size();
  const MeanSd m = MeanAndSd(values);
  s.mean = m.mean;
  s.sd = m.sd;
  if (s.n >= 2) {
    const Interval ci = Ci95(m, s.n);
    s.ci95_low = ci.low;
    s.ci95_high = ci.high;
  }

  // Sorted worst first, so the median, the extremes and the CVaR tail all read off one copy.
  std::vector<double> sorted(values.begin(), values.end());
  if (better == Better::kLower) {
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
  } else {
    std::sort(sorted.begin(), sorted.end());
  }
  const std::size_t mid = s.n / 2;
  s.median = s.n % 2 == 1 ? sorted[mid] : 0.5 * (sorted[mid - 1] + sorted[mid]);
  s.min = std::min(sorted.front(), sorted.back());
  s.max = std::max(sorted.front(), sorted.back());
  s.worst = sorted.front();

  // ceil(0.1 n) in integers, exact by construction (no reliance on how 0.1 n rounds).
  const std::size_t tail = (s.n + 9) / 10;
  double tail_sum = 0.0;
  for (std::size_t i = 0; i < tail; ++i) tail_sum += sorted[i];
  s.cvar90 = tail_sum / static_cast<double>(tail);
  return s;
}

std::optional<PairedComparison> ComparePaired(std::span<const std::optional<double>> candidate,
                                              std::span<const std::optional<double>> baseline,
                                              Better better) {
  if (candidate.size() != baseline.size()) {
    throw std::invalid_argument("ComparePaired: candidate and baseline sizes differ");
  }
  std::vector<double> diffs;
  diffs.reserve(candidate.size());
  double wins = 0.0;
  for (std::size_t i = 0; i < candidate.size(); ++i) {
    if (!candidate[i] || !baseline[i]) continue;
    const double c = *candidate[i];
    const double b = *baseline[i];
    RequireFinite(c, "ComparePaired: non-finite candidate value");
    RequireFinite(b, "ComparePaired: non-finite baseline value");
    diffs.push_back(c - b);
    if (c == b) {
      wins += 0.5;
    } else if (better == Better::kLower ? c < b : c > b) {
      wins += 1.0;
    }
  }
  if (diffs.empty()) return std::nullopt;

  PairedComparison p;
  p.n = diffs.size();
  const MeanSd m = MeanAndSd(diffs);
  p.mean_diff = m.mean;
  p.sd_diff = m.sd;
  if (p.n >= 2) {
    const Interval ci = Ci95(m, p.n);
    p.ci95_low = ci.low;
    p.ci95_high = ci.high;
  }
  p.win_rate = wins / static_cast<double>(p.n);
  return p;
}

double StudentTQuantile(double p, double dof) {
  // Checked here so that a bad argument is an invalid_argument, like the rest of the module,
  // rather than Boost's domain_error (or an overflow at p = 0 or 1).
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("StudentTQuantile: p must be in (0, 1)");
  if (!(dof >= 1.0) || !std::isfinite(dof)) {
    throw std::invalid_argument("StudentTQuantile: dof must be finite and >= 1");
  }
  const boost::math::students_t dist(dof);
  return boost::math::quantile(dist, p);
}

}  // namespace rotorlab
