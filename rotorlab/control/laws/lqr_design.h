#pragma once
// The paper's LQR part (eqs. 18-20, 47-48) as sliding-surface design (spec §8, E9, E10, E22).
//
// One channel is a double integrator in error coordinates x = (e, e_dot), e_ddot = ... - b u:
//   A2 = [[0, 1], [0, 0]],  B2 = [0; b],  Q = diag(q, q_rate),  R = r,
// whose CARE has the closed form (r = 1, q_rate = 0 reproduces §8 exactly)
//   p12 = sqrt(q r) / b,   p22 = sqrt(r (2 p12 + q_rate)) / b,   p11 = b^2 p12 p22 / r,
//   K = R^-1 B^T P = [sqrt(q / r), sqrt((2 sqrt(q r) / b + q_rate) / r)].
// With q_rate = 0 and r = 1 the closed loop s^2 + b K2 s + b K1 has poles lambda (-1 +- j), and
//   lambda = K1 / K2 = (b^2 q / 4)^(1/4)   <=>   q = 4 lambda^4 / b^2,
// so the LQR defines the sliding surface s = (K e) / K2 = e_dot + lambda e. The paper's default
// slopes (§7.5) correspond to q11 = q33 = 2720.7 (lambda 10, b = l/J_phi), q55 = 14.75 (lambda 4,
// b = 1/J_psi) and, for the outer channels with b = 1, q_x = q_y = 1.638 (lambda 0.8) and q_z = 4
// (lambda 1).
//
// The attitude design model (eqs. 18-20 corrected): X = (phi, phi_dot, theta, theta_dot, psi,
// psi_dot), X_dot = A X + B U_att with U_att = (U2, U3, U4),
//   A = blkdiag(A2, A2, A2),   B = [0, l/J_phi, 0, 0, 0, 0; 0, 0, 0, l/J_theta, 0, 0;
//                                   0, 0, 0, 0, 0, 1/J_psi]^T,
//   Q = diag(q11, q11_rate, q33, q33_rate, q55, q55_rate), R = diag(r) (I3 by default).
// The paper's Q has zero rate weights.

#include <Eigen/Core>

#include "rotorlab/control/laws/attitude_errors.h"
#include "rotorlab/control/laws/riccati.h"
#include "rotorlab/core/types.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab::laws {

using AttitudeStateMatrix = Eigen::Matrix<double, 6, 6>;
using AttitudeInputMatrix = Eigen::Matrix<double, 6, 3>;
using AttitudeGainMatrix = Eigen::Matrix<double, 3, 6>;

// P and K of one double-integrator channel, in closed form.
struct DoubleIntegratorLqr {
  double p11 = 0.0;
  double p12 = 0.0;
  double p22 = 0.0;
  double k1 = 0.0;  // gain on e
  double k2 = 0.0;  // gain on e_dot
};

// Requires b > 0, q > 0, q_rate >= 0, r > 0 (not checked: design-time helper).
DoubleIntegratorLqr DoubleIntegratorLqrClosedForm(double b, double q, double q_rate = 0.0,
                                                  double r = 1.0);

// lambda = (b^2 q / 4)^(1/4): the sliding slope the LQR weight q defines (q_rate = 0, r = 1).
double SlidingSlopeFromLqrWeight(double b, double q);
// q = 4 lambda^4 / b^2: the inverse of SlidingSlopeFromLqrWeight.
double LqrWeightFromSlidingSlope(double b, double lambda);

// AttitudeInputGains(model): attitude_errors.h.
AttitudeStateMatrix AttitudeDesignA();
AttitudeInputMatrix AttitudeDesignB(const QuadrotorParams& model);
// diag(q(0), q_rate(0), q(1), q_rate(1), q(2), q_rate(2)).
AttitudeStateMatrix AttitudeStateWeight(const Vec3& q, const Vec3& q_rate = Vec3::Zero());
// q_c = 4 lambda_c^4 / b_c^2 per attitude channel.
Vec3 AttitudeWeightsForSlopes(const QuadrotorParams& model, const Vec3& lambda);

struct AttitudeLqrDesign {
  AttitudeStateMatrix A;
  AttitudeInputMatrix B;
  AttitudeStateMatrix Q;
  Mat3 R;
  RiccatiSolution solution;  // of the full 6x6 CARE
  AttitudeGainMatrix K;      // = solution.K, fixed size: U_att = -K (X - X_ref)
  Vec3 slopes;               // lambda_c = K(c, 2c) / K(c, 2c + 1): the sliding slopes
};

// Solves the 6x6 CARE numerically (SolveContinuousRiccati). Throws std::invalid_argument when a
// weight makes the problem ill-posed (q_c <= 0, r_c <= 0).
AttitudeLqrDesign DesignAttitudeLqr(const QuadrotorParams& model, const Vec3& q,
                                    const Vec3& q_rate = Vec3::Zero(),
                                    const Vec3& r = Vec3::Ones());

}  // namespace rotorlab::laws
