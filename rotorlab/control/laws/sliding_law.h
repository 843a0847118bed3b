#pragma once
// The per-channel sliding-mode law shared by SMC, FSMC and DLSDF-SMC (spec §7.1–§7.4), as pure
// functions. A channel is ÿ = f + b u + d; with e = r − y (reference − actual) and ė = ṙ − ẏ:
//   s = ė + λe                                              (eq. 23 form, E12)
//   u = (1/b) [ r̈ − f + λė + ρs + kΨ − d̂ ]                  (from eq. 22, E13)
// so that ṡ = −ρs − kΨ − Δ with Δ = (f − f̂) + (d − d̂). The reaching term Ψ ∈ [−1, 1]:
//   sign         Ψ = sign(s), sign(0) = 0                       (SMC)
//   saturation   Ψ = sat(s/φ_s)                                 (SMC-sat)
//   fuzzy 2-D    Ψ = FLC2(ξ_sn, ξ_o)/0.6                        (FSMC, §7.3)
//   signed dist. Ψ = FLC1(G)/0.6, G = (ξ_sn + α ξ_o)/√(1+α²)    (DLSDF-SMC, §7.4)
// with the normalised distances (§7.2)
//   ξ_sn = clip(g_sn L_sn, ±0.6),  g_sn = 0.6√(1+λ²)/φ_s       (= 0.6 s/φ_s before clipping)
//   ξ_o  = clip(g_o L_o, ±0.6),    g_o = β g_sn, β = β_r/λ.
// Nothing here allocates, has state or dispatches virtually; the reaching law is a switch. The
// gains are passed per call, so a time-varying λ or k (the §11.3 adaptation) needs no change here.

#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"

namespace rotorlab::laws {

inline double SlidingSurface(double e, double e_dot, double lambda) {
  return e_dot + lambda * e;
}

// sign(s) with sign(0) = 0 (discontinuous on purpose: the SMC baseline chatters).
inline double SignReaching(double s) {
  return s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
}

// sat(s/φ_s) = clip(s/φ_s, ±1), φ_s > 0.
double SaturationReaching(double s, double phi_s);

// (ξ_sn, ξ_o): the phase-plane point in the ±0.6 universe of the fuzzy sets.
struct NormalizedDistances {
  double xi_sn = 0.0;
  double xi_o = 0.0;
};
NormalizedDistances NormalizeDistances(double e, double e_dot, const SlidingChannelGains& gains);

// FLC2(ξ_sn, ξ_o)/0.6 ∈ [−1, 1].
double Fuzzy2dReaching(const NormalizedDistances& xi, fuzzy::TNorm t_norm);
// FLC1(G)/0.6 ∈ [−1, 1], G the signed distance of ξ from ξ_sn + α ξ_o = 0.
double SignedDistanceReaching(const NormalizedDistances& xi, double alpha);

// Options of the reaching term that are not per-channel gains.
struct ReachingOptions {
  ReachingLaw law = ReachingLaw::kSignedDistance;
  fuzzy::TNorm t_norm = fuzzy::TNorm::kProduct;
  double alpha = 1.0;
};

// The factors of the fuzzy reaching terms that depend on the gains and options only (three square
// roots and three divisions per channel): a controller computes them when its gains change rather
// than on every tick. Every function below gives the same bits with them as without.
struct ReachingScales {
  double inv_norm = 1.0;    // 1/√(1+λ²)  (phase_plane.h)
  double g_sn = 0.0;        // 0.6√(1+λ²)/φ_s
  double g_o = 0.0;         // (β_r/λ) g_sn
  double alpha_norm = 1.0;  // √(1+α²) of the signed distance
};
ReachingScales CalcReachingScales(const ReachingOptions& options, const SlidingChannelGains& gains);
NormalizedDistances NormalizeDistances(double e, double e_dot, const SlidingChannelGains& gains,
                                       const ReachingScales& scales);

// Ψ for the phase-plane point (e, ė).
double ReachingTerm(const ReachingOptions& options, double e, double e_dot,
                    const SlidingChannelGains& gains);
// `scales` = CalcReachingScales(options, gains).
double ReachingTerm(const ReachingOptions& options, double e, double e_dot,
                    const SlidingChannelGains& gains, const ReachingScales& scales);

// u = (1/b)[r̈ − f + λė + ρs + kΨ − d̂].
inline double SlidingModeLaw(double b, double f, double r_ddot, double e_dot, double s, double psi,
                             double d_hat, const SlidingChannelGains& gains) {
  return (r_ddot - f + gains.lambda * e_dot + gains.rho * s + gains.k * psi - d_hat) / b;
}

// The channel model's known part: ÿ = f + b u + d.
struct ChannelModel {
  double b = 1.0;
  double f = 0.0;
};

// Everything about one channel on one tick (u and the intermediate values, for logging and tests).
struct ChannelResult {
  double u = 0.0;
  double e = 0.0;
  double e_dot = 0.0;
  double s = 0.0;
  double psi = 0.0;  // Ψ
};

// The whole channel: e, ė given (the caller wraps a yaw error), r̈ the reference acceleration.
ChannelResult ComputeSlidingChannel(const ReachingOptions& options,
                                    const SlidingChannelGains& gains, const ChannelModel& model,
                                    double e, double e_dot, double r_ddot, double d_hat);
// `scales` = CalcReachingScales(options, gains).
ChannelResult ComputeSlidingChannel(const ReachingOptions& options,
                                    const SlidingChannelGains& gains, const ReachingScales& scales,
                                    const ChannelModel& model, double e, double e_dot,
                                    double r_ddot, double d_hat);

}  // namespace rotorlab::laws
