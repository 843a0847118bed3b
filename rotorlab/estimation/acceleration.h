#pragma once
// World-frame accelerations the estimator and the observers are fed with (spec §9, §10). World z is
// up and gravity is −g e3 (spec §0); R = R(η̂) is the ZYX rotation body → world of the estimated
// attitude; f̃_B is the accelerometer's specific force (reads (0, 0, g) in hover, T-M9).
//
//   WorldAccelerationFromImu   a_W = R(η̂) f̃_B − g e3                     PE input (accelerometer)
//   AppliedAccelerationW       u_W = (Û1/m) R(η̂) e3 − g e3              ESO u^mod, x/y/z (§10.1)
//   ModelBasedAcceleration     a_W = (Û1/m) R(η̂) e3 − g e3 + d̂         PE input (Fig. 10 model)
//
// Û1 is the applied collective thrust from the controller-side motor model [N], m the controller's
// mass model [kg], d̂ the translational disturbance estimate [m/s², world frame].

#include "rotorlab/core/rotation.h"
#include "rotorlab/core/types.h"

namespace rotorlab {

inline Vec3 WorldAccelerationFromImu(const Vec3& euler_hat, const Vec3& f_B, double g) {
  Vec3 a_W = RotationZYX(euler_hat) * f_B;
  a_W.z() -= g;
  return a_W;
}

inline Vec3 AppliedAccelerationW(double thrust_hat_N, double mass_kg, const Vec3& euler_hat,
                                 double g) {
  Vec3 a_W = (thrust_hat_N / mass_kg) * ThrustDirectionW(euler_hat);
  a_W.z() -= g;
  return a_W;
}

inline Vec3 ModelBasedAcceleration(double thrust_hat_N, double mass_kg, const Vec3& euler_hat,
                                   double g, const Vec3& dhat_W) {
  return AppliedAccelerationW(thrust_hat_N, mass_kg, euler_hat, g) + dhat_W;
}

}  // namespace rotorlab
