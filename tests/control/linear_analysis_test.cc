// Characteristic polynomials, the linearised SDF-SMC gains of §7.5 (T-C7), the ESO error matrix of
// §10.1 and the joint error system of eq. 42 (§12.1).
#include "rotorlab/control/laws/linear_analysis.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "rotorlab/core/rng.h"

namespace rotorlab::laws {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// |a_i - b_i| <= tol * (|b_i| + 1) for every coefficient.
void ExpectCoefficientsNear(const VectorXd& a, const VectorXd& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a(i), b(i), tol * (std::abs(b(i)) + 1.0)) << "coefficient " << i;
  }
}

VectorXd Coeffs(std::initializer_list<double> c) {
  VectorXd v(static_cast<Eigen::Index>(c.size()));
  Eigen::Index i = 0;
  for (double x : c) v(i++) = x;
  return v;
}

TEST(CharacteristicPolynomial, SmallKnownMatrices) {
  ExpectCoefficientsNear(CharacteristicPolynomial(MatrixXd::Constant(1, 1, 3.0)), Coeffs({1, -3}),
                         0.0);
  MatrixXd m2(2, 2);
  m2 << 1, 2, 3, 4;  // s^2 - 5 s - 2
  ExpectCoefficientsNear(CharacteristicPolynomial(m2), Coeffs({1, -5, -2}), 1e-15);
  // Companion matrix of (s + 1)(s + 2)(s + 3) = s^3 + 6 s^2 + 11 s + 6, and a similarity of it.
  MatrixXd c(3, 3);
  c << -6, -11, -6, 1, 0, 0, 0, 1, 0;
  ExpectCoefficientsNear(CharacteristicPolynomial(c), Coeffs({1, 6, 11, 6}), 1e-14);
  MatrixXd T(3, 3);
  T << 2, 1, 0, -1, 3, 1, 0.5, 0, 1;
  ExpectCoefficientsNear(CharacteristicPolynomial(T * c * T.inverse()), Coeffs({1, 6, 11, 6}),
                         1e-12);
  EXPECT_THROW(CharacteristicPolynomial(MatrixXd::Zero(2, 3)), std::invalid_argument);
}

TEST(CharacteristicPolynomial, AgreesWithTraceAndDeterminantOnRandomMatrices) {
  Rng rng(3);
  for (int n = 1; n <= 10; ++n) {
    MatrixXd m(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) m(i, j) = rng.Gaussian();
    }
    const VectorXd p = CharacteristicPolynomial(m);
    ASSERT_EQ(p.size(), n + 1);
    EXPECT_EQ(p(0), 1.0);
    EXPECT_NEAR(p(1), -m.trace(), 1e-12 * (1.0 + m.norm()));
    EXPECT_NEAR(p(n), (n % 2 == 0 ? 1.0 : -1.0) * m.determinant(),
                1e-10 * (1.0 + std::pow(m.norm(), n)));
    // Every eigenvalue is a root.
    const Eigen::VectorXcd ev = Poles(m);  // Eigen's EigenSolver
    for (int k = 0; k < n; ++k) {
      std::complex<double> value = 0.0;
      for (int i = 0; i <= n; ++i) value = value * ev(k) + p(i);
      double scale = 0.0;
      for (int i = 0; i <= n; ++i) scale += std::abs(p(i)) * std::pow(std::abs(ev(k)), n - i);
      EXPECT_LT(std::abs(value), 1e-10 * scale) << "n = " << n;
    }
  }
}

TEST(Polynomials, ProductAndRoots) {
  ExpectCoefficientsNear(MultiplyPolynomials(Coeffs({1, 1}), Coeffs({1, 2, 3})),
                         Coeffs({1, 3, 5, 3}), 0.0);
  const Eigen::VectorXcd r = PolynomialRoots(Coeffs({2, 12, 22, 12}));  // 2 (s+1)(s+2)(s+3)
  std::vector<double> re;
  for (int i = 0; i < r.size(); ++i) {
    EXPECT_NEAR(r(i).imag(), 0.0, 1e-12);
    re.push_back(r(i).real());
  }
  std::sort(re.begin(), re.end());
  EXPECT_NEAR(re[0], -3.0, 1e-12);
  EXPECT_NEAR(re[1], -2.0, 1e-12);
  EXPECT_NEAR(re[2], -1.0, 1e-12);
  EXPECT_THROW(PolynomialRoots(Coeffs({0, 1})), std::invalid_argument);
}

struct GainRow {
  const char* channel;
  double lambda, rho, k, phi_s, beta_r;
  double kd, kp;  // the §7.5 table, to its digits
  double kd_tol, kp_tol;
};

// T-C7: the §7.5 table. Rounded entries are compared to their last digit.
constexpr GainRow kTable[] = {
    {"phi/theta", 10.0, 10.0, 3.0, 0.3, 0.2, 28.0, 200.2, 1e-12, 1e-11},
    {"psi", 4.0, 6.0, 1.0, 0.3, 0.2, 12.67, 37.5, 5e-3, 1e-12},
    {"x/y", 0.8, 1.0, 0.5, 0.3, 0.2, 3.13, 2.55, 5e-3, 1e-12},
    {"z", 1.0, 1.5, 0.5, 0.3, 0.2, 3.83, 3.5, 5e-3, 1e-12},
};

TEST(LinearisedSdfSmc, GainsMatchTheTable) {
  for (const GainRow& row : kTable) {
    SCOPED_TRACE(row.channel);
    const LinearisedChannelGains g =
        LinearisedSdfSmcGains(row.lambda, row.rho, row.k, row.phi_s, row.beta_r);
    EXPECT_NEAR(g.kd, row.kd, row.kd_tol);
    EXPECT_NEAR(g.kp, row.kp, row.kp_tol);
    // The error dynamics of u = r_ddot + kd e_dot + kp e have characteristic polynomial
    // s^2 + kd s + kp (compared as coefficients, not eigenvalues).
    ExpectCoefficientsNear(CharacteristicPolynomial(ChannelErrorMatrix(g.kp, g.kd)),
                           SecondOrderPolynomial(g.kd, g.kp), 1e-14);
    const Eigen::Vector3d table_poly = SecondOrderPolynomial(row.kd, row.kp);
    ExpectCoefficientsNear(CharacteristicPolynomial(ChannelErrorMatrix(g.kp, g.kd)), table_poly,
                           2e-3);
  }
}

TEST(LinearisedSdfSmc, GainsAreTheSlopesOfTheUnsaturatedLaw) {
  // Independent of the closed form: evaluate the §7.1/§7.2/§7.4 law inside the boundary layer,
  // u = lambda e_dot + rho s + k FLC1/0.6 with FLC1 = xi_sn + xi_o, at a few small (e, e_dot), and
  // read the gains off as partial derivatives (the law is linear there, so differences are exact
  // up to rounding).
  for (const GainRow& row : kTable) {
    SCOPED_TRACE(row.channel);
    const double lambda = row.lambda;
    const double beta = row.beta_r / lambda;
    auto law = [&](double e, double e_dot) {
      const double s = e_dot + lambda * e;
      const double root = std::sqrt(1.0 + lambda * lambda);
      const double g_sn = 0.6 * root / row.phi_s;
      const double xi_sn = g_sn * s / root;
      const double xi_o = beta * g_sn * (e - lambda * e_dot) / root;
      EXPECT_LT(std::abs(xi_sn + xi_o), 0.2);  // inside the unsaturated region
      return lambda * e_dot + row.rho * s + row.k * (xi_sn + xi_o) / 0.6;
    };
    const double h = 1e-4;
    const LinearisedChannelGains g =
        LinearisedSdfSmcGains(row.lambda, row.rho, row.k, row.phi_s, row.beta_r);
    EXPECT_NEAR((law(h, 0.0) - law(-h, 0.0)) / (2 * h), g.kp, 1e-8 * g.kp);
    EXPECT_NEAR((law(0.0, h) - law(0.0, -h)) / (2 * h), g.kd, 1e-8 * g.kd);
    EXPECT_NEAR(law(0.7 * h, -0.3 * h), g.kp * 0.7 * h - g.kd * 0.3 * h, 1e-12);
  }
}

TEST(LinearisedSdfSmc, TablePolesAreConsistent) {
  // The §7.5 table's (rounded) poles for roll, -14 +- 2.0j, and z, -1.5 and -2.33.
  const LinearisedChannelGains roll = LinearisedSdfSmcGains(10, 10, 3, 0.3, 0.2);
  const Eigen::VectorXcd p = Poles(ChannelErrorMatrix(roll.kp, roll.kd));
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(p(i).real(), -14.0, 1e-9);
    EXPECT_NEAR(std::abs(p(i).imag()), 2.0, 0.06);
  }
  const LinearisedChannelGains z = LinearisedSdfSmcGains(1.0, 1.5, 0.5, 0.3, 0.2);
  const Eigen::VectorXcd pz = Poles(ChannelErrorMatrix(z.kp, z.kd));
  const double lo = std::min(pz(0).real(), pz(1).real());
  const double hi = std::max(pz(0).real(), pz(1).real());
  EXPECT_NEAR(lo, -2.33, 5e-3);
  EXPECT_NEAR(hi, -1.5, 5e-3);
}

TEST(Eso, ErrorMatrixHasTripleRootAtMinusBandwidth) {
  for (double w : {2.0, 4.0, 30.0, 60.0}) {
    SCOPED_TRACE(w);
    const Eigen::Vector3d L = EsoGains(w);
    EXPECT_DOUBLE_EQ(L(0), 3 * w);
    EXPECT_DOUBLE_EQ(L(1), 3 * w * w);
    EXPECT_DOUBLE_EQ(L(2), w * w * w);
    // H = A_e - L C with A_e the 3x3 shift and C = [1 0 0].
    Eigen::Matrix3d Ae = Eigen::Matrix3d::Zero();
    Ae(0, 1) = Ae(1, 2) = 1.0;
    const Eigen::RowVector3d C(1.0, 0.0, 0.0);
    EXPECT_LT((EsoErrorMatrix(w) - (Ae - L * C)).norm(), 1e-15 * w * w * w);
    // (s + w)^3 = s^3 + 3 w s^2 + 3 w^2 s + w^3.
    ExpectCoefficientsNear(CharacteristicPolynomial(EsoErrorMatrix(w)),
                           Coeffs({1, 3 * w, 3 * w * w, w * w * w}), 1e-13);
  }
}

TEST(JointErrorSystem, IsBlockTriangularAndItsSpectrumIsTheUnion) {
  for (const GainRow& row : kTable) {
    for (double w : {4.0, 30.0}) {
      SCOPED_TRACE(testing::Message() << row.channel << ", omega_o = " << w);
      const LinearisedChannelGains g =
          LinearisedSdfSmcGains(row.lambda, row.rho, row.k, row.phi_s, row.beta_r);
      const Eigen::Matrix<double, 5, 5> M = JointErrorMatrix(g.kp, g.kd, w);
      EXPECT_TRUE((M.bottomLeftCorner<3, 2>().isZero(0.0)));
      EXPECT_TRUE((M.topLeftCorner<2, 2>() == ChannelErrorMatrix(g.kp, g.kd)));
      EXPECT_TRUE((M.bottomRightCorner<3, 3>() == EsoErrorMatrix(w)));
      // -B2 [K 1]: zero first row, (-kp, -kd, -1) in the acceleration row.
      EXPECT_TRUE((M.block<1, 3>(0, 2).isZero(0.0)));
      EXPECT_TRUE((M.block<1, 3>(1, 2) == Eigen::RowVector3d(-g.kp, -g.kd, -1.0)));
      // det(sI - M) = (s^2 + kd s + kp)(s + w)^3.
      const VectorXd want = MultiplyPolynomials(SecondOrderPolynomial(g.kd, g.kp),
                                                CharacteristicPolynomial(EsoErrorMatrix(w)));
      ExpectCoefficientsNear(CharacteristicPolynomial(M), want, 1e-12);
    }
  }
}

TEST(JointErrorSystem, SimulatedResponseMatchesTheDerivation) {
  // Plant y_ddot = v + tau with constant tau, control v = r_ddot + K (R_d - X_hat) - tau_hat and a
  // Gao ESO (r = 0). Integrating plant + observer directly must give the same error trajectory as
  // the joint matrix of eq. 42 (tau_dot = 0).
  const double kp = 3.5, kd = 3.83, w = 4.0, tau = 0.7, dt = 1e-4;
  const Eigen::Vector3d L = EsoGains(w);
  Eigen::Vector2d x(0.3, -0.2);      // y, y_dot
  Eigen::Vector3d z(0.0, 0.1, 0.0);  // y_hat, y_dot_hat, tau_hat
  Eigen::Matrix<double, 5, 1> joint;
  joint << -x(0), -x(1), x(0) - z(0), x(1) - z(1), tau - z(2);
  const Eigen::Matrix<double, 5, 5> M = JointErrorMatrix(kp, kd, w);
  auto plant_rhs = [&](const Eigen::Vector2d& xs, const Eigen::Vector3d& zs, Eigen::Vector2d& dx,
                       Eigen::Vector3d& dz) {
    const double v = kp * (0.0 - zs(0)) + kd * (0.0 - zs(1)) - zs(2);
    dx << xs(1), v + tau;
    const double eo = xs(0) - zs(0);
    dz << zs(1) + L(0) * eo, zs(2) + v + L(1) * eo, L(2) * eo;
  };
  for (int i = 0; i < 20000; ++i) {  // 2 s, RK4 on both
    Eigen::Vector2d k1x, k2x, k3x, k4x;
    Eigen::Vector3d k1z, k2z, k3z, k4z;
    plant_rhs(x, z, k1x, k1z);
    plant_rhs(x + 0.5 * dt * k1x, z + 0.5 * dt * k1z, k2x, k2z);
    plant_rhs(x + 0.5 * dt * k2x, z + 0.5 * dt * k2z, k3x, k3z);
    plant_rhs(x + dt * k3x, z + dt * k3z, k4x, k4z);
    x += dt / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    z += dt / 6.0 * (k1z + 2 * k2z + 2 * k3z + k4z);
    const Eigen::Matrix<double, 5, 1> j1 = M * joint;
    const Eigen::Matrix<double, 5, 1> j2 = M * (joint + 0.5 * dt * j1);
    const Eigen::Matrix<double, 5, 1> j3 = M * (joint + 0.5 * dt * j2);
    const Eigen::Matrix<double, 5, 1> j4 = M * (joint + dt * j3);
    joint += dt / 6.0 * (j1 + 2 * j2 + 2 * j3 + j4);
  }
  Eigen::Matrix<double, 5, 1> direct;
  direct << -x(0), -x(1), x(0) - z(0), x(1) - z(1), tau - z(2);
  EXPECT_LT((direct - joint).norm(), 1e-10);
  EXPECT_GT(joint.norm(), 1e-3);  // still a non-trivial state after 2 s
}

}  // namespace
}  // namespace rotorlab::laws
