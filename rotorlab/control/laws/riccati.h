#pragma once
// Continuous-time algebraic Riccati equation (CARE, paper eq. 48; spec §8, E22):
//   A^T P + P A - P B R^-1 B^T P + Q = 0,
// solved for the stabilising P (A - B K Hurwitz, K = R^-1 B^T P), which minimises
// J = integral(x^T Q x + u^T R u) dt under u = -K x. A is n x n, B n x m, Q n x n symmetric
// positive semidefinite, R m x m symmetric positive definite.
//
// Method (design-time only, so dynamic sizes and allocation are fine here):
//   1. Hamiltonian H = [[A, -B R^-1 B^T], [-Q, -A^T]] (2n x 2n). Its eigenvalues are symmetric
//      about the imaginary axis; eigenvalues on the axis mean no stabilising solution exists.
//   2. Complex Schur form H = U T U^*, reordered with Givens swaps so that the n eigenvalues with
//      negative real part come first (Laub's method). The first n Schur vectors [X1; X2] span the
//      stable invariant subspace and P = Re(X2 X1^-1), symmetrised. Schur vectors stay orthonormal
//      for repeated eigenvalues (the paper's roll and pitch channels are identical), which
//      eigenvectors do not.
//   3. Newton-Kleinman polish: each step solves the Lyapunov equation
//      (A - B K)^T P + P (A - B K) + Q + K^T R K = 0, until the residual stops decreasing.

#include <Eigen/Core>

namespace rotorlab::laws {

struct RiccatiSolution {
  Eigen::MatrixXd P;  // n x n, symmetric positive semidefinite
  Eigen::MatrixXd K;  // m x n, K = R^-1 B^T P (u = -K x)
  // ||A^T P + P A - P B R^-1 B^T P + Q||_F / (||Q||_F + 2 ||A^T P||_F + ||P B R^-1 B^T P||_F)
  double relative_residual = 0.0;
  Eigen::VectorXcd closed_loop_eigenvalues;  // eig(A - B K), all with negative real part
  int newton_iterations = 0;                 // polishing steps that were kept
};

// Throws std::invalid_argument for: empty or mismatched dimensions, non-finite entries, Q not
// symmetric positive semidefinite, R not symmetric positive definite, and input for which no
// stabilising solution exists ((A, B) not stabilisable or (Q, A) with an unobservable mode on the
// imaginary axis). Throws std::runtime_error if the result is numerically unreliable (relative
// residual above 1e-6 after polishing).
RiccatiSolution SolveContinuousRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// Solves the continuous Lyapunov equation A^T X + X A + C = 0 (Bartels-Stewart on the complex Schur
// form of A). Requires lambda_i(A) + conj(lambda_j(A)) != 0 for all i, j (true when A is Hurwitz);
// throws std::invalid_argument otherwise or on dimension mismatch. For symmetric C the result is
// symmetric (and is symmetrised).
Eigen::MatrixXd SolveContinuousLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

// The relative residual defined in RiccatiSolution, for any candidate P.
double RiccatiRelativeResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                               const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                               const Eigen::MatrixXd& P);

}  // namespace rotorlab::laws
