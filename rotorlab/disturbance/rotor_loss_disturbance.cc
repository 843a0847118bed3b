#include "rotorlab/disturbance/rotor_loss_disturbance.h"

#include "rotorlab/disturbance/event_time.h"

namespace rotorlab {

void RotorLossDisturbance::DoApply(double t, double /*dt*/, const StateVector& /*x*/,
                                   ExternalEffects& effects) {
  // An invalid rotor number is a Validate() error; guard anyway so Apply never writes out of range.
  if (params_.rotor < 1 || params_.rotor > 4) return;
  if (!AtOrAfter(t, params_.start_s)) return;
  effects.rotor_effectiveness[params_.rotor - 1] *= params_.effectiveness;
}

std::unique_ptr<Disturbance> RotorLossDisturbance::DoClone() const {
  return std::make_unique<RotorLossDisturbance>(*this);
}

}  // namespace rotorlab
