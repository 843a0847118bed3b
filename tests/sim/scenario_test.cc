#include "rotorlab/sim/scenario.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rotorlab
