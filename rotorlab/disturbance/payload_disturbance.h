#pragma once
// D3 payload (spec §13): m_true = m + added_mass_kg on every step with start_s <= t_n < release_s
// (release_s empty: kept to the end). Adds to ExternalEffects::added_mass_kg; the plant uses the
// total mass for inertia and weight, the controllers keep the nominal m. Deterministic.

#include <cstdint>
#include <memory>
#include <string_view>

#include "rotorlab/disturbance/disturbance.h"

namespace rotorlab {

class PayloadDisturbance final : public Disturbance {
 public:
  explicit PayloadDisturbance(const PayloadParams& params) : params_(params) {}
  const PayloadParams& params() const { return params_; }

 private:
  void DoApply(double t, double dt, const StateVector& x, ExternalEffects& effects) override;
  void DoReset(std::uint64_t /*scenario_seed*/) override {}
  std::string_view DoName() const override { return "payload"; }
  std::unique_ptr<Disturbance> DoClone() const override;

  PayloadParams params_;
};

}  // namespace rotorlab
