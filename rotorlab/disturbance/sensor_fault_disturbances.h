#pragma once
// D6 sensor faults (spec §13): they change what the sensors report, not the vehicle's motion.
//   GpsOutageDisturbance: no GPS fix for start_s <= t_n < start_s + duration_s
//     (sets ExternalEffects::sensor_faults.gps_outage; several outages OR together).
//   AccelBiasStepDisturbance: from start_s, the accelerometer reads f_B + bias_mps2 (body frame;
//     adds to sensor_faults.accel_bias_B). Both deterministic.

#include <cstdint>
#include <memory>
#include <string_view>

#include "rotorlab/disturbance/disturbance.h"

namespace rotorlab {

class GpsOutageDisturbance final : public Disturbance {
 public:
  explicit GpsOutageDisturbance(const GpsOutageParams& params) : params_(params) {}
  const GpsOutageParams& params() const { return params_; }

 private:
  void DoApply(double t, double dt, const StateVector& x, ExternalEffects& effects) override;
  void DoReset(std::uint64_t /*scenario_seed*/) override {}
  std::string_view DoName() const override { return "gps_outage"; }
  std::unique_ptr<Disturbance> DoClone() const override;

  GpsOutageParams params_;
};

class AccelBiasStepDisturbance final : public Disturbance {
 public:
  explicit AccelBiasStepDisturbance(const AccelBiasStepParams& params) : params_(params) {}
  const AccelBiasStepParams& params() const { return params_; }

 private:
  void DoApply(double t, double dt, const StateVector& x, ExternalEffects& effects) override;
  void DoReset(std::uint64_t /*scenario_seed*/) override {}
  std::string_view DoName() const override { return "accel_bias_step"; }
  std::unique_ptr<Disturbance> DoClone() const override;

  AccelBiasStepParams params_;
};

}  // namespace rotorlab
