#pragma once
// ZYX Euler angles (roll phi, pitch theta, yaw psi): R_WB = Rz(psi) Ry(theta) Rx(phi) (spec §0).

#include <algorithm>
#include <cmath>

#include "rotorlab/core/types.h"

namespace rotorlab {

// Rotation body -> world for euler = (phi, theta, psi).
inline Mat3 RotationZYX(const Vec3& euler) {
  const double cf = std::cos(euler.x()), sf = std::sin(euler.x());
  const double ct = std::cos(euler.y()), st = std::sin(euler.y());
  const double cp = std::cos(euler.z()), sp = std::sin(euler.z());
  Mat3 R;
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
       sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
       -st,     ct * sf,                ct * cf;
  return R;
}

// Third column of R_WB: the thrust direction in W.
inline Vec3 ThrustDirectionW(const Vec3& euler) {
  const double cf = std::cos(euler.x()), sf = std::sin(euler.x());
  const double ct = std::cos(euler.y()), st = std::sin(euler.y());
  const double cp = std::cos(euler.z()), sp = std::sin(euler.z());
  return {cp * st * cf + sp * sf, sp * st * cf - cp * sf, ct * cf};
}

// W(eta) with eta_dot = W(eta) * w_B. Singular at theta = +-pi/2; callers keep |theta| < 1.5 rad.
inline Mat3 EulerRateMatrix(const Vec3& euler) {
  const double cf = std::cos(euler.x()), sf = std::sin(euler.x());
  const double ct = std::cos(euler.y()), tt = std::tan(euler.y());
  Mat3 W;
  W << 1.0, sf * tt, cf * tt,
       0.0, cf, -sf,
       0.0, sf / ct, cf / ct;
  return W;
}

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

// Tilt of z_B from the vertical, acos(cos(phi) cos(theta)).
inline double TiltAngle(const Vec3& euler) {
  return std::acos(std::clamp(std::cos(euler.x()) * std::cos(euler.y()), -1.0, 1.0));
}

}  // namespace rotorlab
