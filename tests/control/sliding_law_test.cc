// Per-channel sliding-mode law, reaching terms and phase-plane geometry (spec §7.1–§7.5, §17.2
// T-C1, T-C4).
#include "rotorlab/control/laws/sliding_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rotorlab/control/laws/attitude_errors.h"
#include "rotorlab/control/laws/phase_plane.h"
#include "rotorlab/core/rotation.h"
#include "rotorlab/dynamics/plant.h"

namespace rotorlab::laws {
namespace {

constexpr ReachingLaw kAllLaws[] = {ReachingLaw::kSign, ReachingLaw::kSaturation,
                                    ReachingLaw::kFuzzy2D, ReachingLaw::kSignedDistance};

SlidingChannelGains Gains(double lambda, double rho, double k, double phi_s, double beta_r) {
  return SlidingChannelGains{lambda, rho, k, phi_s, beta_r};
}

// ---- T-C1: ideal double integrator ÿ = u under the exact law with Ψ = sign(s) ----

struct ReachingCase {
  double y0, y_dot0;
};

class IdealDoubleIntegrator : public ::testing::TestWithParam<ReachingCase> {};

TEST_P(IdealDoubleIntegrator, ReachingLawHoldsAndReachingTimeMatchesClosedForm) {
  const SlidingChannelGains g = Gains(1.5, 2.0, 1.0, 0.3, 0.2);
  const ReachingOptions opt{ReachingLaw::kSign};
  const ChannelModel model{1.0, 0.0};
  // Reference r = A sin(Ω t), so the feed-forward r̈ is exercised.
  const double A = 0.5, W = 2.0;
  auto r = [&](double t) { return A * std::sin(W * t); };
  auto r_dot = [&](double t) { return A * W * std::cos(W * t); };
  auto r_ddot = [&](double t) { return -A * W * W * std::sin(W * t); };

  const double dt = 1e-5;
  double y = GetParam().y0, y_dot = GetParam().y_dot0;
  const double s0 = SlidingSurface(r(0) - y, r_dot(0) - y_dot, g.lambda);
  ASSERT_GT(std::abs(s0), 0.5);
  const double t_r = std::log(1.0 + g.rho * std::abs(s0) / g.k) / g.rho;

  double t_reach = -1.0, e_reach = 0.0;
  double max_rate_error = 0.0;
  double max_s_after = 0.0;
  const int steps = static_cast<int>(std::lround(4.0 / dt));
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    const ChannelResult c =
        ComputeSlidingChannel(opt, g, model, r(t) - y, r_dot(t) - y_dot, r_ddot(t), 0.0);
    // Exact integration of ÿ = u with u held over the step (zero-order hold).
    y += y_dot * dt + 0.5 * c.u * dt * dt;
    y_dot += c.u * dt;
    const double t1 = t + dt;
    const double s1 = SlidingSurface(r(t1) - y, r_dot(t1) - y_dot, g.lambda);
    if (t_reach < 0.0) {
      // ṡ = −ρ s − k sign(s), up to the O(dt) hold error.
      const double rate = (s1 - c.s) / dt;
      max_rate_error = std::max(max_rate_error, std::abs(rate - (-g.rho * c.s - g.k * c.psi)));
      if (s1 * c.s <= 0.0) {
        t_reach = t + dt * c.s / (c.s - s1);  // linear interpolation
        e_reach = r(t1) - y;
      }
    } else {
      max_s_after = std::max(max_s_after, std::abs(s1));
    }
  }
  ASSERT_GT(t_reach, 0.0) << "never reached s = 0";
  EXPECT_LT(max_rate_error, 1e-3);
  EXPECT_NEAR(t_reach, t_r, 0.01 * t_r);
  // Once on the surface it stays there (chattering of order k dt).
  EXPECT_LT(max_s_after, 10.0 * g.k * dt);
  // ... and e = r − y decays as e^{−λ t} on it.
  const double t_end = steps * dt;
  EXPECT_NEAR(r(t_end) - y, e_reach * std::exp(-g.lambda * (t_end - t_reach)),
              0.01 * std::abs(e_reach) + 1e-4);
}

INSTANTIATE_TEST_SUITE_P(InitialConditions, IdealDoubleIntegrator,
                         ::testing::Values(ReachingCase{2.0, 0.0}, ReachingCase{-1.0, -1.5},
                                           ReachingCase{0.0, 3.0}));

// ---- the law itself ----

TEST(SlidingLaw, ClosesTheChannelToTheReachingDynamics) {
  // With ÿ = f + b u + d and d̂ = d, ṡ = r̈ − ÿ + λė = −ρ s − k Ψ exactly, for every reaching law.
  const SlidingChannelGains g = Gains(10.0, 10.0, 3.0, 0.3, 0.2);
  const ChannelModel model{3.834, -0.7};
  const double d = 1.3;
  for (ReachingLaw law : kAllLaws) {
    for (double e : {-0.3, -0.01, 0.0, 0.02, 0.5}) {
      for (double e_dot : {-2.0, -0.05, 0.0, 0.1, 1.0}) {
        const double r_ddot = 0.4;
        const ChannelResult c =
            ComputeSlidingChannel(ReachingOptions{law}, g, model, e, e_dot, r_ddot, d);
        const double y_ddot = model.f + model.b * c.u + d;
        const double s_dot = r_ddot - y_ddot + g.lambda * e_dot;
        EXPECT_NEAR(s_dot, -g.rho * c.s - g.k * c.psi, 1e-12);
        EXPECT_EQ(c.s, e_dot + g.lambda * e);
      }
    }
  }
}

TEST(SlidingLaw, SignOfZeroIsZero) {
  EXPECT_EQ(SignReaching(0.0), 0.0);
  EXPECT_EQ(SignReaching(-0.0), 0.0);
  EXPECT_EQ(SignReaching(1e-300), 1.0);
  EXPECT_EQ(SignReaching(-1e-300), -1.0);
  // At the origin of the phase plane every reaching term is zero, so hover needs no switching.
  const SlidingChannelGains g = Gains(0.8, 1.0, 0.5, 0.3, 0.2);
  for (ReachingLaw law : kAllLaws) EXPECT_EQ(ReachingTerm(ReachingOptions{law}, 0.0, 0.0, g), 0.0);
}

TEST(SlidingLaw, ReachingTermsStayInUnitRangeAndHaveTheSignOfTheirInput) {
  const SlidingChannelGains g = Gains(4.0, 6.0, 1.0, 0.3, 0.2);
  for (ReachingLaw law : kAllLaws) {
    for (int i = -40; i <= 40; ++i) {
      for (int j = -40; j <= 40; ++j) {
        const double e = 0.05 * i * std::abs(i), e_dot = 0.1 * j * std::abs(j);
        const double psi = ReachingTerm(ReachingOptions{law}, e, e_dot, g);
        ASSERT_LE(std::abs(psi), 1.0 + 1e-15);
        // Odd: the reaching term of −Q is minus that of Q.
        ASSERT_NEAR(ReachingTerm(ReachingOptions{law}, -e, -e_dot, g), -psi, 1e-12);
      }
    }
  }
  // Far from the sliding line each term is saturated in the direction of s (β_r = 0: no L_o term).
  const SlidingChannelGains g0 = Gains(4.0, 6.0, 1.0, 0.3, 0.0);
  for (ReachingLaw law : kAllLaws) {
    EXPECT_NEAR(ReachingTerm(ReachingOptions{law}, 1.0, 2.0, g0), 1.0, 1e-12);
    EXPECT_NEAR(ReachingTerm(ReachingOptions{law}, -1.0, -2.0, g0), -1.0, 1e-12);
  }
}

TEST(SlidingLaw, SaturationIsLinearInsideTheBoundaryLayer) {
  EXPECT_DOUBLE_EQ(SaturationReaching(0.15, 0.3), 0.5);
  EXPECT_DOUBLE_EQ(SaturationReaching(-0.3, 0.3), -1.0);
  EXPECT_DOUBLE_EQ(SaturationReaching(7.0, 0.3), 1.0);
  EXPECT_DOUBLE_EQ(SaturationReaching(-7.0, 0.3), -1.0);
}

TEST(SlidingLaw, NormalisationMatchesSpecGains) {
  // ξ_sn = 0.6 s/φ_s and ξ_o = 0.6 β (e − λė)/φ_s before clipping, β = β_r/λ.
  const SlidingChannelGains g = Gains(0.8, 1.0, 0.5, 0.3, 0.2);
  const double e = 0.03, e_dot = -0.01;
  const NormalizedDistances xi = NormalizeDistances(e, e_dot, g);
  EXPECT_NEAR(xi.xi_sn, 0.6 * (e_dot + g.lambda * e) / g.phi_s, 1e-15);
  EXPECT_NEAR(xi.xi_o, 0.6 * (g.beta_r / g.lambda) * (e - g.lambda * e_dot) / g.phi_s, 1e-15);
  const NormalizedDistances big = NormalizeDistances(100.0, -300.0, g);
  EXPECT_EQ(big.xi_sn, -0.6);
  EXPECT_EQ(big.xi_o, 0.6);
}

TEST(SlidingLaw, FuzzyTermsAreSatLikeInTheSmallRegion) {
  // Where |ξ_sn + ξ_o| ≤ 0.2, FLC2 (product) = FLC1 = ξ_sn + ξ_o, so Ψ = (ξ_sn + ξ_o)/0.6 = σ/φ_s
  // with σ = s + β(e − λė): a saturation law on the rotated line; with β_r = 0 exactly sat(s/φ_s).
  for (double beta_r : {0.0, 0.2}) {
    const SlidingChannelGains g = Gains(10.0, 10.0, 3.0, 0.3, beta_r);
    for (int i = -5; i <= 5; ++i) {
      for (int j = -5; j <= 5; ++j) {
        const double e = 0.001 * i, e_dot = 0.006 * j;
        const NormalizedDistances xi = NormalizeDistances(e, e_dot, g);
        if (std::abs(xi.xi_sn + xi.xi_o) > 0.2) continue;
        const double sigma =
            SlidingSurface(e, e_dot, g.lambda) + (beta_r / g.lambda) * (e - g.lambda * e_dot);
        // (The exact identity is a property of product inference, §7.3.)
        EXPECT_NEAR(ReachingTerm(ReachingOptions{ReachingLaw::kFuzzy2D}, e, e_dot, g),
                    sigma / g.phi_s, 1e-12);
        EXPECT_NEAR(ReachingTerm(ReachingOptions{ReachingLaw::kSignedDistance}, e, e_dot, g),
                    sigma / g.phi_s, 1e-12);
        if (beta_r == 0.0) {
          EXPECT_NEAR(ReachingTerm(ReachingOptions{ReachingLaw::kFuzzy2D}, e, e_dot, g),
                      ReachingTerm(ReachingOptions{ReachingLaw::kSaturation}, e, e_dot, g), 1e-12);
        }
      }
    }
  }
}

// The fuzzy reaching terms with their gain-only factors precomputed (ReachingScales, issue 8) give
// the bits of the definition: phase-plane distances, the §7.2 scaling and fuzzy::SignedDistance.
TEST(SlidingLaw, PrecomputedScalesGiveTheBitsOfTheDefinition) {
  for (const SlidingChannelGains& g :
       {Gains(10.0, 10.0, 3.0, 0.3, 0.2), Gains(0.8, 1.0, 0.5, 0.3, 0.2),
        Gains(3.7, 2.0, 1.5, 0.11, 0.0), Gains(1.3, 1.5, 0.5, 0.7, 1.9)}) {
    for (const double alpha : {1.0, 0.35, 2.5}) {
      for (ReachingLaw law : kAllLaws) {
        const ReachingOptions opt{law, fuzzy::TNorm::kProduct, alpha};
        const ReachingScales scales = CalcReachingScales(opt, g);
        for (int i = -12; i <= 12; ++i) {
          for (int j = -12; j <= 12; ++j) {
            const double e = 0.013 * i * std::abs(i), e_dot = -0.047 * j * std::abs(j) + 0.003;
            const VectorialDistances d = CalcVectorialDistances(e, e_dot, g.lambda);
            const double g_sn = 0.6 * std::sqrt(1.0 + g.lambda * g.lambda) / g.phi_s;
            const double g_o = (g.beta_r / g.lambda) * g_sn;
            const NormalizedDistances xi{std::clamp(g_sn * d.l_sn, -0.6, 0.6),
                                         std::clamp(g_o * d.l_o, -0.6, 0.6)};
            const NormalizedDistances fast = NormalizeDistances(e, e_dot, g, scales);
            ASSERT_EQ(fast.xi_sn, xi.xi_sn);
            ASSERT_EQ(fast.xi_o, xi.xi_o);
            double psi = ReachingTerm(ReachingOptions{law}, e, e_dot, g);
            if (law == ReachingLaw::kFuzzy2D) psi = Fuzzy2dReaching(xi, opt.t_norm);
            if (law == ReachingLaw::kSignedDistance) psi = SignedDistanceReaching(xi, alpha);
            ASSERT_EQ(ReachingTerm(opt, e, e_dot, g, scales), psi);
            const ChannelModel model{2.5, -0.3};
            const ChannelResult a =
                ComputeSlidingChannel(opt, g, scales, model, e, e_dot, 0.4, 0.1);
            const ChannelResult b = ComputeSlidingChannel(opt, g, model, e, e_dot, 0.4, 0.1);
            ASSERT_EQ(a.u, b.u);
            ASSERT_EQ(a.psi, psi);
          }
        }
      }
    }
  }
}

TEST(SlidingLaw, LinearisedSdfGainsMatchSpecTable) {
  // §7.5: inside the boundary layer u = r̈ + K_d ė + K_p e with
  // K_d = λ + ρ + k/φ_s − kβλ/φ_s, K_p = λρ + λk/φ_s + kβ/φ_s (roll: 28, 200.2; x: 3.13, 2.55).
  struct Row {
    SlidingChannelGains g;
    double kd, kp;
  };
  const Row rows[] = {{Gains(10, 10, 3, 0.3, 0.2), 28.0, 200.2},
                      {Gains(4, 6, 1, 0.3, 0.2), 12.6667, 37.5},
                      {Gains(0.8, 1, 0.5, 0.3, 0.2), 3.1333, 2.55},
                      {Gains(1, 1.5, 0.5, 0.3, 0.2), 3.8333, 3.5}};
  for (const Row& row : rows) {
    const ReachingOptions opt{ReachingLaw::kSignedDistance};
    const ChannelModel unit{1.0, 0.0};
    const double h = 1e-4;
    const double u0 = ComputeSlidingChannel(opt, row.g, unit, 0, 0, 0, 0).u;
    const double kp = (ComputeSlidingChannel(opt, row.g, unit, h, 0, 0, 0).u - u0) / h;
    const double kd = (ComputeSlidingChannel(opt, row.g, unit, 0, h, 0, 0).u - u0) / h;
    EXPECT_NEAR(kd, row.kd, 1e-3);
    EXPECT_NEAR(kp, row.kp, 1e-3);
  }
}

// The attitude errors from a shared AttitudeTrig (the controllers compute it once per tick for
// W(eta) and the thrust compensation) give the bits of eta' = EulerRateMatrix(eta) w.
TEST(AttitudeErrors, SharedTrigonometryGivesTheEulerRateMatrixBits) {
  const FilteredCommand roll{0.1, -0.2, 0.3}, pitch{-0.05, 0.4, -1.0};
  Reference ref;
  ref.yaw = 3.1;
  ref.yaw_rate = 0.2;
  const Vec3 coupling(-0.3, 0.3, 0.01);
  for (double phi : {-0.9, -0.1, 0.0, 0.35}) {
    for (double theta : {-1.2, 0.0, 0.6}) {
      for (double psi : {-3.1, 0.5, 3.13}) {
        const Vec3 euler(phi, theta, psi), w_B(0.4, -1.1, 0.25);
        const AttitudeTrig trig = CalcAttitudeTrig(euler);
        const Vec3 eta_dot = EulerRateMatrix(euler) * w_B;
        const AttitudeChannelErrors a =
            CalcAttitudeChannelErrors(euler, trig, w_B, roll, pitch, ref, coupling);
        const AttitudeChannelErrors b =
            CalcAttitudeChannelErrors(euler, w_B, roll, pitch, ref, coupling);
        EXPECT_EQ(a.e_dot, Vec3(Vec3(roll.x_dot, pitch.x_dot, ref.yaw_rate) - eta_dot));
        EXPECT_EQ(a.f, Vec3(coupling.x() * eta_dot.y() * eta_dot.z(),
                            coupling.y() * eta_dot.x() * eta_dot.z(),
                            coupling.z() * eta_dot.x() * eta_dot.y()));
        EXPECT_EQ(a.e, b.e);
        EXPECT_EQ(a.e_dot, b.e_dot);
        EXPECT_EQ(trig.cf, std::cos(phi));
        EXPECT_EQ(trig.ct, std::cos(theta));
      }
    }
  }
}

// The Euler-rate coupling of the attitude channels: the design model's J⁻¹(−ω × Jω) with the
// Euler rates in the body-rate slot (dynamics/plant.h), zero unless two rates are non-zero, and of
// the sign of (J_θ − J_ψ) θ̇ψ̇ etc.
TEST(AttitudeChannelModel, CouplingIsTheDesignModelsGyroscopicTerm) {
  const QuadrotorParams params;
  const Vec3& J = params.inertia_kgm2;
  const Vec3 a = CalcEulerCouplingCoefficients(J);
  EXPECT_EQ(a, Vec3((J.y() - J.z()) / J.x(), (J.z() - J.x()) / J.y(), (J.x() - J.y()) / J.z()));
  // The default airframe is symmetric (J_φ = J_θ < J_ψ): a1 = −a2 < 0, a3 = 0.
  EXPECT_LT(a.x(), 0.0);
  EXPECT_EQ(a.y(), -a.x());
  EXPECT_EQ(a.z(), 0.0);
  for (const Vec3& eta_dot : {Vec3(1.3, 0, 0), Vec3(0, -0.7, 0), Vec3(0, 0, 2.0)}) {
    EXPECT_EQ(CalcEulerCoupling(a, eta_dot), Vec3::Zero());
  }
  const Vec3 f = CalcEulerCoupling(Vec3(2.0, -3.0, 0.5), Vec3(0.5, 0.25, -4.0));
  EXPECT_EQ(f, Vec3(2.0 * 0.25 * -4.0, -3.0 * 0.5 * -4.0, 0.5 * 0.5 * 0.25));

  const QuadrotorPlant design(params, PlantOptions{PlantModel::kDesign, false});
  StateVector x = design.HoverState();
  const Vec3 eta_dot(0.4, -0.9, 1.7);
  BodyRate(x) = eta_dot;
  PlantInput hover;
  hover.rotor_speed_cmd = RotorSpeed(x);
  const Vec3 w_dot = BodyRate(design.CalcDerivatives(x, hover));
  const Vec3 coupling = CalcEulerCoupling(a, eta_dot);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(coupling[i], w_dot[i], 1e-14);
}

TEST(AttitudeChannelModel, InputGainsAndTorquesAreTheAirframes) {
  QuadrotorParams params;
  params.inertia_kgm2 = Vec3(0.02, 0.03, 0.05);
  params.arm_length_m = 0.2;
  const Vec3& J = params.inertia_kgm2;
  const double l = params.arm_length_m;
  const AttitudeChannelModel m = CalcAttitudeChannelModel(params);
  EXPECT_EQ(m.b, Vec3(l / J.x(), l / J.y(), 1.0 / J.z()));
  EXPECT_EQ(m.b, AttitudeInputGains(params));
  EXPECT_EQ(m.coupling, CalcEulerCouplingCoefficients(J));
  EXPECT_EQ(m.arm_length_m, l);
  const Vec3 u(1.5, -2.0, 0.3);  // U2, U3, U4
  const Vec3 tau = m.BodyTorque(u);
  EXPECT_EQ(tau, Vec3(l * 1.5, l * -2.0, 0.3));
  // b u is the angular acceleration J⁻¹ τ the torque gives.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.b[i] * u[i], tau[i] / J[i], 1e-13);
}

// AttitudeInnerLoop is the two command filters followed by CalcAttitudeChannelErrors, bit for bit,
// and Reset() returns it to its constructed state.
TEST(AttitudeInnerLoop, IsTheFiltersThenTheChannelErrors) {
  const AttitudeChannelModel model = CalcAttitudeChannelModel(PaperAirframe());
  AttitudeInnerLoop loop(20.0, 1.0, model);
  CommandFilter roll(20.0, 1.0), pitch(20.0, 1.0);
  Reference ref;
  ref.yaw = 0.3;
  ref.yaw_rate = -0.1;
  ref.yaw_acc = 0.02;
  const double h = 0.002;
  const auto run = [&](AttitudeInnerLoop& l) {
    for (int k = 0; k < 50; ++k) {
      const Vec3 euler(0.01 * k, -0.02, 0.3 + 0.001 * k), w_B(0.2, -0.1, 0.05 * k);
      const double phi_d = 0.1, theta_d = -0.05 * (k % 7);
      const AttitudeChannelErrors got =
          l.Step(phi_d, theta_d, euler, CalcAttitudeTrig(euler), w_B, ref, h);
      const FilteredCommand r = roll.Step(phi_d, h), p = pitch.Step(theta_d, h);
      const AttitudeChannelErrors want =
          CalcAttitudeChannelErrors(euler, w_B, r, p, ref, model.coupling);
      ASSERT_EQ(got.e, want.e);
      ASSERT_EQ(got.e_dot, want.e_dot);
      ASSERT_EQ(got.r_ddot, want.r_ddot);
      ASSERT_EQ(got.f, want.f);
      ASSERT_EQ(l.roll_command().x, r.x);
      ASSERT_EQ(l.pitch_command().x_ddot, p.x_ddot);
    }
  };
  run(loop);
  loop.Reset();
  roll.Reset();
  pitch.Reset();
  EXPECT_EQ(loop.roll_command().x_dot, 0.0);
  run(loop);

  // At rest on a level, zero-yaw reference every error is zero.
  AttitudeInnerLoop rest(20.0, 1.0, model);
  const AttitudeChannelErrors e = rest.Step(0.0, 0.0, Vec3::Zero(), CalcAttitudeTrig(Vec3::Zero()),
                                            Vec3::Zero(), Reference{}, h);
  EXPECT_EQ(e.e, Vec3::Zero());
  EXPECT_EQ(e.e_dot, Vec3::Zero());
  EXPECT_EQ(e.f, Vec3::Zero());
}

// ---- T-C4: vectorial distances ----

TEST(PhasePlane, DistancesAreARotationOfTheErrorPoint) {
  for (double lambda : {0.3, 0.8, 1.0, 4.0, 10.0}) {
    for (int i = -6; i <= 6; ++i) {
      for (int j = -6; j <= 6; ++j) {
        const double e = 0.37 * i, e_dot = -0.91 * j + 0.05;
        const VectorialDistances d = CalcVectorialDistances(e, e_dot, lambda);
        const double n2 = e * e + e_dot * e_dot;
        EXPECT_NEAR(d.l_sn * d.l_sn + d.l_o * d.l_o, n2, 1e-12 * (1.0 + n2));
        EXPECT_NEAR(d.l_sn, SlidingSurface(e, e_dot, lambda) / std::sqrt(1 + lambda * lambda),
                    1e-14 * (1.0 + std::sqrt(n2)));
      }
    }
  }
}

TEST(PhasePlane, AlongLineCoordinateHasTheSignOfTheErrorOnTheSlidingLine) {
  for (double lambda : {0.5, 1.0, 10.0}) {
    for (double e : {-3.0, -0.2, -1e-6, 1e-6, 0.4, 2.5}) {
      const double e_dot = -lambda * e;  // s = 0
      const VectorialDistances d = CalcVectorialDistances(e, e_dot, lambda);
      EXPECT_NEAR(d.l_sn, 0.0, 1e-15);
      EXPECT_EQ(std::signbit(d.l_o), std::signbit(e));
      EXPECT_NEAR(d.l_o, e * std::sqrt(1 + lambda * lambda), 1e-12 * std::abs(e));
    }
  }
}

}  // namespace
}  // namespace rotorlab::laws
