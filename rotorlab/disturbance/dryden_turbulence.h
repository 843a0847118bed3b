#pragma once
// Dryden turbulence, MIL-F-8785C low-altitude form (spec §13 D2, optional part).
//
// Scales (h = altitude in ft, clamped to [10, 1000] ft; W20 = wind speed at 20 ft):
//   sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4,
//   L_w = h,            L_u = L_v = h / (0.177 + 0.000823 h)^1.2      (lengths converted to m).
// Shaping filters, T = L / V with V the airspeed [m/s]:
//   u (longitudinal):    H_u(s) = sigma_u sqrt(2 T / pi) / (1 + T s)
//   v, w (lateral, vertical): H(s) = sigma sqrt(T / pi) (1 + sqrt(3) T s) / (1 + T s)^2
// driven by white noise with one-sided spectral density 1 per rad/s, i.e. E[eta(t) eta(t')] =
// pi delta(t - t'); with that normalisation each output has variance exactly sigma^2, and the
// autocorrelations are R_u(tau) = sigma_u^2 exp(-tau/T_u) and
// R_v(tau) = sigma_v^2 (1 - tau/(2 T_v)) exp(-tau/T_v).
//
// Discretisation: the filters are written in states normalised to unit stationary variance, and the
// state is propagated over each step with the exact transition matrix and the exact covariance of
// the integrated white noise over dt (drawn with a 2x2 Cholesky factor). The output is therefore
// exact in distribution at the step boundaries for any dt, not only for dt << T; the noise's
// "spectral density consistent with dt" is built in. T and sigma are re-evaluated on every step
// from the current altitude and airspeed (frozen-coefficient), which keeps each component's
// stationary variance sigma^2 when they change. The state starts from its stationary
// distribution, so there is no build-up transient.
//
// Per step the filter draws exactly five Gaussians (u: 1, v: 2, w: 2) from the caller's Rng, and
// six more on the first step (the stationary initial state), independent of altitude and airspeed.

#include "rotorlab/core/rng.h"
#include "rotorlab/core/types.h"

namespace rotorlab {

class DrydenTurbulence {
 public:
  struct Scales {
    Vec3 sigma_mps = Vec3::Zero();  // (sigma_u, sigma_v, sigma_w)
    Vec3 length_m = Vec3::Zero();   // (L_u, L_v, L_w)
  };

  // The MIL-F-8785C low-altitude scales for `w20_mps` at `altitude_m` (clamped to 10..1000 ft).
  static Scales LowAltitudeScales(double w20_mps, double altitude_m);

  explicit DrydenTurbulence(double w20_mps = 7.7) : w20_mps_(w20_mps) {}

  // Forget the state; the next Step starts from a fresh stationary draw.
  void Reset() { started_ = false; }

  // Returns the turbulence velocity (u, v, w) [m/s] at the current step boundary, then advances the
  // filters by dt with airspeed `airspeed_mps` (> 0) and altitude `altitude_m`.
  Vec3 Step(double dt, double airspeed_mps, double altitude_m, Rng& rng);

 private:
  double w20_mps_;
  bool started_ = false;
  double xi_u_ = 0.0;  // normalised state of the first-order u filter
  Eigen::Vector2d xi_v_ =
      Eigen::Vector2d::Zero();  // normalised states of the second-order v filter
  Eigen::Vector2d xi_w_ = Eigen::Vector2d::Zero();
};

}  // namespace rotorlab
