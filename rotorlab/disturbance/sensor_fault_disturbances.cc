#include "rotorlab/disturbance/sensor_fault_disturbances.h"

#include "rotorlab/disturbance/event_time.h"

namespace rotorlab {

void GpsOutageDisturbance::DoApply(double t, double /*dt*/, const StateVector& /*x*/,
                                   ExternalEffects& effects) {
  if (InWindow(t, params_.start_s, params_.start_s + params_.duration_s)) {
    effects.sensor_faults.gps_outage = true;
  }
}

std::unique_ptr<Disturbance> GpsOutageDisturbance::DoClone() const {
  return std::make_unique<GpsOutageDisturbance>(*this);
}

void AccelBiasStepDisturbance::DoApply(double t, double /*dt*/, const StateVector& /*x*/,
                                       ExternalEffects& effects) {
  if (AtOrAfter(t, params_.start_s)) effects.sensor_faults.accel_bias_B += params_.bias_mps2;
}

std::unique_ptr<Disturbance> AccelBiasStepDisturbance::DoClone() const {
  return std::make_unique<AccelBiasStepDisturbance>(*this);
}

}  // namespace rotorlab
