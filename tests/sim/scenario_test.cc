#include "rotorlab/sim/scenario.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rotorlab/control/pid_params.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/disturbance/disturbance_params.h"
#include "rotorlab/sim/gain_check.h"

namespace rotorlab {
namespace {

bool HasKey(const ValidationIssues& issues, const std::string& key) {
  for (const auto& i : issues) {
    if (i.key == key) return true;
  }
  return false;
}

TEST(ScenarioParams, DefaultsAreValid) {
  const ScenarioParams s;
  const auto issues = s.Validate();
  for (const auto& i : issues) ADD_FAILURE() << FormatIssue(i);
  EXPECT_EQ(s.rates.inner_every(), 2);
  EXPECT_EQ(s.rates.outer_every(), 10);
  EXPECT_EQ(s.rates.gps_every(), 100);
  EXPECT_EQ(s.rates.log_every(), 1);
}

TEST(ScenarioParams, RatesMustDivide) {
  ScenarioParams s;
  s.rates.inner_hz = 300.0;  // 1000/300 is not an integer
  EXPECT_TRUE(HasKey(s.Validate(), "rates.inner_hz"));
  s = ScenarioParams{};
  s.rates.outer_hz = 150.0;  // 500/150 is not an integer
  EXPECT_TRUE(HasKey(s.Validate(), "rates.outer_hz"));
  s = ScenarioParams{};
  s.rates.log_hz = 100.0;
  EXPECT_TRUE(s.Validate().empty());
  EXPECT_EQ(s.rates.log_every(), 10);
}

TEST(ScenarioParams, SectionsArePrefixed) {
  ScenarioParams s;
  s.airframe.mass_kg = -1.0;
  s.horizon_s = 0.0;
  s.disturbances.push_back(RotorLossParams{5, 0.8, 50.0});
  const auto issues = s.Validate();
  EXPECT_TRUE(HasKey(issues, "airframe.mass_kg"));
  EXPECT_TRUE(HasKey(issues, "horizon_s"));
  EXPECT_TRUE(HasKey(issues, "disturbances[0].rotor"));
}

TEST(ScenarioParams, PidThrustLimitsMustBracketTheHoverThrust) {
  ScenarioParams s;
  s.controller = PidParams{};
  EXPECT_TRUE(s.Validate().empty());
  s.airframe = HummingbirdAirframe();  // thrust-to-weight 10: the default floor 0.12 is too high
  EXPECT_TRUE(HasKey(s.Validate(), "controller.min_thrust_frac"));
  PidParams pid;
  pid.min_thrust_frac = 0.02;
  s.controller = pid;
  EXPECT_TRUE(s.Validate().empty());
  s.airframe = PaperAirframe();
  pid.min_thrust_frac = 0.0;
  pid.max_thrust_frac = 0.4;  // 0.4 x 4 x m g / 2 < m g
  s.controller = pid;
  EXPECT_TRUE(HasKey(s.Validate(), "controller.max_thrust_frac"));
}

TEST(ScenarioParams, NewSectionsAreValidatedWithTheirPrefix) {
  ScenarioParams s;
  s.ground_effect.ground_height_m = std::nan("");
  s.battery.capacity_mAh = 0.0;
  s.airframe.rotor_radius_m = -1.0;
  const ValidationIssues issues = s.Validate();
  EXPECT_TRUE(HasKey(issues, "ground_effect.ground_height_m"));
  EXPECT_TRUE(HasKey(issues, "battery.capacity_mAh"));
  EXPECT_TRUE(HasKey(issues, "airframe.rotor_radius_m"));
}

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

ScenarioParams SlidingOnD1(ReachingLaw law) {
  ScenarioParams s;
  SlidingModeParams c;
  c.reaching = law;
  s.controller = c;
  s.disturbances = {PaperRandomParams{}};
  return s;
}

TEST(SwitchingGain, D1BoundIsMeanPlusThreeSigmaPerAxis) {
  ScenarioParams s = SlidingOnD1(ReachingLaw::kSign);
  const std::vector<GainShortfall> g = SwitchingGainShortfalls(s);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].gain_key, "controller.x.k");
  EXPECT_DOUBLE_EQ(g[0].bound, 0.5 + 3 * 0.4);
  EXPECT_DOUBLE_EQ(g[1].bound, 0.4 + 3 * 0.4);
  EXPECT_DOUBLE_EQ(g[2].bound, 0.6 + 3 * 0.4);
  EXPECT_DOUBLE_EQ(g[2].gain, 0.5);
  EXPECT_FALSE(g[0].observer);  // smc's preset: no observer
  EXPECT_NE(FormatShortfall(g[0]).find("1.7 m/s^2"), std::string::npos);
  // A gain at the bound is no shortfall; the observer is reported when one runs.
  auto& c = s.controller.Get<SlidingModeParams>();
  c.x.k = 1.8;
  s.estimation.observer.kind = ObserverChoice::kEso;
  const std::vector<GainShortfall> h = SwitchingGainShortfalls(s);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0].channel, "y");
  EXPECT_TRUE(h[0].observer);
}

TEST(SwitchingGain, OtherDisturbancesAndControllers) {
  ScenarioParams s = SlidingOnD1(ReachingLaw::kSignedDistance);
  s.disturbances = {PayloadParams{}};
  const std::vector<GainShortfall> payload = SwitchingGainShortfalls(s);
  // g dm / (m + dm) = 9.81 x 0.2 / 2.95 = 0.665 > 0.5 in z only.
  ASSERT_EQ(payload.size(), 1u);
  EXPECT_EQ(payload[0].channel, "z");
  EXPECT_NEAR(payload[0].bound, 9.81 * 0.2 / 2.95, 1e-12);
  s.disturbances.clear();
  EXPECT_TRUE(SwitchingGainShortfalls(s).empty());  // no disturbance, no bound
  s.disturbances = {PaperRandomParams{}};
  s.controller = PidParams{};
  EXPECT_TRUE(SwitchingGainShortfalls(s).empty());  // no switching gain
}

}  // namespace
}  // namespace rotorlab
