#include "rotorlab/control/laws/riccati.h"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <utility>

#include "rotorlab/control/laws/linear_analysis.h"

namespace rotorlab::laws {
namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Complex = std::complex<double>;

constexpr int kMaxNewtonSteps = 20;
// Eigenvalues of H closer than this (relative to ||H||, H balanced) to the imaginary axis are taken
// to be on it. A 2x2 Jordan block on the axis is perturbed by about sqrt(eps) ~ 1.5e-8 in floating
// point, so the threshold has to sit above that.
constexpr double kImaginaryAxisTol = 1e-7;
// rcond of the Schur-vector block X1 below which P = X2 X1^-1 does not exist.
constexpr double kMinRcondX1 = 1e-11;
constexpr double kMaxAcceptedResidual = 1e-6;

std::string Dims(const MatrixXd& m) {
  return fmt::format("{}x{}", m.rows(), m.cols());
}

[[noreturn]] void Fail(const std::string& what) {
  throw std::invalid_argument("SolveContinuousRiccati: " + what);
}

// Symmetry and definiteness, with a tolerance relative to the matrix's size.
void CheckSymmetric(const MatrixXd& m, const char* name) {
  const double scale = 1.0 + m.norm();
  if ((m - m.transpose()).norm() > 1e-10 * scale) {
    Fail(fmt::format("{} must be symmetric (||{} - {}^T||_F = {:.3g})", name, name, name,
                     (m - m.transpose()).norm()));
  }
}

double MinEigenvalue(const MatrixXd& symmetric) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> eig(symmetric, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff();
}

void CheckInputs(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  const std::string dims =
      fmt::format("(A is {}, B is {}, Q is {}, R is {})", Dims(A), Dims(B), Dims(Q), Dims(R));
  if (A.rows() == 0 || A.rows() != A.cols()) Fail("A must be square and non-empty " + dims);
  if (B.rows() != A.rows() || B.cols() == 0) {
    Fail("B must have as many rows as A and at least one column " + dims);
  }
  if (Q.rows() != A.rows() || Q.cols() != A.cols()) Fail("Q must have the size of A " + dims);
  if (R.rows() != B.cols() || R.cols() != B.cols()) {
    Fail("R must be square with as many rows as B has columns " + dims);
  }
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) {
    Fail("A, B, Q and R must be finite");
  }
  CheckSymmetric(Q, "Q");
  CheckSymmetric(R, "R");
  const double q_min = MinEigenvalue(0.5 * (Q + Q.transpose()));
  if (q_min < -1e-10 * (1.0 + Q.norm())) {
    Fail(fmt::format("Q must be positive semidefinite (smallest eigenvalue {:.6g})", q_min));
  }
  const double r_min = MinEigenvalue(0.5 * (R + R.transpose()));
  if (!(r_min > 1e-14 * R.norm())) {
    Fail(fmt::format("R must be positive definite (smallest eigenvalue {:.6g})", r_min));
  }
}

// Swaps the adjacent diagonal entries k, k+1 of the upper-triangular T with a unitary Givens
// rotation G (T <- G^* T G, U <- U G): G's first column is the eigenvector (t, b - a) of the 2x2
// block [[a, t], [0, b]] for b, so b moves up. Needs a != b, which holds when swapping a stable
// with an unstable eigenvalue.
void SwapAdjacent(MatrixXcd& T, MatrixXcd& U, Index k) {
  const Complex a = T(k, k);
  const Complex b = T(k + 1, k + 1);
  Eigen::Vector2cd x(T(k, k + 1), b - a);
  x.normalize();
  Eigen::Matrix2cd G;
  G.col(0) = x;
  G.col(1) << -std::conj(x(1)), std::conj(x(0));
  T.middleCols(k, 2) = (T.middleCols(k, 2) * G).eval();
  T.middleRows(k, 2) = (G.adjoint() * T.middleRows(k, 2)).eval();
  U.middleCols(k, 2) = (U.middleCols(k, 2) * G).eval();
  T(k + 1, k) = 0.0;
}

MatrixXd Symmetrised(const MatrixXd& m) {
  return 0.5 * (m + m.transpose());
}

// Stabilising P from the ordered Schur form of the Hamiltonian.
MatrixXd SchurSolution(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q) {
  const Index n = A.rows();
  // H is similar to diag(I, 1/s) H diag(I, s) = [[A, -s G], [-Q/s, -A^T]]; s = sqrt(|Q|/|G|)
  // balances the off-diagonal blocks, so that weights of very different size (q in 1e-3..1e9) do
  // not swamp the eigenvalues and the axis tolerance below. The stable subspace [X1; Y2] of the
  // scaled matrix gives P = s Y2 X1^-1.
  const double g_norm = G.norm();
  const double q_norm = Q.norm();
  const double s = g_norm > 0.0 && q_norm > 0.0 ? std::sqrt(q_norm / g_norm) : 1.0;
  MatrixXd H(2 * n, 2 * n);
  H << A, -s * G, -Q / s, -A.transpose();
  Eigen::ComplexSchur<MatrixXd> schur(H);
  if (schur.info() != Eigen::Success) {
    throw std::runtime_error("SolveContinuousRiccati: Schur decomposition did not converge");
  }
  MatrixXcd T = schur.matrixT();
  MatrixXcd U = schur.matrixU();

  const double axis_tol = kImaginaryAxisTol * H.norm();
  for (Index i = 0; i < 2 * n; ++i) {
    if (std::abs(T(i, i).real()) <= axis_tol) {
      Fail(fmt::format(
          "no stabilising solution: the Hamiltonian has an eigenvalue on the imaginary axis "
          "({:.6g}{:+.6g}j), i.e. a mode on the axis is not controllable through B or not "
          "observable through Q",
          T(i, i).real(), T(i, i).imag()));
    }
  }
  // Move the stable eigenvalues to the top, keeping their relative order.
  Index placed = 0;
  for (Index i = 0; i < 2 * n; ++i) {
    if (T(i, i).real() < 0.0) {
      for (Index k = i; k > placed; --k) SwapAdjacent(T, U, k - 1);
      ++placed;
    }
  }
  if (placed != n) {
    throw std::runtime_error(fmt::format(
        "SolveContinuousRiccati: the Hamiltonian has {} stable eigenvalues, expected {}", placed,
        n));
  }
  const MatrixXcd X1 = U.topLeftCorner(n, n);
  const MatrixXcd X2 = U.bottomLeftCorner(n, n);
  // X1 is square, so JacobiSVD's QR preconditioner would never run; leaving it out keeps the
  // results and halves this file's compile time (the complex QR templates are not instantiated).
  Eigen::JacobiSVD<MatrixXcd, Eigen::NoQRPreconditioner> svd(X1);
  const auto& sv = svd.singularValues();
  if (!(sv(n - 1) > kMinRcondX1 * sv(0))) {
    Fail(
        "(A, B) is not stabilisable: an unstable mode of A cannot be reached by B (the stable "
        "invariant subspace of the Hamiltonian has a singular X1 block)");
  }
  // P = X2 X1^-1  <=>  X1^T P^T = X2^T.
  const MatrixXcd P = X1.transpose().fullPivLu().solve(X2.transpose()).transpose();
  return Symmetrised(s * P.real());
}

}  // namespace

MatrixXd SolveContinuousLyapunov(const MatrixXd& A, const MatrixXd& C) {
  if (A.rows() == 0 || A.rows() != A.cols() || C.rows() != A.rows() || C.cols() != A.cols()) {
    throw std::invalid_argument(fmt::format(
        "SolveContinuousLyapunov: A must be square and C of the same size (A is {}, C is {})",
        Dims(A), Dims(C)));
  }
  const Index n = A.rows();
  // A = U T U^*  =>  T^H Y + Y T + U^* C U = 0 with X = U Y U^*; T^H is lower triangular, so Y is
  // found entry by entry in row-major order.
  Eigen::ComplexSchur<MatrixXd> schur(A);
  if (schur.info() != Eigen::Success) {
    throw std::runtime_error("SolveContinuousLyapunov: Schur decomposition did not converge");
  }
  const MatrixXcd& T = schur.matrixT();
  const MatrixXcd& U = schur.matrixU();
  const MatrixXcd Ct = U.adjoint() * C * U;
  MatrixXcd Y = MatrixXcd::Zero(n, n);
  const double tol = 1e-13 * std::max(1.0, T.norm());
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j) {
      Complex s = Ct(i, j);
      for (Index k = 0; k < i; ++k) s += std::conj(T(k, i)) * Y(k, j);
      for (Index k = 0; k < j; ++k) s += Y(i, k) * T(k, j);
      const Complex denom = std::conj(T(i, i)) + T(j, j);
      if (std::abs(denom) <= tol) {
        throw std::invalid_argument(fmt::format(
            "SolveContinuousLyapunov: no unique solution, A has eigenvalues {:.6g}{:+.6g}j and "
            "{:.6g}{:+.6g}j that sum (one conjugated) to zero",
            T(i, i).real(), T(i, i).imag(), T(j, j).real(), T(j, j).imag()));
      }
      Y(i, j) = -s / denom;
    }
  }
  const MatrixXd X = (U * Y * U.adjoint()).real();
  return (C - C.transpose()).norm() <= 1e-14 * (1.0 + C.norm()) ? Symmetrised(X) : X;
}

double RiccatiRelativeResidual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                               const MatrixXd& R, const MatrixXd& P) {
  const MatrixXd G = B * R.llt().solve(B.transpose());
  const MatrixXd AtP = A.transpose() * P;
  const MatrixXd PGP = P * G * P;
  const MatrixXd res = AtP + AtP.transpose() - PGP + Q;
  const double scale = Q.norm() + 2.0 * AtP.norm() + PGP.norm();
  return scale > 0.0 ? res.norm() / scale : res.norm();
}

RiccatiSolution SolveContinuousRiccati(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                                       const MatrixXd& R) {
  CheckInputs(A, B, Q, R);
  const MatrixXd Qs = Symmetrised(Q);
  const MatrixXd Rs = Symmetrised(R);
  const Eigen::LLT<MatrixXd> r_llt(Rs);
  const MatrixXd G = B * r_llt.solve(B.transpose());

  RiccatiSolution sol;
  sol.P = SchurSolution(A, Symmetrised(G), Qs);
  double best = RiccatiRelativeResidual(A, B, Qs, Rs, sol.P);

  // Newton-Kleinman: from a stabilising P each step stays stabilising and converges quadratically,
  // so a few steps remove the Schur method's rounding error; stop as soon as it no longer helps.
  for (int step = 0; step < kMaxNewtonSteps && best > 0.0; ++step) {
    const MatrixXd K = r_llt.solve(B.transpose() * sol.P);
    MatrixXd next;
    try {
      next = SolveContinuousLyapunov(A - B * K, Qs + K.transpose() * Rs * K);
    } catch (const std::invalid_argument&) {
      break;  // A - B K is (numerically) not Hurwitz; keep the Schur solution.
    }
    const double res = RiccatiRelativeResidual(A, B, Qs, Rs, next);
    if (!(res < best)) break;
    sol.P = std::move(next);
    best = res;
    ++sol.newton_iterations;
  }

  sol.K = r_llt.solve(B.transpose() * sol.P);
  sol.relative_residual = best;
  sol.closed_loop_eigenvalues = Poles(A - B * sol.K);
  if (!(best <= kMaxAcceptedResidual)) {
    throw std::runtime_error(fmt::format(
        "SolveContinuousRiccati: solution is numerically unreliable (relative residual {:.3g})",
        best));
  }
  if (sol.closed_loop_eigenvalues.real().maxCoeff() >= 0.0) {
    throw std::runtime_error(
        "SolveContinuousRiccati: the computed solution does not stabilise A - B K");
  }
  return sol;
}

}  // namespace rotorlab::laws
