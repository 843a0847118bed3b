#pragma once
// ZYX Euler angles (roll phi, pitch theta, yaw psi): R_WB = Rz(psi) Ry(theta) Rx(phi) (spec §0).

#include <algorithm>
#include <cmath>

#include "rotorlab/core/types.h"

namespace rotorlab {

// sin and cos of the three angles, for callers that need several of the functions below for one
// attitude (the simulator's step: the plant's derivative, the specific force and the logged
// disturbance share one set). Trigonometry is the largest cost of a physics step; the functions
// below give the same bits from an EulerTrig as from the angles.
// The cosines come first and the sines after them, not in (cos, sin) pairs: with pairs, GCC copies
// each sincos result pair with one 16-byte load of its two 8-byte stores, a store-forwarding
// stall that cost about 5% of a physics step.
struct EulerTrig {
  double cf, ct, cp;  // cos of phi, theta, psi
  double sf, st, sp;  // sin of phi, theta, psi
};

inline EulerTrig CalcEulerTrig(double phi, double theta, double psi) {
  EulerTrig e;
  e.cf = std::cos(phi);
  e.sf = std::sin(phi);
  e.ct = std::cos(theta);
  e.st = std::sin(theta);
  e.cp = std::cos(psi);
  e.sp = std::sin(psi);
  return e;
}

inline EulerTrig CalcEulerTrig(const Vec3& euler) {
  return CalcEulerTrig(euler.x(), euler.y(), euler.z());
}

// Rotation body -> world for euler = (phi, theta, psi).
inline Mat3 RotationZYX(const EulerTrig& e) {
  const double cf = e.cf, sf = e.sf, ct = e.ct, st = e.st, cp = e.cp, sp = e.sp;
  Mat3 R;
  // clang-format off
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
       sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
       -st,     ct * sf,                ct * cf;
  // clang-format on
  return R;
}

inline Mat3 RotationZYX(const Vec3& euler) {
  return RotationZYX(CalcEulerTrig(euler));
}

// Third column of R_WB: the thrust direction in W.
inline Vec3 ThrustDirectionW(const EulerTrig& e) {
  return {e.cp * e.st * e.cf + e.sp * e.sf, e.sp * e.st * e.cf - e.cp * e.sf, e.ct * e.cf};
}

inline Vec3 ThrustDirectionW(const Vec3& euler) {
  return ThrustDirectionW(CalcEulerTrig(euler));
}

// W(eta) with eta_dot = W(eta) * w_B. Singular at theta = +-pi/2; callers keep |theta| < 1.5 rad.
inline Mat3 EulerRateMatrix(const Vec3& euler) {
  const double cf = std::cos(euler.x()), sf = std::sin(euler.x());
  const double ct = std::cos(euler.y()), tt = std::tan(euler.y());
  Mat3 W;
  // clang-format off
  W << 1.0, sf * tt, cf * tt,
       0.0, cf, -sf,
       0.0, sf / ct, cf / ct;
  // clang-format on
  return W;
}

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  // Inside the interval std::remainder returns `a` itself (it is exact, and |a| <= pi rounds the
  // quotient to 0), so the common case skips the library call with the same result.
  if (a > -kPi && a <= kPi) return a;
  a = std::remainder(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// Tilt of z_B from the vertical, acos(cos(phi) cos(theta)).
inline double TiltAngle(const Vec3& euler) {
  return std::acos(std::clamp(std::cos(euler.x()) * std::cos(euler.y()), -1.0, 1.0));
}

}  // namespace rotorlab
