// D1 "paper random" (spec §13, §2.5): onset, mean, held-noise statistics, the closed-form variance
// of the filtered noise, hold timing, seeding and stream independence.

#include "rotorlab/disturbance/paper_random_disturbance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_util.h"

namespace rotorlab {
namespace {

using disturbance_test::ApplyOnce;
using disturbance_test::HoverState;
using disturbance_test::RunSteps;

constexpr double kDt = 0.001;

QuadrotorParams Plant() {
  QuadrotorParams plant = PaperAirframe();
  plant.mass_kg = 3.1;  // not the default, so a wrong mass source shows
  plant.inertia_kgm2 = Vec3(0.07, 0.08, 0.13);
  return plant;
}

PaperRandomDisturbance Make(const PaperRandomParams& p, std::uint64_t seed = 1, int index = 0) {
  PaperRandomDisturbance d(p, Plant(), index);
  d.Reset(seed);
  return d;
}

std::vector<Vec3> Forces(const std::vector<ExternalEffects>& effects) {
  std::vector<Vec3> out;
  for (const auto& e : effects) out.push_back(e.force_W);
  return out;
}

TEST(PaperRandom, NothingBeforeOnset) {
  PaperRandomParams p;  // onset 25 s
  auto d = Make(p);
  const auto effects = RunSteps(d, 0, 25000, kDt, HoverState());
  for (const auto& e : effects) {
    ASSERT_EQ(e.force_W, Vec3::Zero());
    ASSERT_EQ(e.torque_B, Vec3::Zero());
  }
  // t = 25000 * 0.001 is the onset step; the filter starts at zero, so the first value is the mean
  // plus one filter increment (1 - exp(-dt/tau)) of the held sample: within 0.01 sigma of m mu.
  const ExternalEffects first = ApplyOnce(d, 25000 * kDt, kDt, HoverState());
  const double m = Plant().mass_kg;
  EXPECT_NEAR((first.force_W - m * p.mean_mps2).norm(), 0.0, 0.05 * m * p.sigma_mps2);
  EXPECT_GT((first.force_W - m * p.mean_mps2).norm(), 0.0);
}

TEST(PaperRandom, NoiseFreeIsAStepToMassTimesMean) {
  PaperRandomParams p;
  p.sigma_mps2 = 0.0;
  p.yaw_mean_radps2 = 0.2;
  p.start_s = 1.0;
  auto d = Make(p);
  const QuadrotorParams plant = Plant();
  const auto effects = RunSteps(d, 0, 3000, kDt, HoverState());
  for (size_t n = 0; n < effects.size(); ++n) {
    if (n < 1000) {
      ASSERT_EQ(effects[n].force_W, Vec3::Zero()) << n;
    } else {
      // F = m a with the plant's nominal mass, tau_z = J_psi mu_psi.
      ASSERT_NEAR((effects[n].force_W - plant.mass_kg * p.mean_mps2).norm(), 0.0, 1e-12) << n;
      ASSERT_NEAR(effects[n].torque_B.z(), plant.inertia_kgm2.z() * 0.2, 1e-15);
      ASSERT_EQ(effects[n].torque_B.x(), 0.0);
      ASSERT_EQ(effects[n].torque_B.y(), 0.0);
    }
  }
}

TEST(PaperRandom, ForceIsMassTimesMeanPlusFilteredNoise) {
  PaperRandomParams p = PaperRandomYaw();
  p.yaw_sigma_radps2 = 0.3;
  p.start_s = 0.0;
  auto d = Make(p);
  const QuadrotorParams plant = Plant();
  for (int n = 0; n < 2000; ++n) {
    const ExternalEffects e = ApplyOnce(d, n * kDt, kDt, HoverState());
    const Vec4& nf = d.filtered_noise();
    ASSERT_NEAR((e.force_W - plant.mass_kg * (p.mean_mps2 + nf.head<3>())).norm(), 0.0, 1e-12);
    ASSERT_NEAR(e.torque_B.z(), plant.inertia_kgm2.z() * (0.2 + nf[3]), 1e-14);
  }
}

// tau = 0: the applied acceleration is the held sample itself. Check the hold schedule (a new value
// exactly every 100 steps at dt = 1 ms, from onset), the sample mean and the sample variance.
TEST(PaperRandom, HeldSamplesFollowTheHoldAndHaveVarianceSigmaSquared) {
  PaperRandomParams p;
  p.start_s = 25.0;
  p.filter_tau_s = 0.0;
  auto d = Make(p, 7);
  const double m = Plant().mass_kg;
  const long long onset = 25000;
  const long long steps = 100000;  // 100 s: 1000 holds
  std::vector<Vec3> held;
  Vec3 previous = Vec3::Zero();
  for (long long n = onset; n < onset + steps; ++n) {
    const Vec3 a = ApplyOnce(d, n * kDt, kDt, HoverState()).force_W / m;
    if ((n - onset) % 100 == 0) {
      ASSERT_TRUE(((a - previous).array() != 0.0).all()) << "no new sample at step " << n;
      held.push_back(a);
    } else {
      ASSERT_EQ(a, previous) << "value changed inside a hold at step " << n;
    }
    previous = a;
  }
  ASSERT_EQ(held.size(), 1000u);
  // Longer run at dt = 10 ms for the statistics (20000 samples per axis).
  auto d2 = Make(p, 8);
  held.clear();
  for (long long n = 2500; n < 2500 + 200000; n += 1) {
    const Vec3 a = ApplyOnce(d2, n * 0.01, 0.01, HoverState()).force_W / m;
    if ((n - 2500) % 10 == 0) held.push_back(a);
  }
  Vec3 mean = Vec3::Zero();
  for (const auto& a : held) mean += a;
  mean /= static_cast<double>(held.size());
  Vec3 var = Vec3::Zero();
  for (const auto& a : held) var += (a - mean).cwiseAbs2();
  var /= static_cast<double>(held.size() - 1);
  const double s2 = p.sigma_mps2 * p.sigma_mps2;
  for (int c = 0; c < 3; ++c) {
    // Standard error of the mean: sigma / sqrt(20000) = 0.0028; of the variance: 1% of sigma^2.
    EXPECT_NEAR(mean[c], p.mean_mps2[c], 0.012) << c;
    EXPECT_NEAR(var[c], s2, 0.05 * s2) << c;
  }
  // Axes independent.
  double cov_xy = 0.0;
  for (const auto& a : held) cov_xy += (a.x() - mean.x()) * (a.y() - mean.y());
  cov_xy /= static_cast<double>(held.size() - 1);
  EXPECT_NEAR(cov_xy / s2, 0.0, 0.05);
}

// The k-th held sample belongs to the time t_d + k hold_s, not to the k-th call: with tau = 0 the
// value at a given instant is the same whatever the step size.
TEST(PaperRandom, HeldSampleAtAnInstantDoesNotDependOnDt) {
  PaperRandomParams p;
  p.start_s = 0.5;
  p.filter_tau_s = 0.0;
  auto fine = Make(p, 3);
  auto coarse = Make(p, 3);
  for (long long n = 0; n < 300; ++n) {  // 3 s at 10 ms
    const Vec3 f_coarse = ApplyOnce(coarse, n * 0.01, 0.01, HoverState()).force_W;
    Vec3 f_fine;
    for (int k = 0; k < 10; ++k) {
      const ExternalEffects e = ApplyOnce(fine, (10 * n + k) * kDt, kDt, HoverState());
      if (k == 0) f_fine = e.force_W;
    }
    ASSERT_EQ(f_coarse, f_fine) << n;
  }
}

// Closed form for the filtered noise. With a = exp(-dt/tau), N = hold/dt steps per hold and
// A = a^N, the stationary variance at hold boundaries is V_b = sigma^2 (1 - A)/(1 + A) and j steps
// into a hold (j = 1..N, the value after the j-th update) Var = a^(2j) V_b + (1 - a^j)^2 sigma^2.
// The sample variance over all steps is the mean of these.
TEST(PaperRandom, FilteredNoiseVarianceMatchesClosedForm) {
  PaperRandomParams p;
  p.start_s = 0.0;
  p.hold_s = 0.1;
  p.filter_tau_s = 0.3;
  const double dt = 0.01;
  const int hold_steps = 10;
  const double s2 = p.sigma_mps2 * p.sigma_mps2;
  const double a = std::exp(-dt / p.filter_tau_s);
  const double big_a = std::pow(a, hold_steps);
  const double v_b = s2 * (1.0 - big_a) / (1.0 + big_a);
  double expected = 0.0;
  for (int j = 1; j <= hold_steps; ++j) {
    expected += std::pow(a, 2 * j) * v_b + std::pow(1.0 - std::pow(a, j), 2) * s2;
  }
  expected /= hold_steps;
  ASSERT_LT(expected, 0.6 * s2);  // the filter does remove variance: the test is not vacuous

  auto d = Make(p, 11);
  const double m = Plant().mass_kg;
  const long long burn = 1000, steps = 400000;  // 10 s burn-in, 4000 s
  for (long long n = 0; n < burn; ++n) ApplyOnce(d, n * dt, dt, HoverState());
  Vec3 mean = Vec3::Zero(), sq = Vec3::Zero();
  for (long long n = burn; n < burn + steps; ++n) {
    const Vec3 noise = ApplyOnce(d, n * dt, dt, HoverState()).force_W / m - p.mean_mps2;
    mean += noise;
    sq += noise.cwiseAbs2();
  }
  mean /= static_cast<double>(steps);
  const Vec3 var = sq / static_cast<double>(steps) - mean.cwiseAbs2();
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(mean[c], 0.0, 0.02) << c;  // long-run mean of F/m is mu
    EXPECT_NEAR(var[c], expected, 0.07 * expected) << c;
  }
}

TEST(PaperRandom, SameSeedSameSequenceDifferentSeedOrIndexDifferent) {
  PaperRandomParams p;
  p.start_s = 0.0;
  auto a = Make(p, 42, 0);
  auto b = Make(p, 42, 0);
  auto c = Make(p, 43, 0);
  auto e = Make(p, 42, 1);
  const auto fa = Forces(RunSteps(a, 0, 1000, kDt, HoverState()));
  const auto fb = Forces(RunSteps(b, 0, 1000, kDt, HoverState()));
  const auto fc = Forces(RunSteps(c, 0, 1000, kDt, HoverState()));
  const auto fe = Forces(RunSteps(e, 0, 1000, kDt, HoverState()));
  EXPECT_EQ(fa, fb);
  EXPECT_NE(fa, fc);
  EXPECT_NE(fa, fe);
  for (size_t n = 1; n < fa.size(); ++n) ASSERT_NE(fa[n], fc[n]) << n;
}

TEST(PaperRandom, ResetRestartsTheSequence) {
  PaperRandomParams p;
  p.start_s = 0.2;
  auto d = Make(p, 5);
  const auto first = Forces(RunSteps(d, 0, 1500, kDt, HoverState()));
  d.Reset(5);
  const auto second = Forces(RunSteps(d, 0, 1500, kDt, HoverState()));
  EXPECT_EQ(first, second);
  d.Reset(6);
  const auto third = Forces(RunSteps(d, 0, 1500, kDt, HoverState()));
  EXPECT_NE(first, third);
}

TEST(PaperRandom, CloneContinuesIdentically) {
  PaperRandomParams p;
  p.start_s = 0.0;
  auto d = Make(p, 9);
  RunSteps(d, 0, 1234, kDt, HoverState());  // mid-hold, filter warmed up
  std::unique_ptr<Disturbance> copy = d.Clone();
  EXPECT_EQ(copy->name(), "paper_random");
  const auto original = Forces(RunSteps(d, 1234, 2000, kDt, HoverState()));
  const auto cloned = Forces(RunSteps(*copy, 1234, 2000, kDt, HoverState()));
  EXPECT_EQ(original, cloned);
}

TEST(PaperRandom, EnablingYawLeavesTheForceSequenceUnchanged) {
  PaperRandomParams plain;
  plain.start_s = 0.0;
  PaperRandomParams yaw = plain;
  yaw.yaw_mean_radps2 = 0.2;
  yaw.yaw_sigma_radps2 = 0.5;
  auto a = Make(plain, 21);
  auto b = Make(yaw, 21);
  const auto ea = RunSteps(a, 0, 3000, kDt, HoverState());
  const auto eb = RunSteps(b, 0, 3000, kDt, HoverState());
  EXPECT_EQ(Forces(ea), Forces(eb));
  // ...and the yaw torque does vary: the yaw noise is real.
  EXPECT_NE(eb.front().torque_B.z(), eb.back().torque_B.z());
  for (const auto& e : ea) ASSERT_EQ(e.torque_B, Vec3::Zero());
}

TEST(PaperRandom, SequenceDoesNotDependOnTheState) {
  PaperRandomParams p;
  p.start_s = 0.0;
  auto a = Make(p, 4);
  auto b = Make(p, 4);
  StateVector moving = StateVector::Constant(0.3);
  for (int n = 0; n < 2000; ++n) {
    Position(moving).x() = 0.01 * n;
    const ExternalEffects ea = ApplyOnce(a, n * kDt, kDt, HoverState());
    const ExternalEffects eb = ApplyOnce(b, n * kDt, kDt, moving);
    ASSERT_EQ(ea.force_W, eb.force_W) << n;
  }
}

TEST(PaperRandom, AddsToExistingEffects) {
  PaperRandomParams p;
  p.start_s = 0.0;
  p.sigma_mps2 = 0.0;
  auto d = Make(p);
  ExternalEffects e;
  e.force_W = Vec3(1.0, 2.0, 3.0);
  d.Apply(0.0, kDt, HoverState(), e);
  EXPECT_NEAR((e.force_W - (Vec3(1.0, 2.0, 3.0) + Plant().mass_kg * p.mean_mps2)).norm(), 0.0,
              1e-12);
}

TEST(PaperRandom, PresetsMatchSpec) {
  const PaperRandomParams d1;
  EXPECT_EQ(d1.mean_mps2, Vec3(0.5, -0.4, -0.6));
  EXPECT_EQ(d1.sigma_mps2, 0.4);
  EXPECT_EQ(d1.start_s, 25.0);
  EXPECT_EQ(d1.hold_s, 0.1);
  EXPECT_EQ(d1.filter_tau_s, 0.3);
  const PaperRandomParams strong = PaperRandomStrong();
  EXPECT_EQ(strong.mean_mps2, Vec3(1.5, -1.5, -2.0));
  EXPECT_EQ(strong.sigma_mps2, 1.0);
  EXPECT_EQ(strong.hold_s, d1.hold_s);
  const PaperRandomParams yaw = PaperRandomYaw();
  EXPECT_EQ(yaw.yaw_mean_radps2, 0.2);
  EXPECT_EQ(yaw.mean_mps2, d1.mean_mps2);
  EXPECT_TRUE(d1.Validate().empty());
  EXPECT_TRUE(strong.Validate().empty());
  EXPECT_TRUE(yaw.Validate().empty());
}

}  // namespace
}  // namespace rotorlab
