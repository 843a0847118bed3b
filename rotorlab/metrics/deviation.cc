#include "rotorlab/metrics/deviation.h"

#include <algorithm>

#include "rotorlab/metrics/signal_ops.h"

namespace rotorlab {

std::optional<std::vector<DeviationInterval>> DetectDeviations(const SimLog& log,
                                                               const MetricOptions& options) {
  const auto t = log.column(LogColumn::kT);
  const auto first = static_cast<std::size_t>(
      std::lower_bound(t.begin(), t.end(), options.deviation_guard_s - kTimeTolerance) - t.begin());
  if (first >= t.size()) return std::nullopt;

  const TrackingErrors errors(log);
  std::vector<DeviationInterval> out;
  bool deviated = false;
  bool running = false;    // inside a candidate run
  double run_start = 0.0;  // its first sample's time
  for (std::size_t k = first; k < t.size(); ++k) {
    const double e = errors.PositionNorm(k);
    const bool in_run =
        deviated ? e < options.return_threshold_m : e > options.deviation_threshold_m;
    if (!in_run) {
      running = false;
      continue;
    }
    if (!running) {
      running = true;
      run_start = t[k];
    }
    const double dwell = deviated ? options.return_dwell_s : options.deviation_dwell_s;
    if (t[k] - run_start < dwell - kTimeTolerance) continue;
    if (deviated) {
      out.back().return_s = run_start;
    } else {
      out.push_back({run_start, std::nullopt});
    }
    deviated = !deviated;
    running = false;
  }
  return out;
}

}  // namespace rotorlab
