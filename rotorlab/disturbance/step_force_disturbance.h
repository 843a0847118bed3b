#pragma once
// Deterministic force/torque step (spec §14 M7: observer step responses): over [start_s, end_s)
// (end_s empty: to the end of the run) adds force_N to the world-frame force and torque_Nm to the
// body-frame torque. No randomness; Reset only rewinds time.

#include <cstdint>
#include <memory>
#include <string_view>

#include "rotorlab/disturbance/disturbance.h"

namespace rotorlab {

class StepForceDisturbance final : public Disturbance {
 public:
  explicit StepForceDisturbance(const StepForceParams& params) : params_(params) {}
  const StepForceParams& params() const { return params_; }

 private:
  void DoApply(double t, double dt, const StateVector& x, ExternalEffects& effects) override;
  void DoReset(std::uint64_t /*scenario_seed*/) override {}
  std::string_view DoName() const override { return "step_force"; }
  std::unique_ptr<Disturbance> DoClone() const override;

  StepForceParams params_;
};

}  // namespace rotorlab
