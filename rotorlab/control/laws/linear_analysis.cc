#include "rotorlab/control/laws/linear_analysis.h"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rotorlab::laws {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd CharacteristicPolynomial(const MatrixXd& M) {
  if (M.rows() != M.cols()) {
    throw std::invalid_argument(fmt::format(
        "CharacteristicPolynomial: matrix must be square (is {}x{})", M.rows(), M.cols()));
  }
  const Index n = M.rows();
  // A similarity to Hessenberg form keeps the polynomial; matrices up to 2x2 already are.
  const MatrixXd H = n > 2 ? MatrixXd(Eigen::HessenbergDecomposition<MatrixXd>(M).matrixH()) : M;
  auto h = [&H](Index i, Index j) { return H(i - 1, j - 1); };  // 1-based, as in the recurrence

  // La Budde: p_i = (s - h_ii) p_{i-1} - sum_{m=1}^{i-1} h_{i-m,i} (prod_{j=i-m+1}^{i} h_{j,j-1})
  // p_{i-m-1}; p[i] holds coefficients in ascending powers.
  std::vector<VectorXd> p(static_cast<std::size_t>(n + 1));
  p[0] = VectorXd::Ones(1);
  for (Index i = 1; i <= n; ++i) {
    VectorXd next = VectorXd::Zero(i + 1);
    const VectorXd& prev = p[static_cast<std::size_t>(i - 1)];
    next.tail(i) += prev;
    next.head(i) -= h(i, i) * prev;
    double sub = 1.0;
    for (Index m = 1; m <= i - 1; ++m) {
      sub *= h(i - m + 1, i - m);
      next.head(i - m) -= h(i - m, i) * sub * p[static_cast<std::size_t>(i - m - 1)];
    }
    p[static_cast<std::size_t>(i)] = std::move(next);
  }
  return p[static_cast<std::size_t>(n)].reverse();
}

Eigen::Vector3d SecondOrderPolynomial(double kd, double kp) {
  return {1.0, kd, kp};
}

VectorXd MultiplyPolynomials(const VectorXd& a, const VectorXd& b) {
  if (a.size() == 0 || b.size() == 0) return VectorXd();
  VectorXd c = VectorXd::Zero(a.size() + b.size() - 1);
  for (Index i = 0; i < a.size(); ++i) c.segment(i, b.size()) += a(i) * b;
  return c;
}

Eigen::VectorXcd PolynomialRoots(const VectorXd& coeffs) {
  if (coeffs.size() == 0 || coeffs(0) == 0.0) {
    throw std::invalid_argument("PolynomialRoots: the leading coefficient must be non-zero");
  }
  const Index n = coeffs.size() - 1;
  if (n == 0) return Eigen::VectorXcd();
  MatrixXd companion = MatrixXd::Zero(n, n);
  companion.row(0) = -coeffs.tail(n).transpose() / coeffs(0);
  companion.bottomLeftCorner(n - 1, n - 1).setIdentity();
  return Poles(companion);
}

Eigen::VectorXcd Poles(const MatrixXd& M) {
  return Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues();
}

LinearisedChannelGains LinearisedSdfSmcGains(double lambda, double rho, double k, double phi_s,
                                             double beta_r) {
  const double beta = beta_r / lambda;
  const double k_phi = k / phi_s;
  return {lambda + rho + k_phi - k_phi * beta * lambda,
          lambda * rho + lambda * k_phi + k_phi * beta};
}

Eigen::Matrix2d ChannelErrorMatrix(double kp, double kd) {
  Eigen::Matrix2d m;
  m << 0.0, 1.0, -kp, -kd;
  return m;
}

Eigen::Vector3d EsoGains(double omega_o) {
  return {3.0 * omega_o, 3.0 * omega_o * omega_o, omega_o * omega_o * omega_o};
}

Eigen::Matrix3d EsoErrorMatrix(double omega_o) {
  const Eigen::Vector3d L = EsoGains(omega_o);
  Eigen::Matrix3d H;
  H << -L(0), 1.0, 0.0, -L(1), 0.0, 1.0, -L(2), 0.0, 0.0;
  return H;
}

Eigen::Matrix<double, 5, 5> JointErrorMatrix(double kp, double kd, double omega_o) {
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
  M.topLeftCorner<2, 2>() = ChannelErrorMatrix(kp, kd);
  // -B2 [K 1] with B2 = (0, 1): only the acceleration row is coupled to the observer error.
  M.block<1, 3>(1, 2) << -kp, -kd, -1.0;
  M.bottomRightCorner<3, 3>() = EsoErrorMatrix(omega_o);
  return M;
}

}  // namespace rotorlab::laws
