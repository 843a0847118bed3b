#include "rotorlab/disturbance/payload_disturbance.h"

#include "rotorlab/disturbance/event_time.h"

namespace rotorlab {

void PayloadDisturbance::DoApply(double t, double /*dt*/, const StateVector& /*x*/,
                                 ExternalEffects& effects) {
  if (!AtOrAfter(t, params_.start_s)) return;
  if (params_.release_s && AtOrAfter(t, *params_.release_s)) return;
  effects.added_mass_kg += params_.added_mass_kg;
}

std::unique_ptr<Disturbance> PayloadDisturbance::DoClone() const {
  return std::make_unique<PayloadDisturbance>(*this);
}

}  // namespace rotorlab
