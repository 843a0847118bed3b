#pragma once
// Fixed-size quantities shared by every module. SI units throughout; the frame is part of the name
// (W = world, z up; B = body, z along thrust). See docs/conventions.md.

#include <Eigen/Core>
#include <numbers>

namespace rotorlab {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
// One row per rotor, (x, y, z) in the body frame: rotor positions (QuadrotorParams).
using Mat43 = Eigen::Matrix<double, 4, 3>;

inline constexpr double kPi = std::numbers::pi;

// What a trajectory asks of the vehicle at one instant: position and its derivatives up to snap,
// yaw and its first two derivatives (spec §4).
struct Reference {
  Vec3 p_W = Vec3::Zero();  // m
  Vec3 v_W = Vec3::Zero();  // m/s
  Vec3 a_W = Vec3::Zero();  // m/s^2
  Vec3 j_W = Vec3::Zero();  // m/s^3
  Vec3 s_W = Vec3::Zero();  // m/s^4
  double yaw = 0.0;         // rad
  double yaw_rate = 0.0;    // rad/s
  double yaw_acc = 0.0;     // rad/s^2
};

// The one command every controller returns, so all are compared through the same mixer:
// collective thrust U1 along z_B and the body torque (l*U2, l*U3, U4).
struct Command {
  double thrust_N = 0.0;
  Vec3 tau_B = Vec3::Zero();  // N*m
};

// Lumped disturbance per control channel, in the channel's own units: m/s^2 for x, y, z (world
// frame) and rad/s^2 for phi, theta, psi. This is what an observer estimates and what is logged as
// d_*.
struct ChannelDisturbance {
  Vec3 translational = Vec3::Zero();  // m/s^2, world frame
  Vec3 rotational = Vec3::Zero();     // rad/s^2, body axes (= Euler axes near hover)
};

}  // namespace rotorlab
