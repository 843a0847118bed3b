#pragma once
// Linear analysis of the closed-loop channels, for tests and `rotorlab analyze` (design-time only;
// dynamic sizes are fine here).
//
// * Characteristic polynomials det(sI - M), coefficients highest power first and monic:
//   (1, c1, ..., cn) for s^n + c1 s^(n-1) + ... + cn. Computed from the Hessenberg form with La
//   Budde's recurrence, not from eigenvalues, because repeated roots (critically damped channels,
//   the ESO's (s + w)^3) are ill-conditioned while the coefficients are not (spec T-C7).
// * Linearised SDF-SMC gains (spec §7.5): inside the boundary layer the law is
//   u = r_ddot + K_d e_dot + K_p e (+ DO term) with, for beta = beta_r / lambda,
//     K_d = lambda + rho + k/phi_s - k beta lambda/phi_s,
//     K_p = lambda rho + lambda k/phi_s + k beta/phi_s,
//   and the error obeys e_ddot + K_d e_dot + K_p e = 0.
// * ESO of one n = 2 channel (spec §10.1): z = (y, y_dot, d), A_e = 3x3 shift, C = [1 0 0],
//   L = (3 w, 3 w^2, w^3), so H = A_e - L C has characteristic polynomial (s + w)^3.
// * Joint error system (spec §12.1, eq. 42 corrected) for n = 2, b0 normalised to 1,
//   K = [K_p, K_d]:
//     d/dt [e_r; e~] = [[A2 - B2 K, -B2 [K 1]], [0, A_e - L C]] [e_r; e~] + [0; E] tau_dot,
//   block-triangular, so eig = eig(A2 - B2 K) U eig(A_e - L C) (separation).

#include <Eigen/Core>

namespace rotorlab::laws {

// det(sI - M) = s^n + c1 s^(n-1) + ... + cn, returned as (1, c1, ..., cn). M must be square.
Eigen::VectorXd CharacteristicPolynomial(const Eigen::MatrixXd& M);
// (1, kd, kp): s^2 + kd s + kp.
Eigen::Vector3d SecondOrderPolynomial(double kd, double kp);
// Coefficients (highest power first) of the product a(s) b(s).
Eigen::VectorXd MultiplyPolynomials(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
// Roots of c(0) s^n + ... + c(n) (c(0) != 0), as eigenvalues of the companion matrix.
Eigen::VectorXcd PolynomialRoots(const Eigen::VectorXd& coeffs);
// Eigenvalues of M: the poles of x_dot = M x.
Eigen::VectorXcd Poles(const Eigen::MatrixXd& M);

struct LinearisedChannelGains {
  double kd = 0.0;  // on e_dot [1/s]
  double kp = 0.0;  // on e     [1/s^2]
};

// The §7.5 boundary-layer linearisation of one SDF-SMC channel (lambda > 0, phi_s > 0).
LinearisedChannelGains LinearisedSdfSmcGains(double lambda, double rho, double k, double phi_s,
                                             double beta_r);

// A2 - B2 K = [[0, 1], [-kp, -kd]]: the error dynamics of u = r_ddot + kd e_dot + kp e.
Eigen::Matrix2d ChannelErrorMatrix(double kp, double kd);

// (beta1, beta2, beta3) = (3 w, 3 w^2, w^3) for bandwidth omega_o = w > 0.
Eigen::Vector3d EsoGains(double omega_o);
// H = A_e - L C = [[-3w, 1, 0], [-3w^2, 0, 1], [-w^3, 0, 0]].
Eigen::Matrix3d EsoErrorMatrix(double omega_o);

// The 5x5 matrix of eq. 42 for one n = 2 channel with K = [kp, kd] and ESO bandwidth omega_o.
Eigen::Matrix<double, 5, 5> JointErrorMatrix(double kp, double kd, double omega_o);

}  // namespace rotorlab::laws
