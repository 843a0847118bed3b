#pragma once
// Disturbance models (spec §13). Each source adds its effect over one physics step to an
// ExternalEffects; random sources draw from their own stream, derived from the scenario seed and
// the source's position in the scenario, so the same scenario and seed give the same realisation
// whatever the controller. Adding a source: docs/extending-disturbance.md.

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "rotorlab/core/external_effects.h"
#include "rotorlab/core/rng.h"
#include "rotorlab/core/state.h"
#include "rotorlab/disturbance/disturbance_params.h"
#include "rotorlab/disturbance/disturbance_registry.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {

class Disturbance {
 public:
  virtual ~Disturbance() = default;

  // Adds this source's effect over [t, t + dt) to `effects`. `x` is the true state at t. No heap
  // allocation, no I/O.
  void Apply(double t, double dt, const StateVector& x, ExternalEffects& effects) {
    DoApply(t, dt, x, effects);
  }
  // Back to t = 0 with the stream reseeded from DeriveStreamSeed(scenario_seed, stream name).
  void Reset(std::uint64_t scenario_seed) { DoReset(scenario_seed); }
  std::string_view name() const { return DoName(); }
  std::unique_ptr<Disturbance> Clone() const { return DoClone(); }

 private:
  virtual void DoApply(double t, double dt, const StateVector& x, ExternalEffects& effects) = 0;
  virtual void DoReset(std::uint64_t scenario_seed) = 0;
  virtual std::string_view DoName() const = 0;
  virtual std::unique_ptr<Disturbance> DoClone() const = 0;
};

// Builds the time-varying source for `config` with its kind's factory; `plant` is the true airframe
// (mass and inertia turn D1's accelerations into forces and torques); `index` is the source's
// position in the scenario and names its random stream ("disturbance/<index>/<kind>"). Returns
// nullptr for a kind that is not time-varying (D5 parameter_mismatch: see ApplyParameterMismatch).
std::unique_ptr<Disturbance> MakeDisturbance(const DisturbanceConfig& config,
                                             const QuadrotorParams& plant, int index);

// The controller's model of the airframe under every D5 entry of `list` (the others are ignored).
QuadrotorParams ApplyParameterMismatch(const std::vector<DisturbanceConfig>& list,
                                       const QuadrotorParams& nominal, std::uint64_t scenario_seed);

}  // namespace rotorlab
