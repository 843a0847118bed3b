#pragma once
// Is a sliding-mode controller's switching gain large enough for the scenario's disturbances?
// (issue 16; docs/model.md §7.1). The reaching term k·Ψ, |Ψ| ≤ 1, dominates a lumped disturbance Δ
// only while k > |Δ| (V = s²/2, V̇ ≤ −ρs² − (k − |Δ|)|s|); below that bound the channel drifts off
// its surface and the tracking error is partly built into the tuning. The bound each disturbance
// implies per channel, summed over the scenario's disturbances:
//   paper_random (D1)   x, y, z: |μ_c| + 3σ; yaw: |μ_ψ| + 3σ_ψ (when either is set)
//   step_force          x, y, z: |F_c| / m; roll, pitch, yaw: |τ_c| / J_c
//   payload (D3)        z: g Δm / (m + Δm)
//   wind (D2)           x, y, z: C_w,c (|v_w,c| + A |n_c|) / m (mean wind plus the gust along the
//                       unit gust direction n, the vehicle's own speed and any turbulence left out)
//   rotor_loss (D4)     the hover values of docs/model.md §13: z g(1/(4η) − 1/4); pitch (rotors 1,
//                       3) or roll (2, 4) l(1 − η) m g / (4η J); yaw (K_d/K_t)(1 − η) m g / (4η
//                       J_ψ)
// (m, J, l, K_t, K_d of the scenario's airframe). Parameter mismatch and sensor faults imply no
// bound here. Only the sliding-mode cascade (smc, smc_sat, fsmc, dlsdf) has a switching gain k per
// channel; the other controllers are never reported. A disturbance observer that compensates d̂
// leaves only |d − d̂| for k to cover; the shortfall says whether one runs.

#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/sim/scenario.h"

namespace rotorlab {

struct GainShortfall {
  std::string channel;    // "x", "y", "z", "roll", "pitch", "yaw"
  std::string gain_key;   // "controller.x.k"
  double gain = 0.0;      // k [m/s² or rad/s²]
  double bound = 0.0;     // the disturbance bound of the channel, same unit
  std::string unit;       // "m/s^2" or "rad/s^2"
  std::string sources;    // "disturbances[0] paper_random: |mu| + 3 sigma = 0.5 + 3 x 0.4"
  bool observer = false;  // a disturbance observer runs for this controller (it compensates d̂)
};

// The channels whose k is below the bound, in channel order; empty for controllers without a
// switching gain or scenarios whose disturbances imply no bound.
std::vector<GainShortfall> SwitchingGainShortfalls(const ScenarioParams& scenario);

// One line for people: "controller.x.k = 0.5 m/s^2 is below the x-channel disturbance bound 1.7
// m/s^2 (disturbances[0] paper_random: ...); ..." (without a file prefix).
std::string FormatShortfall(const GainShortfall& shortfall);

}  // namespace rotorlab
