#pragma once
// Parameters of LqrController (controller name "lqr"; spec §8, eq. 47 sign-corrected, E22).
//
// Weights per channel of the cost J = integral(x^T Q x + u^T R u) dt on the linearised channels:
//   position axis c (x, y, z): x = (e_c, e_dot_c) [m, m/s], u = acceleration [m/s^2],
//       Q = diag(position_q[c], position_qd[c]), R = position_r[c];
//   attitude: X = (phi, phi_dot, theta, theta_dot, psi, psi_dot) [rad, rad/s], U_att = (U2, U3, U4)
//       [N, N, N m], Q = diag(attitude_q[0], attitude_qd[0], ..., attitude_q[2], attitude_qd[2]),
//       R = diag(attitude_r).
// The defaults are the paper's Q = diag(q11, 0, q33, 0, q55, 0), R = I3 (spec §16.1) and, for the
// outer loop, the equivalents q = 4 lambda^4 of the §7.5 sliding slopes (lambda = 0.8, 0.8, 1), so
// the LQR closed loops have poles lambda (-1 +- j): -10 +- 10j (roll, pitch), -4 +- 4j (yaw),
// -0.8 +- 0.8j (x, y), -1 +- 1j (z).

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

struct LqrParams {
  Vec3 position_q{1.6384, 1.6384, 4.0};    // weight on e [1/m^2] (relative to r in s^4/m^2)
  Vec3 position_qd{0.0, 0.0, 0.0};         // weight on e_dot [s^2/m^2]
  Vec3 position_r{1.0, 1.0, 1.0};          // weight on the acceleration command [s^4/m^2]
  Vec3 attitude_q{2720.7, 2720.7, 14.75};  // q11, q33, q55: weights on phi, theta, psi [1/rad^2]
  Vec3 attitude_qd{0.0, 0.0, 0.0};         // weights on the Euler rates [s^2/rad^2]
  Vec3 attitude_r{1.0, 1.0, 1.0};          // weights on U2, U3 [1/N^2] and U4 [1/(N m)^2]
  // The tanh mapping of spec §6 (the same as the sliding-mode cascade's):
  double max_tilt_rad = 0.5235987755982988;  // phi_max = theta_max = 30 deg
  double min_vertical_accel_g = 0.3;         // w_min = 0.3 g
  double min_cos_tilt = 0.5;                 // c_min of the U1 tilt compensation
  static void Declare(ParamDeclaration<LqrParams>& d);
  ValidationIssues Validate() const;
};

}  // namespace rotorlab
