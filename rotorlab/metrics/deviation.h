#pragma once
// M8 deviation detection (spec §14, "deviates at the 66th second"): on ||e_p|| = ||p_d - p|| of
// the true state, evaluated on the rows with t >= deviation_guard_s.
//   * A deviation starts at the first sample of a run in which ||e_p|| > deviation_threshold_m on
//     every sample for at least deviation_dwell_s (run duration = last t - first t); the start of
//     the run is reported (clipped to the guard when the run began before it).
//   * Its return is the first sample of a later run with ||e_p|| < return_threshold_m for at least
//     return_dwell_s.
//   * Detection then resumes; a run cut off by the end of the log counts for neither.
// Between the thresholds (hysteresis) the state is kept. Times are the log's sample times.

#include <optional>
#include <vector>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/metrics/metric_options.h"

namespace rotorlab {

struct DeviationInterval {
  double start_s = 0.0;
  std::optional<double> return_s;  // nullopt: no return before the end of the log
};

// The deviation intervals in time order; nullopt (undefined) when no row lies at or after the
// guard time. An empty list means no deviation.
std::optional<std::vector<DeviationInterval>> DetectDeviations(const SimLog& log,
                                                               const MetricOptions& options);

// "Remains deviated": the last interval has no return.
inline bool RemainsDeviated(const std::vector<DeviationInterval>& intervals) {
  return !intervals.empty() && !intervals.back().return_s;
}

}  // namespace rotorlab
