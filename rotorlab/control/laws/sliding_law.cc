#include "rotorlab/control/laws/sliding_law.h"

#include <algorithm>
#include <cmath>

namespace rotorlab::laws {

double SaturationReaching(double s, double phi_s) {
  return std::clamp(s / phi_s, -1.0, 1.0);
}

ReachingScales CalcReachingScales(const ReachingOptions& options,
                                  const SlidingChannelGains& gains) {
  constexpr double kU = fuzzy::kUniverse;
  ReachingScales out;
  // The expressions of CalcVectorialDistances, NormalizeDistances and fuzzy::SignedDistance.
  out.inv_norm = 1.0 / std::sqrt(1.0 + gains.lambda * gains.lambda);
  out.g_sn = kU * std::sqrt(1.0 + gains.lambda * gains.lambda) / gains.phi_s;
  out.g_o = (gains.beta_r / gains.lambda) * out.g_sn;
  out.alpha_norm = std::sqrt(1.0 + options.alpha * options.alpha);
  return out;
}

NormalizedDistances NormalizeDistances(double e, double e_dot, const SlidingChannelGains& gains,
                                       const ReachingScales& scales) {
  constexpr double kU = fuzzy::kUniverse;
  // CalcVectorialDistances with its 1/√(1+λ²) precomputed.
  const double l_sn = (e_dot + gains.lambda * e) * scales.inv_norm;
  const double l_o = (e - gains.lambda * e_dot) * scales.inv_norm;
  return {std::clamp(scales.g_sn * l_sn, -kU, kU), std::clamp(scales.g_o * l_o, -kU, kU)};
}

NormalizedDistances NormalizeDistances(double e, double e_dot, const SlidingChannelGains& gains) {
  return NormalizeDistances(e, e_dot, gains, CalcReachingScales(ReachingOptions{}, gains));
}

double Fuzzy2dReaching(const NormalizedDistances& xi, fuzzy::TNorm t_norm) {
  return fuzzy::EvaluateFlc2(xi.xi_sn, xi.xi_o, t_norm) / fuzzy::kUniverse;
}

double SignedDistanceReaching(const NormalizedDistances& xi, double alpha) {
  return fuzzy::EvaluateFlc1(fuzzy::SignedDistance(xi.xi_sn, xi.xi_o, alpha)) / fuzzy::kUniverse;
}

double ReachingTerm(const ReachingOptions& options, double e, double e_dot,
                    const SlidingChannelGains& gains, const ReachingScales& scales) {
  switch (options.law) {
    case ReachingLaw::kSign:
      return SignReaching(SlidingSurface(e, e_dot, gains.lambda));
    case ReachingLaw::kSaturation:
      return SaturationReaching(SlidingSurface(e, e_dot, gains.lambda), gains.phi_s);
    case ReachingLaw::kFuzzy2D:
      return Fuzzy2dReaching(NormalizeDistances(e, e_dot, gains, scales), options.t_norm);
    case ReachingLaw::kSignedDistance: {
      // SignedDistanceReaching with fuzzy::SignedDistance's √(1+α²) precomputed.
      const NormalizedDistances xi = NormalizeDistances(e, e_dot, gains, scales);
      const double g = (xi.xi_sn + options.alpha * xi.xi_o) / scales.alpha_norm;
      return fuzzy::EvaluateFlc1(g) / fuzzy::kUniverse;
    }
  }
  return 0.0;
}

double ReachingTerm(const ReachingOptions& options, double e, double e_dot,
                    const SlidingChannelGains& gains) {
  return ReachingTerm(options, e, e_dot, gains, CalcReachingScales(options, gains));
}

ChannelResult ComputeSlidingChannel(const ReachingOptions& options,
                                    const SlidingChannelGains& gains, const ReachingScales& scales,
                                    const ChannelModel& model, double e, double e_dot,
                                    double r_ddot, double d_hat) {
  ChannelResult r;
  r.e = e;
  r.e_dot = e_dot;
  r.s = SlidingSurface(e, e_dot, gains.lambda);
  r.psi = ReachingTerm(options, e, e_dot, gains, scales);
  r.u = SlidingModeLaw(model.b, model.f, r_ddot, e_dot, r.s, r.psi, d_hat, gains);
  return r;
}

ChannelResult ComputeSlidingChannel(const ReachingOptions& options,
                                    const SlidingChannelGains& gains, const ChannelModel& model,
                                    double e, double e_dot, double r_ddot, double d_hat) {
  return ComputeSlidingChannel(options, gains, CalcReachingScales(options, gains), model, e, e_dot,
                               r_ddot, d_hat);
}

}  // namespace rotorlab::laws
