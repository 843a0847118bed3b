// SolveContinuousRiccati / SolveContinuousLyapunov: known answers, random systems (residual and
// stability), and the error cases (spec §8, T-C6).
#include "rotorlab/control/laws/riccati.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rotorlab/control/laws/linear_analysis.h"
#include "rotorlab/core/rng.h"

namespace rotorlab::laws {
namespace {

using Eigen::MatrixXd;

MatrixXd RandomMatrix(Rng& rng, int rows, int cols) {
  MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = rng.Gaussian();
  }
  return m;
}

MatrixXd Mat(int rows, int cols, std::initializer_list<double> values) {
  MatrixXd m(rows, cols);
  auto it = values.begin();
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = *it++;
  }
  return m;
}

// The message of the std::invalid_argument the call throws ("" if it throws nothing or another
// type).
template <class F>
std::string InvalidArgumentMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (...) {
    return "(other exception)";
  }
  return "";
}

TEST(Riccati, DoubleIntegratorKnownAnswer) {
  // A = [[0,1],[0,0]], B = [0;1], Q = I, R = 1: P = [[sqrt3, 1], [1, sqrt3]], K = [1, sqrt3].
  const MatrixXd A = Mat(2, 2, {0, 1, 0, 0});
  const MatrixXd B = Mat(2, 1, {0, 1});
  const RiccatiSolution s =
      SolveContinuousRiccati(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
  const double r3 = std::sqrt(3.0);
  EXPECT_NEAR(s.P(0, 0), r3, 1e-13);
  EXPECT_NEAR(s.P(0, 1), 1.0, 1e-13);
  EXPECT_NEAR(s.P(1, 0), 1.0, 1e-13);
  EXPECT_NEAR(s.P(1, 1), r3, 1e-13);
  EXPECT_NEAR(s.K(0, 0), 1.0, 1e-13);
  EXPECT_NEAR(s.K(0, 1), r3, 1e-13);
  EXPECT_LT(s.relative_residual, 1e-14);
  // Closed loop s^2 + sqrt3 s + 1.
  ASSERT_EQ(s.closed_loop_eigenvalues.size(), 2);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.closed_loop_eigenvalues(i).real(), -r3 / 2.0, 1e-12);
    EXPECT_NEAR(std::abs(s.closed_loop_eigenvalues(i).imag()), 0.5, 1e-12);
  }
}

TEST(Riccati, ScalarKnownAnswer) {
  // 2 a p - b^2 p^2 / r + q = 0  =>  p = r (a + sqrt(a^2 + b^2 q / r)) / b^2.
  for (double a : {-2.0, 0.0, 1.5}) {
    const double b = 2.0, q = 3.0, r = 0.5;
    const double p = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
    const RiccatiSolution s =
        SolveContinuousRiccati(Mat(1, 1, {a}), Mat(1, 1, {b}), Mat(1, 1, {q}), Mat(1, 1, {r}));
    EXPECT_NEAR(s.P(0, 0), p, 1e-13 * p) << "a = " << a;
    EXPECT_NEAR(s.K(0, 0), b * p / r, 1e-12) << "a = " << a;
    EXPECT_NEAR(s.closed_loop_eigenvalues(0).real(), -std::sqrt(a * a + b * b * q / r), 1e-12);
  }
}

TEST(Riccati, RandomStabilisableSystemsHaveSmallResidualAndHurwitzClosedLoop) {
  Rng rng(20240603);
  int solved = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 12;
    const int m = 1 + static_cast<int>(rng.NextU64() % static_cast<std::uint64_t>(n));
    const int p = 1 + static_cast<int>(rng.NextU64() % static_cast<std::uint64_t>(n));
    const MatrixXd A = RandomMatrix(rng, n, n);
    const MatrixXd B = RandomMatrix(rng, n, m);
    const MatrixXd C = RandomMatrix(rng, p, n);
    const MatrixXd Q = C.transpose() * C + 1e-3 * MatrixXd::Identity(n, n);
    const MatrixXd M = RandomMatrix(rng, m, m);
    const MatrixXd R = M.transpose() * M + 0.1 * MatrixXd::Identity(m, m);
    SCOPED_TRACE(testing::Message() << "trial " << trial << ": n = " << n << ", m = " << m);

    const RiccatiSolution s = SolveContinuousRiccati(A, B, Q, R);
    EXPECT_LT(s.relative_residual, 1e-9);
    // Recomputed independently of the solver's own bookkeeping.
    EXPECT_LT(RiccatiRelativeResidual(A, B, Q, R, s.P), 1e-9);
    EXPECT_LT((s.P - s.P.transpose()).norm(), 1e-12 * s.P.norm());
    // Q > 0, so the stabilising P is positive definite.
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(s.P).eigenvalues().minCoeff(), 0.0);
    EXPECT_LT((s.K - R.llt().solve(B.transpose() * s.P)).norm(), 1e-9 * (1.0 + s.K.norm()));
    const Eigen::VectorXcd eig = Poles(A - B * s.K);  // Eigen's EigenSolver
    EXPECT_LT(eig.real().maxCoeff(), 0.0);
    ++solved;
  }
  EXPECT_EQ(solved, 60);
}

TEST(Riccati, StableUncontrollableModeIsAccepted) {
  // Mode 1 (eigenvalue -1) is not reachable but stable: stabilisable, and P11 solves its Lyapunov
  // equation -2 p11 + 1 = 0 after decoupling.
  const MatrixXd A = Mat(2, 2, {-1, 0, 0, 1});
  const MatrixXd B = Mat(2, 1, {0, 1});
  const RiccatiSolution s =
      SolveContinuousRiccati(A, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1));
  EXPECT_NEAR(s.P(0, 0), 0.5, 1e-12);
  EXPECT_NEAR(s.P(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(s.P(1, 1), 1.0 + std::sqrt(2.0), 1e-12);
  EXPECT_LT(s.relative_residual, 1e-12);
}

TEST(Riccati, RejectsDimensionMismatch) {
  const MatrixXd A = MatrixXd::Zero(3, 3);
  const MatrixXd B = MatrixXd::Ones(3, 1);
  const MatrixXd Q = MatrixXd::Identity(3, 3);
  const MatrixXd R = MatrixXd::Identity(1, 1);
  EXPECT_NE(InvalidArgumentMessage([&] {
              SolveContinuousRiccati(MatrixXd::Zero(3, 2), B, Q, R);
            }).find("A must be square"),
            std::string::npos);
  EXPECT_NE(InvalidArgumentMessage([&] {
              SolveContinuousRiccati(A, MatrixXd::Ones(2, 1), Q, R);
            }).find("B must have as many rows as A"),
            std::string::npos);
  EXPECT_NE(InvalidArgumentMessage([&] {
              SolveContinuousRiccati(A, B, MatrixXd::Identity(2, 2), R);
            }).find("Q must have the size of A"),
            std::string::npos);
  EXPECT_NE(InvalidArgumentMessage([&] {
              SolveContinuousRiccati(A, B, Q, MatrixXd::Identity(2, 2));
            }).find("R must be square"),
            std::string::npos);
}

TEST(Riccati, RejectsBadWeights) {
  const MatrixXd A = Mat(2, 2, {0, 1, 0, 0});
  const MatrixXd B = Mat(2, 1, {0, 1});
  const MatrixXd I2 = MatrixXd::Identity(2, 2);
  EXPECT_NE(InvalidArgumentMessage([&] {
              SolveContinuousRiccati(A, B, I2, Mat(1, 1, {0.0}));
            }).find("R must be positive definite"),
            std::string::npos);
  EXPECT_NE(InvalidArgumentMessage([&] {
              SolveContinuousRiccati(A, B, I2, Mat(1, 1, {-1.0}));
            }).find("R must be positive definite"),
            std::string::npos);
  EXPECT_NE(InvalidArgumentMessage([&] {
              SolveContinuousRiccati(A, B, Mat(2, 2, {1, 0.5, 0, 1}), Mat(1, 1, {1}));
            }).find("Q must be symmetric"),
            std::string::npos);
  EXPECT_NE(InvalidArgumentMessage([&] {
              SolveContinuousRiccati(A, B, Mat(2, 2, {1, 0, 0, -1}), Mat(1, 1, {1}));
            }).find("Q must be positive semidefinite"),
            std::string::npos);
  EXPECT_NE(InvalidArgumentMessage([&] {
              SolveContinuousRiccati(A, B, I2, Mat(1, 1, {std::nan("")}));
            }).find("finite"),
            std::string::npos);
}

TEST(Riccati, RejectsNonStabilisableSystem) {
  // The eigenvalue 2 cannot be moved by B = e1.
  const std::string msg = InvalidArgumentMessage([] {
    SolveContinuousRiccati(Mat(2, 2, {1, 0, 0, 2}), Mat(2, 1, {1, 0}), MatrixXd::Identity(2, 2),
                           MatrixXd::Identity(1, 1));
  });
  EXPECT_NE(msg.find("not stabilisable"), std::string::npos) << msg;
}

TEST(Riccati, RejectsModesOnTheImaginaryAxis) {
  // Double integrator with no weight on position: the mode at 0 is unobservable through Q.
  const MatrixXd A = Mat(2, 2, {0, 1, 0, 0});
  const MatrixXd B = Mat(2, 1, {0, 1});
  std::string msg = InvalidArgumentMessage([&] {
    SolveContinuousRiccati(A, B, Mat(2, 2, {0, 0, 0, 1}), MatrixXd::Identity(1, 1));
  });
  EXPECT_NE(msg.find("imaginary axis"), std::string::npos) << msg;
  // An undamped oscillator that B cannot reach: eigenvalues +-j.
  msg = InvalidArgumentMessage([] {
    SolveContinuousRiccati(Mat(2, 2, {0, 1, -1, 0}), Mat(2, 1, {0, 0}), MatrixXd::Identity(2, 2),
                           MatrixXd::Identity(1, 1));
  });
  EXPECT_NE(msg.find("imaginary axis"), std::string::npos) << msg;
  // Scalar integrator, no state weight.
  msg = InvalidArgumentMessage([] {
    SolveContinuousRiccati(Mat(1, 1, {0}), Mat(1, 1, {1}), Mat(1, 1, {0}), Mat(1, 1, {1}));
  });
  EXPECT_NE(msg.find("imaginary axis"), std::string::npos) << msg;
}

TEST(Lyapunov, RandomHurwitzSystems) {
  Rng rng(7);
  for (int n = 1; n <= 12; ++n) {
    MatrixXd A = RandomMatrix(rng, n, n);
    const double shift = Poles(A).real().maxCoeff() + 0.5;
    A -= shift * MatrixXd::Identity(n, n);
    const MatrixXd M = RandomMatrix(rng, n, n);
    for (const MatrixXd& C : {MatrixXd(M.transpose() * M), M}) {
      const MatrixXd X = SolveContinuousLyapunov(A, C);
      const MatrixXd res = A.transpose() * X + X * A + C;
      EXPECT_LT(res.norm(), 1e-11 * (C.norm() + 2.0 * (A.transpose() * X).norm())) << "n = " << n;
    }
  }
}

TEST(Lyapunov, ScalarAndSingularCases) {
  // 2 a x + c = 0.
  EXPECT_NEAR(SolveContinuousLyapunov(Mat(1, 1, {-2.0}), Mat(1, 1, {3.0}))(0, 0), 0.75, 1e-15);
  // Eigenvalues +-j: lambda + conj(lambda) = 0, no unique solution.
  EXPECT_THROW(SolveContinuousLyapunov(Mat(2, 2, {0, 1, -1, 0}), MatrixXd::Identity(2, 2)),
               std::invalid_argument);
  EXPECT_THROW(SolveContinuousLyapunov(MatrixXd::Zero(2, 3), MatrixXd::Identity(2, 2)),
               std::invalid_argument);
}

}  // namespace
}  // namespace rotorlab::laws
