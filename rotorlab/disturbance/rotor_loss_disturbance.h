#pragma once
// D4 rotor effectiveness loss (spec §13, §2.2): from start_s, rotor `rotor` (1..4) delivers
// eta = effectiveness of its thrust and drag torque. Multiplies
// ExternalEffects::rotor_effectiveness, so two losses on one rotor compound. Deterministic.

#include <cstdint>
#include <memory>
#include <string_view>

#include "rotorlab/disturbance/disturbance.h"

namespace rotorlab {

class RotorLossDisturbance final : public Disturbance {
 public:
  explicit RotorLossDisturbance(const RotorLossParams& params) : params_(params) {}
  const RotorLossParams& params() const { return params_; }

 private:
  void DoApply(double t, double dt, const StateVector& x, ExternalEffects& effects) override;
  void DoReset(std::uint64_t /*scenario_seed*/) override {}
  std::string_view DoName() const override { return "rotor_loss"; }
  std::unique_ptr<Disturbance> DoClone() const override;

  RotorLossParams params_;
};

}  // namespace rotorlab
