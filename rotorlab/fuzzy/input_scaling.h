#pragma once
// Scaling gains that map a channel's vectorial distances onto the +-0.6 universe (spec §7.2):
//   xi_sn = clip(g_sn L_sn, +-0.6),  g_sn = 0.6 sqrt(1 + lambda^2)/phi_s   (so xi_sn = 0.6 s/phi_s)
//   xi_o  = clip(g_o  L_o,  +-0.6),  g_o  = beta g_sn,  beta = beta_r/lambda
// lambda [1/s] is the surface slope, phi_s the boundary-layer width in units of s, beta_r the
// dimensionless weight of L_o. Once per controller configuration, never per step.

namespace rotorlab::fuzzy {

struct ScalingGains {
  double g_sn;
  double g_o;
};

// Throws std::invalid_argument unless lambda > 0, phi_s > 0, beta_r >= 0, all finite.
ScalingGains CalcScalingGains(double lambda, double phi_s, double beta_r);

}  // namespace rotorlab::fuzzy
