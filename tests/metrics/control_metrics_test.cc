// T-X1 for M2 and M3 (spec §14, §17.4), plus the saturation fraction and the maximum tilt.

#include "rotorlab/metrics/control_metrics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "metrics_test_util.h"
#include "rotorlab/core/types.h"

namespace rotorlab {
namespace {

using testing::MakeLog;

constexpr std::array<LogColumn, 4> kRotors = {LogColumn::kOmega1, LogColumn::kOmega2,
                                              LogColumn::kOmega3, LogColumn::kOmega4};

// Table 3 of the paper (spec §2.1).
AirframeConstants Paper() {
  return {2.75, 9.81, 0.0221, 0.00748};
}

double HoverSpeed(const AirframeConstants& a) {
  return std::sqrt(a.mass_kg * a.gravity_mps2 / (4.0 * a.thrust_coeff));
}

TEST(Chattering, FiftyHertzRippleGivesTheClosedForm) {
  const double omega0 = 400.0, amp = 8.0;
  const SimLog log = MakeLog(2.0, 1000.0, [&](double t, SimLog& l) {
    for (LogColumn c : kRotors) l.Set(c, omega0 + amp * std::sin(2.0 * kPi * 50.0 * t));
  });
  const auto ch = ComputeChattering(log, MetricOptions{});
  ASSERT_TRUE(ch);
  EXPECT_NEAR(*ch, 100.0 * amp / (std::sqrt(2.0) * omega0), 1e-9);
}

TEST(Chattering, MeansOverRotorsAndWorksAtAnotherRate) {
  const std::array<double, 4> omega0 = {400.0, 410.0, 390.0, 420.0};
  const std::array<double, 4> amp = {8.0, 4.0, 0.0, 6.0};
  const std::array<double, 4> phase = {0.0, 0.3, 1.0, 2.0};
  double mean_sq = 0.0, mean_speed = 0.0;
  for (int i = 0; i < 4; ++i) {
    mean_sq += 0.25 * amp[i] * amp[i] / 2.0;
    mean_speed += 0.25 * omega0[i];
  }
  for (const double rate : {1000.0, 500.0}) {
    const SimLog log = MakeLog(1.5, rate, [&](double t, SimLog& l) {
      for (int i = 0; i < 4; ++i) {
        l.Set(kRotors[i], omega0[i] + amp[i] * std::sin(2.0 * kPi * 50.0 * t + phase[i]));
      }
    });
    const auto ch = ComputeChattering(log, MetricOptions{});
    ASSERT_TRUE(ch) << rate;
    EXPECT_NEAR(*ch, 100.0 * std::sqrt(mean_sq) / mean_speed, 1e-9) << rate;
  }
}

TEST(Chattering, SlowTrendsAreNotChattering) {
  const SimLog log = MakeLog(3.0, 1000.0, [](double t, SimLog& l) {
    for (LogColumn c : kRotors) l.Set(c, 400.0 + 30.0 * t);
  });
  EXPECT_NEAR(*ComputeChattering(log, MetricOptions{}), 0.0, 1e-9);
}

TEST(Chattering, UndefinedWhenTheWindowIsTooShortOrSpeedsZero) {
  const MetricOptions opt;
  EXPECT_FALSE(ComputeChattering(SimLog(4), opt));
  EXPECT_FALSE(ComputeChattering(MakeLog(0.0, 1000.0), opt));
  const SimLog log = MakeLog(1.0, 1000.0, [](double, SimLog& l) {
    for (LogColumn c : kRotors) l.Set(c, 400.0);
  });
  EXPECT_FALSE(ComputeChattering(log, opt, {0.0, 0.15}));  // shorter than T_w
  EXPECT_FALSE(ComputeChattering(log, opt, {3.0, 4.0}));
  EXPECT_FALSE(ComputeChattering(MakeLog(1.0, 1000.0), opt));  // zero mean speed
}

TEST(InputRipple, RmsRippleOverTheScaleAndTotalVariation) {
  const AirframeConstants a = Paper();
  const double mg = a.mass_kg * a.gravity_mps2;
  const SimLog log = MakeLog(1.0, 1000.0, [&](double t, SimLog& l) {
    l.Set(LogColumn::kU1, mg + 0.5 * std::sin(2.0 * kPi * 50.0 * t));
    l.Set(LogColumn::kU2, 0.3 * std::sin(2.0 * kPi * 10.0 * t));  // 100 samples a period
    l.Set(LogColumn::kU4, 0.01 * std::sin(2.0 * kPi * 50.0 * t));
  });
  const auto scales = DefaultRippleScales(a);
  EXPECT_DOUBLE_EQ(scales[0], mg);
  EXPECT_DOUBLE_EQ(scales[3], a.drag_coeff / a.thrust_coeff * mg);
  const PerInput ripple = ComputeInputRipple(log, scales, MetricOptions{});
  ASSERT_TRUE(ripple[0] && ripple[3]);
  EXPECT_NEAR(*ripple[0], 100.0 * 0.5 / std::sqrt(2.0) / mg, 1e-9);
  EXPECT_NEAR(*ripple[2], 0.0, 1e-12);
  EXPECT_NEAR(*ripple[3], 100.0 * 0.01 / std::sqrt(2.0) / scales[3], 1e-9);
  EXPECT_FALSE(ComputeInputRipple(log, {mg, 0.0, mg, mg}, MetricOptions{})[1]);

  // A sampled sinusoid that hits its peaks travels 4 A per period.
  const PerInput tv = ComputeTotalVariation(log);
  ASSERT_TRUE(tv[1]);
  EXPECT_NEAR(*tv[1], 4.0 * 0.3 * 10.0, 1e-9);
  EXPECT_NEAR(*tv[0], 4.0 * 0.5 * 50.0, 1e-9);
  EXPECT_DOUBLE_EQ(*tv[2], 0.0);
  EXPECT_FALSE(ComputeTotalVariation(MakeLog(0.0, 1000.0))[0]);
}

TEST(ControlEnergy, SteadyHoverIsTheIdeal) {
  const AirframeConstants a = Paper();
  const double wh = HoverSpeed(a), T = 2.0;
  const SimLog log = MakeLog(T, 1000.0, [&](double, SimLog& l) {
    for (LogColumn c : kRotors) l.Set(c, wh);
    l.Set(LogColumn::kU1, a.mass_kg * a.gravity_mps2);
  });
  const auto e = ComputeControlEnergy(log, a);
  ASSERT_TRUE(e);
  const double energy = 4.0 * a.drag_coeff * wh * wh * wh * T;
  EXPECT_NEAR(e->energy_J / energy, 1.0, 1e-12);
  EXPECT_NEAR(e->reference_energy_J / energy, 1.0, 1e-12);
  ASSERT_TRUE(e->excess_pct);
  EXPECT_NEAR(*e->excess_pct, 0.0, 1e-9);
  const double mg = a.mass_kg * a.gravity_mps2;
  EXPECT_NEAR(*ComputeInputSquareIntegral(log), mg * mg * T, 1e-9);
}

TEST(ControlEnergy, ExcessOfFasterRotorsAndReferenceAcceleration) {
  const AirframeConstants a = Paper();
  const double wh = HoverSpeed(a), T = 1.0;
  const Vec3 acc(3.0, 0.0, -2.0);
  const SimLog log = MakeLog(T, 1000.0, [&](double, SimLog& l) {
    for (LogColumn c : kRotors) l.Set(c, 1.1 * wh);
    l.Set(LogColumn::kU2, 1.0);
    l.Set(LogColumn::kU4, 0.5);
  });
  EXPECT_NEAR(*ComputeControlEnergy(log, a)->excess_pct, 100.0 * (1.1 * 1.1 * 1.1 - 1.0), 1e-9);
  EXPECT_NEAR(*ComputeInputSquareIntegral(log), (1.0 + 0.25) * T, 1e-12);

  const SimLog accel = MakeLog(T, 1000.0, [&](double, SimLog& l) {
    l.Set(LogColumn::kAxRef, acc.x());
    l.Set(LogColumn::kAyRef, acc.y());
    l.Set(LogColumn::kAzRef, acc.z());
  });
  const double thrust = a.mass_kg * (acc + Vec3(0.0, 0.0, a.gravity_mps2)).norm();
  const double reference = 4.0 * a.drag_coeff * std::pow(thrust / (4.0 * a.thrust_coeff), 1.5) * T;
  const auto e = ComputeControlEnergy(accel, a);
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->reference_energy_J / reference, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(e->energy_J, 0.0);
  EXPECT_NEAR(*e->excess_pct, -100.0, 1e-9);
}

TEST(ControlEnergy, UndefinedForInvalidAirframeOrShortWindow) {
  const SimLog log = MakeLog(1.0, 1000.0);
  EXPECT_FALSE(ComputeControlEnergy(log, AirframeConstants{}));  // zero mass and coefficients
  EXPECT_FALSE(ComputeControlEnergy(MakeLog(0.0, 1000.0), Paper()));
  EXPECT_FALSE(ComputeControlEnergy(log, Paper(), {2.0, 3.0}));
  EXPECT_FALSE(ComputeInputSquareIntegral(MakeLog(0.0, 1000.0)));
  // Zero reference (free fall commanded): the excess is undefined, the energies are not.
  const SimLog fall =
      MakeLog(1.0, 1000.0, [](double, SimLog& l) { l.Set(LogColumn::kAzRef, -9.81); });
  const auto e = ComputeControlEnergy(fall, Paper());
  ASSERT_TRUE(e);
  EXPECT_FALSE(e->excess_pct);
}

TEST(SaturationAndTilt, PerRowFractionAndMaximumTilt) {
  const SimLog log = MakeLog(1.0, 1000.0, [](double t, SimLog& l) {
    l.Set(LogColumn::kSaturated, t < 0.25 - 1e-9 ? 1.0 : 0.0);  // rows 0..249
    if (std::abs(t - 0.5) < 1e-9) {
      l.Set(LogColumn::kPhi, 0.3);
      l.Set(LogColumn::kTheta, -0.4);
    }
  });
  EXPECT_NEAR(*ComputeSaturationFraction(log), 250.0 / 1001.0, 1e-15);
  EXPECT_NEAR(*ComputeMaxTilt(log), std::acos(std::cos(0.3) * std::cos(0.4)), 1e-15);
  EXPECT_DOUBLE_EQ(*ComputeMaxTilt(log, {0.6, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(*ComputeSaturationFraction(log, {0.5, 1.0}), 0.0);
  EXPECT_FALSE(ComputeSaturationFraction(SimLog(3)));
  EXPECT_FALSE(ComputeMaxTilt(log, {2.0, 3.0}));
}

}  // namespace
}  // namespace rotorlab
