#pragma once
// Outer-loop mapping from the virtual accelerations u = (u_x, u_y, u_z) [m/s², world frame] to the
// attitude setpoint and the collective thrust (spec §6), which keeps |φ_d|, |θ_d| ≤ 30° and removes
// the 1/(cφ cθ) and tan θ singularities of the exact inverse:
//   w   = max(u_z + g, w_min),                 w_min = min_vertical_accel_g · g
//   a_f =  u_x cψ + u_y sψ,   a_l = −u_x sψ + u_y cψ      (heading frame, ψ = measured yaw)
//   θ_d = θ_max tanh( a_f/(θ_max w) ),   φ_d = φ_max tanh( −a_l/(φ_max w) ),   φ_max = θ_max
//   U1  = m w / max(cφ̂ cθ̂, c_min)                    (at the inner rate, measured φ̂, θ̂)
// Small signals: θ_d = a_f/w + O(x³), φ_d = −a_l/w + O(x³): the linear small-angle inverse. Hover
// (u = 0) gives (U1, φ_d, θ_d) = (m g, 0, 0) exactly; the c_min floor bounds U1 ≤ m w/c_min always.
//
// Exact-inverse alternative (§6, [U]): the horizontal accelerations are first saturated to
// a_sat = w tan(θ_max) tanh(a/(w tan θ_max)), then
//   θ_d = atan2(a_f, w),   φ_d = atan(−a_l cos θ_d / w),   U1 = m √(a_f² + a_l² + w²),
// so that U1 R(φ_d, θ_d, ψ) e3 = m (a_x, a_y, w) exactly (saturated accelerations), |φ_d|, |θ_d| ≤
// θ_max. Its U1 is computed once per outer tick from the setpoint, not from the measured attitude.

#include "rotorlab/core/types.h"

namespace rotorlab::laws {

struct TiltMappingLimits {
  double max_tilt_rad = 0.5235987755982988;  // φ_max = θ_max
  double min_vertical_accel_g = 0.3;         // w_min / g
  double min_cos_tilt = 0.5;                 // c_min
};

struct AttitudeSetpoint {
  double phi_d = 0.0;           // rad
  double theta_d = 0.0;         // rad
  double vertical_accel = 0.0;  // w [m/s²]: the vertical specific force the thrust must give
};

// θ_d, φ_d and w of the tanh mapping (outer rate).
AttitudeSetpoint MapTanh(const Vec3& u, double yaw, double gravity,
                         const TiltMappingLimits& limits);

// U1 = m w / max(cos φ̂ cos θ̂, c_min) [N] (inner rate).
double TiltCompensatedThrust(double mass, double vertical_accel, double phi_hat, double theta_hat,
                             double min_cos_tilt);
// The same from cos φ̂ and cos θ̂ (a caller that has them already).
double TiltCompensatedThrustFromCos(double mass, double vertical_accel, double cos_phi_hat,
                                    double cos_theta_hat, double min_cos_tilt);

struct ThrustAndAttitude {
  double thrust_N = 0.0;  // U1
  double phi_d = 0.0;
  double theta_d = 0.0;
};

// The complete §6 mapping in one call: MapTanh followed by TiltCompensatedThrust.
ThrustAndAttitude MapTanhWithThrust(const Vec3& u, double yaw, double phi_hat, double theta_hat,
                                    double mass, double gravity, const TiltMappingLimits& limits);

// The exact-inverse alternative with tanh-saturated horizontal accelerations.
ThrustAndAttitude MapExactInverse(const Vec3& u, double yaw, double mass, double gravity,
                                  const TiltMappingLimits& limits);

}  // namespace rotorlab::laws
