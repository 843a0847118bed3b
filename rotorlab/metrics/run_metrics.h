#pragma once
// The flat table of named scalar metrics of one run (spec §14 M1-M8 and the extras; M9 timing is
// the simulator's). MetricTable() is the contract that summary.json and metrics.csv follow: names
// are stable snake_case, listed with their units in docs/metrics.md (a test keeps them in step),
// and ComputeRunMetrics returns exactly one value per table row, in table order. A value is
// nullopt when the metric is undefined for the run (never NaN).

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/metrics/metric_options.h"

namespace rotorlab {

struct MetricInfo {
  std::string_view name;
  std::string_view unit;
  std::string_view description;
};

std::span<const MetricInfo> MetricTable();

struct NamedMetric {
  std::string_view name;  // points into MetricTable()
  std::optional<double> value;
};

// How the run's transient metrics are read (spec §14 M5, M6).
enum class ReferenceKind {
  kTracking,  // tracking variants on ||e_p|| / e_c(0)
  kStep,      // step variants on x, y, z
};

struct RunMetricContext {
  ReferenceKind reference_kind = ReferenceKind::kTracking;
  // L_ref of SSE%: r (helix, circle), R (diamond) or the step size; SSE% undefined without it.
  std::optional<double> reference_length_m;
  // t_d: ISE_pos after it, settling and overshoot before it, the DO delay from it.
  std::optional<double> disturbance_onset_s;
  // The channel the DO delay is measured on (undefined when unset or without an onset).
  std::optional<DisturbanceChannel> observer_delay_channel;
  // The true airframe, for M3 and the input-ripple scales (undefined without it).
  std::optional<AirframeConstants> airframe;
  // Spec §14 M5: settling is a noise-free measurement. False for a run with sensor noise, where a
  // 5-cm floor within 3x the estimator's error would only say the noise happened to stay small:
  // settling_time_s is then undefined ("never settles").
  bool settling_measurable = true;
  // Start of the tracking phase [tracking_start_s, T] of the *_tracking metrics; unset: the whole
  // log (docs/metrics.md "Tracking phase").
  std::optional<double> tracking_start_s;
};

// Throws std::invalid_argument when options.Validate() reports a problem.
std::vector<NamedMetric> ComputeRunMetrics(const SimLog& log, const RunMetricContext& context,
                                           const MetricOptions& options = {});

// The value of `name` in `metrics`; nullopt when it is absent or undefined.
std::optional<double> FindMetric(std::span<const NamedMetric> metrics, std::string_view name);

}  // namespace rotorlab
