#include "rotorlab/experiment/run_scoring.h"

#include <algorithm>

#include "rotorlab/trajectory/trajectory.h"

namespace rotorlab {
namespace {

// A disturbance's onset is its `start_s` key, whatever its kind (docs/extending-disturbance.md);
// a kind without one (D5 mismatch) has none.
std::optional<double> OnsetOf(const DisturbanceConfig& d) {
  const ParamField* f = d.info().schema->Find("start_s");
  if (f == nullptr || f->type != ParamType::kReal) return std::nullopt;
  return f->Ref<double>(d.data());
}

std::optional<DisturbanceChannel> StepChannelOf(const DisturbanceConfig& d) {
  if (d.Holds<PayloadParams>()) return DisturbanceChannel::kZ;
  if (d.Holds<RotorLossParams>()) return DisturbanceChannel::kTheta;
  return std::nullopt;
}

}  // namespace

std::optional<double> DisturbanceOnset(const ScenarioParams& scenario) {
  std::optional<double> onset;
  for (const DisturbanceConfig& d : scenario.disturbances) {
    if (const auto t = OnsetOf(d)) onset = onset ? std::min(*onset, *t) : *t;
  }
  return onset;
}

RunMetricContext MakeRunMetricContext(const ScenarioParams& s) {
  RunMetricContext c;
  if (const HoverParams* p = s.trajectory.As<HoverParams>()) {
    // A hover is a step from the initial condition: its size is the distance flown.
    c.reference_kind = ReferenceKind::kStep;
    if (!s.initial.start_on_path) {
      const double step = (p->position_m - s.initial.position_m).norm();
      if (step > 0.0) c.reference_length_m = step;
    }
  } else {
    c.reference_length_m = MakeTrajectory(s.trajectory)->reference_length_m();
  }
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
