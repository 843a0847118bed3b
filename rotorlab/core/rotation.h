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

// Largest |d| for which SmallAngleSinCos is accurate to the last bit or so (the first omitted
// Taylor terms, d^11/11! and d^10/10!, are below 2^-60 relative to the result).
inline constexpr double kSmallAngleMaxRad = 0.0625;

// sin d and cos d for |d| <= kSmallAngleMaxRad from their Taylor series (Horner form), about a
// tenth of the library calls' cost.
inline void SmallAngleSinCos(double d, double& sin_d, double& cos_d) {
  const double d2 = d * d;
  sin_d = d + d * d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040 + d2 * (1.0 / 362880))));
  cos_d = 1.0 + d2 * (-0.5 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320))));
}

// The trigonometry of the angles euler + delta, from that of `euler` (`trig`) by the angle-addition
// formulas when every |delta| is small: RK4's later stages sit within a fraction of a step of its
// first, so this replaces nine library sin/cos pairs per step. Within about 2e-16 (absolute) of
// CalcEulerTrig(euler + delta); larger increments (rates above ~60 rad/s at 1 ms) use the library.
inline EulerTrig EulerTrigAfter(const Vec3& euler, const EulerTrig& trig, const Vec3& delta) {
  if (!(std::abs(delta.x()) <= kSmallAngleMaxRad && std::abs(delta.y()) <= kSmallAngleMaxRad &&
        std::abs(delta.z()) <= kSmallAngleMaxRad)) {
    return CalcEulerTrig(euler + delta);
  }
  double sx, cx, sy, cy, sz, cz;
  SmallAngleSinCos(delta.x(), sx, cx);
  SmallAngleSinCos(delta.y(), sy, cy);
  SmallAngleSinCos(delta.z(), sz, cz);
  EulerTrig e;
  e.cf = trig.cf * cx - trig.sf * sx;
  e.sf = trig.sf * cx + trig.cf * sx;
  e.ct = trig.ct * cy - trig.st * sy;
  e.st = trig.st * cy + trig.ct * sy;
  e.cp = trig.cp * cz - trig.sp * sz;
  e.sp = trig.sp * cz + trig.cp * sz;
  return e;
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
