#pragma once
// Diamond (spec §4.3): vertices V0..V3 = (R,0,h), (0,R,h), (-R,0,h), (0,-R,h), one edge per T_e,
// stopping at each vertex. On edge k = floor(t/T_e) mod 4, with tau = t/T_e - floor(t/T_e):
//   p = V_k + (V_{k+1} - V_k) s(tau),   d^n p/dt^n = (V_{k+1} - V_k) s^(n)(tau) / T_e^n
// with the septic smooth-step s(tau) = 35 tau^4 - 84 tau^5 + 70 tau^6 - 20 tau^7. s', s'', s'''
// vanish at tau = 0 and 1, so v, a and jerk are continuous (and zero) at the vertices; snap jumps
// there (s''''(0) = 840, s''''(1) = -840). Peak speed 2.1875 |dV|/T_e at mid-edge (1.24 m/s by
// default). Yaw is 0. The path repeats every 4 T_e; L_ref = R (spec §14 M4).

#include <memory>
#include <string_view>

#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab/trajectory/trajectory_params.h"

namespace rotorlab {

// s(tau) and its first four derivatives with respect to tau.
struct SmoothStep {
  double s, ds, d2s, d3s, d4s;
};
// The septic smooth-step of spec §4.3 for tau in [0, 1] (a polynomial: defined for any tau).
SmoothStep SepticSmoothStep(double tau);

class DiamondTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument if params.Validate() reports a problem.
  explicit DiamondTrajectory(const DiamondParams& params);

  const DiamondParams& params() const { return params_; }
  // V_k for k in 0..3 (k is taken mod 4).
  Vec3 vertex(int k) const;

 private:
  Reference DoSample(double t) const override;
  std::string_view DoName() const override { return "diamond"; }
  double DoReferenceLength() const override { return params_.half_diagonal_m; }
  std::unique_ptr<Trajectory> DoClone() const override;

  DiamondParams params_;
  double inv_te_[5];  // 1 / T_e^n, n = 0..4
};

}  // namespace rotorlab
