#include "rotorlab/disturbance/step_force_disturbance.h"

#include "rotorlab/disturbance/event_time.h"

namespace rotorlab {

void StepForceDisturbance::DoApply(double t, double /*dt*/, const StateVector& /*x*/,
                                   ExternalEffects& effects) {
  if (!AtOrAfter(t, params_.start_s)) return;
  if (params_.end_s && AtOrAfter(t, *params_.end_s)) return;
  effects.force_W += params_.force_N;
  effects.torque_B += params_.torque_Nm;
}

std::unique_ptr<Disturbance> StepForceDisturbance::DoClone() const {
  return std::make_unique<StepForceDisturbance>(*this);
}

}  // namespace rotorlab
