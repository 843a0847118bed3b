// The LQR sliding-surface design (spec §8, T-C6) and the "lqr" controller: the paper's 6x6 CARE
// against the per-channel closed form, the q <-> lambda relations, the controller's contract
// (signs, hover, DO cancellation, outer-rate hold, clone) and a closed-loop helix run.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "rotorlab/control/laws/linear_analysis.h"
#include "rotorlab/control/laws/lqr_design.h"
#include "rotorlab/control/laws/riccati.h"
#include "rotorlab/control/lqr_controller.h"
#include "rotorlab/core/rng.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

using Eigen::MatrixXd;

constexpr double kQ11 = 2720.7;  // spec §8 / §16.1 defaults
constexpr double kQ55 = 14.75;

TEST(LqrDesign, PaperAttitudeModelMatchesEq20) {
  const QuadrotorParams model = PaperAirframe();
  const laws::AttitudeInputMatrix B = laws::AttitudeDesignB(model);
  // E10: l/J_phi, l/J_theta, 1/J_psi = 3.834, 3.834, 8.333.
  EXPECT_NEAR(B(1, 0), 3.834, 5e-4);
  EXPECT_NEAR(B(3, 1), 3.834, 5e-4);
  EXPECT_NEAR(B(5, 2), 8.333, 5e-4);
  EXPECT_EQ(B.cwiseAbs().sum(), B(1, 0) + B(3, 1) + B(5, 2));
  const laws::AttitudeStateMatrix A = laws::AttitudeDesignA();
  EXPECT_EQ(A.sum(), 3.0);
  EXPECT_EQ(A(0, 1) + A(2, 3) + A(4, 5), 3.0);
}

TEST(LqrDesign, PaperSixBySixCareMatchesTheClosedFormPerChannel) {
  const QuadrotorParams model = PaperAirframe();
  const Vec3 q(kQ11, kQ11, kQ55);
  const laws::AttitudeLqrDesign d = laws::DesignAttitudeLqr(model, q);
  EXPECT_LT(d.solution.relative_residual, 1e-9);
  EXPECT_LT(laws::RiccatiRelativeResidual(d.A, d.B, d.Q, d.R, d.solution.P), 1e-9);

  const Vec3 b = laws::AttitudeInputGains(model);
  Eigen::Matrix<double, 6, 6> P_closed = Eigen::Matrix<double, 6, 6>::Zero();
  for (int c = 0; c < 3; ++c) {
    const laws::DoubleIntegratorLqr cf = laws::DoubleIntegratorLqrClosedForm(b[c], q[c]);
    P_closed.block<2, 2>(2 * c, 2 * c) << cf.p11, cf.p12, cf.p12, cf.p22;
    EXPECT_NEAR(d.K(c, 2 * c), cf.k1, 1e-9 * cf.k1);
    EXPECT_NEAR(d.K(c, 2 * c + 1), cf.k2, 1e-9 * cf.k2);
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(d.solution.P(i, j), P_closed(i, j),
                  1e-9 * std::max(1.0, std::abs(P_closed(i, j))))
          << "P(" << i << ", " << j << ")";
    }
  }
  // The digits of spec §8.
  EXPECT_NEAR(d.K(0, 0), 52.16, 5e-3);
  EXPECT_NEAR(d.K(0, 1), 5.216, 5e-4);
  EXPECT_NEAR(d.K(1, 2), 52.16, 5e-3);
  EXPECT_NEAR(d.K(1, 3), 5.216, 5e-4);
  EXPECT_NEAR(d.K(2, 4), 3.84, 5e-3);
  EXPECT_NEAR(d.K(2, 5), 0.96, 5e-4);
  // No cross-channel gains.
  for (int c = 0; c < 3; ++c) {
    for (int j = 0; j < 6; ++j) {
      if (j / 2 != c) {
        EXPECT_NEAR(d.K(c, j), 0.0, 1e-9) << "K(" << c << ", " << j << ")";
      }
    }
  }
}

TEST(LqrDesign, PaperClosedLoopPolesAreLambdaTimesMinusOnePlusMinusJ) {
  const QuadrotorParams model = PaperAirframe();
  const laws::AttitudeLqrDesign d = laws::DesignAttitudeLqr(model, Vec3(kQ11, kQ11, kQ55));
  // -10 +- 10j (twice) and -4 +- 4j, to the digits of the rounded default weights.
  std::vector<std::complex<double>> expected = {{-10, 10},  {-10, -10}, {-10, 10},
                                                {-10, -10}, {-4, 4},    {-4, -4}};
  ASSERT_EQ(d.solution.closed_loop_eigenvalues.size(), 6);
  for (int i = 0; i < 6; ++i) {
    const std::complex<double> ev = d.solution.closed_loop_eigenvalues(i);
    auto it = std::min_element(expected.begin(), expected.end(), [&](auto a, auto b2) {
      return std::abs(a - ev) < std::abs(b2 - ev);
    });
    EXPECT_LT(std::abs(*it - ev), 1e-3) << ev;
    expected.erase(it);
  }
  // With the exact weights q = 4 lambda^4 / b^2 the characteristic polynomial of A - B K is
  // (s^2 + 20 s + 200)^2 (s^2 + 8 s + 32), coefficient by coefficient.
  const Vec3 q_exact = laws::AttitudeWeightsForSlopes(model, Vec3(10.0, 10.0, 4.0));
  const laws::AttitudeLqrDesign e = laws::DesignAttitudeLqr(model, q_exact);
  const Eigen::VectorXd poly = laws::CharacteristicPolynomial(e.A - e.B * e.K);
  const Eigen::VectorXd roll = laws::SecondOrderPolynomial(20.0, 200.0);
  const Eigen::VectorXd yaw = laws::SecondOrderPolynomial(8.0, 32.0);
  const Eigen::VectorXd want =
      laws::MultiplyPolynomials(laws::MultiplyPolynomials(roll, roll), yaw);
  ASSERT_EQ(poly.size(), want.size());
  for (int i = 0; i < want.size(); ++i) EXPECT_NEAR(poly(i), want(i), 1e-9 * want(i)) << i;
}

TEST(LqrDesign, SlopeIsTheGainRatio) {
  // T-C6: lambda = K1/K2 = (b^2 q / 4)^(1/4), for the CARE's K as well as the closed form.
  const QuadrotorParams model = PaperAirframe();
  const Vec3 q(kQ11, 500.0, kQ55);
  const laws::AttitudeLqrDesign d = laws::DesignAttitudeLqr(model, q);
  const Vec3 b = laws::AttitudeInputGains(model);
  for (int c = 0; c < 3; ++c) {
    const double lambda = laws::SlidingSlopeFromLqrWeight(b[c], q[c]);
    EXPECT_NEAR(d.slopes[c], lambda, 1e-10 * lambda);
    const laws::DoubleIntegratorLqr cf = laws::DoubleIntegratorLqrClosedForm(b[c], q[c]);
    EXPECT_NEAR(cf.k1 / cf.k2, lambda, 1e-13 * lambda);
    // K1 = 2 lambda^2 / b, K2 = 2 lambda / b.
    EXPECT_NEAR(cf.k1, 2.0 * lambda * lambda / b[c], 1e-12 * cf.k1);
    EXPECT_NEAR(cf.k2, 2.0 * lambda / b[c], 1e-12 * cf.k2);
  }
  EXPECT_NEAR(d.slopes[0], 10.0, 1e-4);
  EXPECT_NEAR(d.slopes[2], 4.0, 1e-3);  // q55 = 14.75 is rounded: lambda = 4.0003
}

TEST(LqrDesign, WidelyDifferentWeightsPerChannelAreSolvedAccurately) {
  // The whole attitude_q range that LqrParams accepts, in one problem: each channel's slope still
  // matches its closed form (the CARE decouples, so one channel must not spoil another).
  const QuadrotorParams model = PaperAirframe();
  const Vec3 q(1e9, 1e-3, 14.75);
  const laws::AttitudeLqrDesign d = laws::DesignAttitudeLqr(model, q);
  EXPECT_LT(d.solution.relative_residual, 1e-9);
  const Vec3 b = laws::AttitudeInputGains(model);
  for (int c = 0; c < 3; ++c) {
    const laws::DoubleIntegratorLqr cf = laws::DoubleIntegratorLqrClosedForm(b[c], q[c]);
    EXPECT_NEAR(d.K(c, 2 * c), cf.k1, 1e-8 * cf.k1) << c;
    EXPECT_NEAR(d.K(c, 2 * c + 1), cf.k2, 1e-8 * cf.k2) << c;
  }
}

TEST(LqrDesign, WeightSlopeRoundTripIsExact) {
  Rng rng(11);
  for (int i = 0; i < 200; ++i) {
    const double b = std::exp(rng.Uniform(-3.0, 3.0));
    const double q = std::exp(rng.Uniform(-5.0, 10.0));
    const double lambda = std::exp(rng.Uniform(-3.0, 3.0));
    const double q_back = laws::LqrWeightFromSlidingSlope(b, laws::SlidingSlopeFromLqrWeight(b, q));
    const double l_back =
        laws::SlidingSlopeFromLqrWeight(b, laws::LqrWeightFromSlidingSlope(b, lambda));
    EXPECT_NEAR(q_back, q, 1e-12 * q);
    EXPECT_NEAR(l_back, lambda, 1e-12 * lambda);
  }
}

TEST(LqrDesign, DefaultEquivalentsOfTheSlidingSlopes) {
  const Vec3 b = laws::AttitudeInputGains(PaperAirframe());
  EXPECT_NEAR(laws::LqrWeightFromSlidingSlope(b[0], 10.0), 2720.7, 0.05);
  EXPECT_NEAR(laws::LqrWeightFromSlidingSlope(b[1], 10.0), 2720.7, 0.05);
  EXPECT_NEAR(laws::LqrWeightFromSlidingSlope(b[2], 4.0), 14.75, 0.005);
  EXPECT_NEAR(laws::LqrWeightFromSlidingSlope(1.0, 0.8), 1.638, 5e-4);
  EXPECT_DOUBLE_EQ(laws::LqrWeightFromSlidingSlope(1.0, 1.0), 4.0);
}

TEST(LqrDesign, ClosedFormWithRateWeightAndInputWeightMatchesTheCare) {
  Rng rng(5);
  Eigen::Matrix2d A;
  A << 0, 1, 0, 0;
  for (int i = 0; i < 20; ++i) {
    const double b = std::exp(rng.Uniform(-2.0, 2.0));
    const double q = std::exp(rng.Uniform(-3.0, 6.0));
    const double qd = i % 4 == 0 ? 0.0 : std::exp(rng.Uniform(-3.0, 3.0));
    const double r = std::exp(rng.Uniform(-2.0, 2.0));
    const laws::RiccatiSolution s = laws::SolveContinuousRiccati(
        A, Eigen::Vector2d(0.0, b), Eigen::Vector2d(q, qd).asDiagonal().toDenseMatrix(),
        MatrixXd::Constant(1, 1, r));
    const laws::DoubleIntegratorLqr cf = laws::DoubleIntegratorLqrClosedForm(b, q, qd, r);
    EXPECT_NEAR(s.P(0, 0), cf.p11, 1e-9 * cf.p11);
    EXPECT_NEAR(s.P(0, 1), cf.p12, 1e-9 * cf.p12);
    EXPECT_NEAR(s.P(1, 1), cf.p22, 1e-9 * cf.p22);
    EXPECT_NEAR(s.K(0, 0), cf.k1, 1e-9 * cf.k1);
    EXPECT_NEAR(s.K(0, 1), cf.k2, 1e-9 * cf.k2);
  }
}

// ---- LqrController ----

TEST(LqrParams, DefaultsAreValidAndBadValuesAreNamed) {
  EXPECT_TRUE(LqrParams{}.Validate().empty());
  LqrParams p;
  p.attitude_q[1] = 0.0;
  p.position_r[2] = -1.0;
  p.attitude_qd[0] = -0.1;
  p.max_tilt_rad = 2.0;
  const ValidationIssues issues = p.Validate();
  ASSERT_EQ(issues.size(), 4u);
  EXPECT_EQ(issues[0].key, "position_r[2]");
  EXPECT_EQ(issues[1].key, "attitude_q[1]");
  EXPECT_EQ(issues[2].key, "attitude_qd[0]");
  EXPECT_EQ(issues[3].key, "max_tilt_rad");
  EXPECT_NE(issues[1].reason.find("(0, 1000000000]"), std::string::npos) << issues[1].reason;
}

TEST(LqrController, GainsComeFromTheCare) {
  ControllerContext ctx;
  const LqrParams p;
  const LqrController c(p, ctx);
  for (int i = 0; i < 3; ++i) {
    const laws::DoubleIntegratorLqr cf = laws::DoubleIntegratorLqrClosedForm(
        1.0, p.position_q[i], p.position_qd[i], p.position_r[i]);
    EXPECT_NEAR(c.position_gain()(i, 0), cf.k1, 1e-10);
    EXPECT_NEAR(c.position_gain()(i, 1), cf.k2, 1e-10);
  }
  // x, y: lambda = 0.8 -> K = [2 lambda^2, 2 lambda] = [1.28, 1.6]; z: lambda = 1 -> [2, 2].
  EXPECT_NEAR(c.position_gain()(0, 0), 1.28, 1e-10);
  EXPECT_NEAR(c.position_gain()(0, 1), 1.6, 1e-10);
  EXPECT_NEAR(c.position_gain()(2, 0), 2.0, 1e-10);
  EXPECT_NEAR(c.position_gain()(2, 1), 2.0, 1e-10);
  const laws::AttitudeLqrDesign d = laws::DesignAttitudeLqr(ctx.model, p.attitude_q);
  EXPECT_LT((c.attitude_gain() - d.K).norm(), 1e-12);
}

TEST(LqrController, HoverGivesHoverThrustAndZeroTorque) {
  ControllerContext ctx;
  LqrController c(LqrParams{}, ctx);
  const Command cmd = c.Compute(ControlInput{});
  EXPECT_NEAR(cmd.thrust_N, ctx.model.hover_thrust_N(), 1e-12);
  EXPECT_EQ(cmd.tau_B, Vec3::Zero());
}

TEST(LqrController, ErrorSignsAreRight) {
  ControllerContext ctx;
  {
    // Reference ahead in +x and +y: pitch up (+theta tilts thrust to +x), roll negative (+phi
    // tilts toward -y), more thrust for a reference above.
    LqrController c(LqrParams{}, ctx);
    ControlInput in;
    in.ref.p_W = Vec3(0.5, 0.5, 0.5);
    const Command cmd = c.Compute(in);
    EXPECT_GT(c.attitude_setpoint().y(), 0.0);
    EXPECT_LT(c.attitude_setpoint().x(), 0.0);
    EXPECT_GT(cmd.thrust_N, ctx.model.hover_thrust_N());
    // The vehicle is still level, so the inner loop torques toward the setpoint.
    EXPECT_GT(cmd.tau_B.y(), 0.0);
    EXPECT_LT(cmd.tau_B.x(), 0.0);
  }
  {
    // Rolled, pitched and yawed positively at hover: every torque restores.
    LqrController c(LqrParams{}, ctx);
    ControlInput in;
    in.state.euler = Vec3(0.05, 0.05, 0.2);
    const Command cmd = c.Compute(in);
    EXPECT_LT(cmd.tau_B.x(), 0.0);
    EXPECT_LT(cmd.tau_B.y(), 0.0);
    EXPECT_LT(cmd.tau_B.z(), 0.0);
  }
}

TEST(LqrController, InnerLawIsMinusKTimesTheStateError) {
  // With the setpoint at zero (hover reference) and a small body rate, the torque is exactly
  // (l U2, l U3, U4) + w x J w with U_att = -K X.
  ControllerContext ctx;
  LqrController c(LqrParams{}, ctx);
  ControlInput in;
  in.state.w_B = Vec3(0.3, -0.2, 0.1);
  const Command cmd = c.Compute(in);
  Eigen::Matrix<double, 6, 1> X;
  X << 0.0, 0.3, 0.0, -0.2, 0.0, 0.1;  // eta_dot = w_B at eta = 0
  const Vec3 U = -c.attitude_gain() * X;
  const Vec3& J = ctx.model.inertia_kgm2;
  const double l = ctx.model.arm_length_m;
  const Vec3 want =
      Vec3(l * U.x(), l * U.y(), U.z()) + in.state.w_B.cross(J.cwiseProduct(in.state.w_B));
  EXPECT_LT((cmd.tau_B - want).norm(), 1e-12);
}

TEST(LqrController, DisturbanceEstimatesAreCancelled) {
  ControllerContext ctx;
  LqrController c(LqrParams{}, ctx);
  ControlInput in;
  in.dhat.translational = Vec3(0.0, 0.0, 1.0);
  in.dhat.rotational = Vec3(1.0, -2.0, 3.0);
  const Command cmd = c.Compute(in);
  EXPECT_NEAR(cmd.thrust_N, ctx.model.mass_kg * (ctx.model.gravity_mps2 - 1.0), 1e-12);
  // tau = -J d_hat at hover: the torque that cancels an angular-acceleration disturbance.
  EXPECT_LT((cmd.tau_B + ctx.model.inertia_kgm2.cwiseProduct(in.dhat.rotational)).norm(), 1e-12);
}

TEST(LqrController, YawAccelerationIsFedForward) {
  ControllerContext ctx;
  LqrController c(LqrParams{}, ctx);
  ControlInput in;
  in.ref.yaw_acc = 2.0;
  const Command cmd = c.Compute(in);
  EXPECT_NEAR(cmd.tau_B.z(), ctx.model.inertia_kgm2.z() * 2.0, 1e-12);
}

TEST(LqrController, TiltStaysBelowTheCapForAnyPositionError) {
  ControllerContext ctx;
  LqrParams p;
  p.max_tilt_rad = 0.3;
  LqrController c(p, ctx);
  ControlInput in;
  in.ref.p_W = Vec3(100.0, -50.0, 1.0);
  c.Compute(in);
  EXPECT_LE(std::abs(c.attitude_setpoint().x()), 0.3);
  EXPECT_LE(std::abs(c.attitude_setpoint().y()), 0.3);
}

TEST(LqrController, OuterLoopHoldsBetweenOuterTicksAndResetRestores) {
  ControllerContext ctx;
  LqrController c(LqrParams{}, ctx);
  ControlInput in;
  in.ref.p_W = Vec3(0.2, 0, 0);
  c.Compute(in);
  const Vec3 setpoint = c.attitude_setpoint();
  EXPECT_NE(setpoint, Vec3::Zero());
  in.outer_tick = false;
  in.ref.p_W = Vec3(-5, 0, 0);
  c.Compute(in);
  EXPECT_EQ(c.attitude_setpoint(), setpoint);
  c.Reset();
  EXPECT_EQ(c.attitude_setpoint(), Vec3::Zero());
}

TEST(LqrController, CloneIsIdentical) {
  ControllerContext ctx;
  LqrController c(LqrParams{}, ctx);
  ControlInput in;
  in.ref.p_W = Vec3(0.3, -0.1, 1.2);
  in.state.euler = Vec3(0.01, -0.02, 0.3);
  in.state.w_B = Vec3(0.1, 0.2, -0.1);
  c.Compute(in);
  const auto clone = c.Clone();
  EXPECT_EQ(clone->name(), "lqr");
  in.outer_tick = false;
  const Command a = c.Compute(in);
  const Command b = clone->Compute(in);
  EXPECT_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.tau_B, b.tau_B);
}

TEST(LqrController, InvalidWeightsThrowAtConstruction) {
  LqrParams p;
  p.position_q[0] = 0.0;
  EXPECT_THROW(LqrController(p, ControllerContext{}), std::invalid_argument);
}

TEST(LqrClosedLoop, TracksTheDefaultHelixWithTrueStates) {
  ScenarioParams s;
  s.estimation.state_source = StateSource::kTruth;
  s.name = "lqr-helix";
  s.horizon_s = 60.0;
  s.rates.log_hz = 100.0;
  LqrController controller(LqrParams{}, MakeControllerContext(s));
  SimLog log;
  const SimResult r = Simulate(s, controller, log);
  ASSERT_EQ(r.status.exit, SimExit::kCompleted);
  // Steady state over the last 10 s (no noise, no disturbance): RMS and peak position error.
  double sum_sq = 0.0, peak = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    if (log.at(i, LogColumn::kT) < 50.0) continue;
    const double ex = log.at(i, LogColumn::kXRef) - log.at(i, LogColumn::kX);
    const double ey = log.at(i, LogColumn::kYRef) - log.at(i, LogColumn::kY);
    const double ez = log.at(i, LogColumn::kZRef) - log.at(i, LogColumn::kZ);
    const double e2 = ex * ex + ey * ey + ez * ez;
    sum_sq += e2;
    peak = std::max(peak, std::sqrt(e2));
    ++n;
  }
  ASSERT_GT(n, 0u);
  const double rms = std::sqrt(sum_sq / static_cast<double>(n));
  RecordProperty("steady_state_rms_m", std::to_string(rms));
  EXPECT_LT(rms, 0.02);
  EXPECT_LT(peak, 0.02);
}

}  // namespace
}  // namespace rotorlab
