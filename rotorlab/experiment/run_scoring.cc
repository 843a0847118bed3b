#include "rotorlab/experiment/run_scoring.h"

#include <algorithm>
#include <variant>

#include "rotorlab/core/overloaded.h"

namespace rotorlab {
namespace {

std::optional<double> OnsetOf(const DisturbanceParams& d) {
  return std::visit(
      [](const auto& p) -> std::optional<double> {
        if constexpr (requires { p.start_s; }) {
          return p.start_s;
        } else {
          return std::nullopt;
        }
      },
      d);
}

std::optional<DisturbanceChannel> StepChannelOf(const DisturbanceParams& d) {
  if (std::holds_alternative<PayloadParams>(d)) return DisturbanceChannel::kZ;
  if (std::holds_alternative<RotorLossParams>(d)) return DisturbanceChannel::kTheta;
  return std::nullopt;
}

}  // namespace

std::optional<double> DisturbanceOnset(const ScenarioParams& scenario) {
  std::optional<double> onset;
  for (const DisturbanceParams& d : scenario.disturbances) {
    if (const auto t = OnsetOf(d)) onset = onset ? std::min(*onset, *t) : *t;
  }
  return onset;
}

RunMetricContext MakeRunMetricContext(const ScenarioParams& s) {
  RunMetricContext c;
  std::visit(Overloaded{
                 [&](const HelixParams& p) { c.reference_length_m = p.radius_m; },
                 [&](const CircleParams& p) { c.reference_length_m = p.radius_m; },
                 [&](const DiamondParams& p) { c.reference_length_m = p.half_diagonal_m; },
                 [&](const LemniscateParams& p) { c.reference_length_m = p.amplitude_m; },
                 [&](const HoverParams& p) {
                   c.reference_kind = ReferenceKind::kStep;
                   if (!s.initial.start_on_path) {
                     const double step = (p.position_m - s.initial.position_m).norm();
                     if (step > 0.0) c.reference_length_m = step;
                   }
                 },
             },
             s.trajectory);
  c.disturbance_onset_s = DisturbanceOnset(s);
  // The DO delay is defined for a single step disturbance only.
  if (s.disturbances.size() == 1) c.observer_delay_channel = StepChannelOf(s.disturbances[0]);
  c.settling_measurable = s.sensors.noise_free;
  c.tracking_start_s = s.metrics.tracking_start_s;
  c.airframe = AirframeConstants{s.airframe.mass_kg, s.airframe.gravity_mps2,
                                 s.airframe.thrust_coeff, s.airframe.drag_coeff};
  return c;
}

std::vector<NamedMetric> ScoreRun(const ScenarioParams& scenario, const SimLog& log,
                                  const MetricOptions& options) {
  return ComputeRunMetrics(log, MakeRunMetricContext(scenario), options);
}

}  // namespace rotorlab
