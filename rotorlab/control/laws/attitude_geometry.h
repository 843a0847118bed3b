#pragma once
// Attitude laws on rotations for the baselines (pid, se3, pd): PX4's quaternion attitude P, the
// SE(3) desired attitude with its analytic rates and the SO(3) attitude error (Lee, Leok &
// McClamroch 2010), and the rigid-body torque for a desired angular acceleration. Body axes, SI
// units. Pure functions: no state, no allocation, no I/O.

#include <Eigen/Geometry>

#include "rotorlab/core/types.h"

namespace rotorlab::laws {

// PX4's attitude P law (AttitudeControl::update): the rate setpoint that turns q into q_d, the
// tilt corrected first. q_red = (shortest rotation of the current thrust axis onto the desired one)
// · q; the remaining yaw from q_red to q_d is scaled by yaw_weight ∈ [0, 1]; with q_e the error
// from q to that target, ω_sp = K ⊙ 2 vec(q_e) (q_e with w ≥ 0), K_z divided by yaw_weight so that
// the small-angle yaw gain stays K_z. Body axes, rad/s. A positive small rotation of q_d about a
// body axis gives a positive rate about it; |ω_sp,i| ≤ 2 K_i (K_z/yaw_weight for z).
Vec3 AttitudeRateSetpoint(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_d,
                          const Vec3& gain, double yaw_weight);

// R_d and its angular velocity and acceleration (in the R_d body frame) for the desired force F(t)
// (any positive scale; needs |F| > 0 and F not horizontal) with derivatives F_dot, F_ddot and the
// heading ψ(t), ψ̇, ψ̈: b_3d = F/|F|, b_1 = (y_c × b_3d)/|y_c × b_3d| with y_c = (−sin ψ, cos ψ, 0),
// b_2 = b_3d × b_1, R_d = [b_1 b_2 b_3d] (its ZYX yaw is ψ exactly); Ω_d = (R_dᵀ Ṙ_d)^∨ and
// Ω̇_d = (R_dᵀ R̈_d)^∨ (skew part) by the chain rule through both normalisations.
struct DesiredAttitude {
  Mat3 R_d = Mat3::Identity();
  Vec3 w_d = Vec3::Zero();      // Ω_d [rad/s]
  Vec3 w_dot_d = Vec3::Zero();  // Ω̇_d [rad/s²]
};
DesiredAttitude DesiredAttitudeFromForce(const Vec3& F, const Vec3& F_dot, const Vec3& F_ddot,
                                         double yaw, double yaw_rate, double yaw_acc);

// e_R = ½ (R_dᵀ R − Rᵀ R_d)^∨: sin(angle) · axis of the rotation R_dᵀ R, so |e_R| ≤ 1 and
// e_R(R, R_d) = −e_R(R_d, R).
Vec3 AttitudeError(const Mat3& R, const Mat3& R_d);

// τ_B = J ⊙ α + ω × (J ω) [N m]: the torque that gives the body the angular acceleration α
// [rad/s²] at body rate ω [rad/s] (Euler's equation, principal inertias J [kg m²], no rotor
// gyroscopic term).
inline Vec3 TorqueForAngularAcceleration(const Vec3& J, const Vec3& w_B, const Vec3& alpha) {
  return J.cwiseProduct(alpha) + w_B.cross(J.cwiseProduct(w_B));
}

}  // namespace rotorlab::laws
