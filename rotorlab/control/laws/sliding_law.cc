#include "rotorlab/control/laws/sliding_law.h"

#include <algorithm>
#include <cmath>

#include "rotorlab/control/laws/phase_plane.h"

namespace rotorlab::laws {

double SaturationReaching(double s, double phi_s) {
  return std::clamp(s / phi_s, -1.0, 1.0);
}

NormalizedDistances NormalizeDistances(double e, double e_dot, const SlidingChannelGains& gains) {
  constexpr double kU = fuzzy::kUniverse;
  const VectorialDistances d = CalcVectorialDistances(e, e_dot, gains.lambda);
  const double g_sn = kU * std::sqrt(1.0 + gains.lambda * gains.lambda) / gains.phi_s;
  const double g_o = (gains.beta_r / gains.lambda) * g_sn;
  return {std::clamp(g_sn * d.l_sn, -kU, kU), std::clamp(g_o * d.l_o, -kU, kU)};
}

double Fuzzy2dReaching(const NormalizedDistances& xi, fuzzy::TNorm t_norm) {
  return fuzzy::EvaluateFlc2(xi.xi_sn, xi.xi_o, t_norm) / fuzzy::kUniverse;
}

double SignedDistanceReaching(const NormalizedDistances& xi, double alpha) {
  return fuzzy::EvaluateFlc1(fuzzy::SignedDistance(xi.xi_sn, xi.xi_o, alpha)) / fuzzy::kUniverse;
}

double ReachingTerm(const ReachingOptions& options, double e, double e_dot,
                    const SlidingChannelGains& gains) {
  switch (options.law) {
    case ReachingLaw::kSign:
      return SignReaching(SlidingSurface(e, e_dot, gains.lambda));
    case ReachingLaw::kSaturation:
      return SaturationReaching(SlidingSurface(e, e_dot, gains.lambda), gains.phi_s);
    case ReachingLaw::kFuzzy2D:
      return Fuzzy2dReaching(NormalizeDistances(e, e_dot, gains), options.t_norm);
    case ReachingLaw::kSignedDistance:
      return SignedDistanceReaching(NormalizeDistances(e, e_dot, gains), options.alpha);
  }
  return 0.0;
}

ChannelResult ComputeSlidingChannel(const ReachingOptions& options,
                                    const SlidingChannelGains& gains, const ChannelModel& model,
                                    double e, double e_dot, double r_ddot, double d_hat) {
  ChannelResult r;
  r.e = e;
  r.e_dot = e_dot;
  r.s = SlidingSurface(e, e_dot, gains.lambda);
  r.psi = ReachingTerm(options, e, e_dot, gains);
  r.u = SlidingModeLaw(model.b, model.f, r_ddot, e_dot, r.s, r.psi, d_hat, gains);
  return r;
}

}  // namespace rotorlab::laws
