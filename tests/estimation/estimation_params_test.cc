// Params of the estimator and observers: defaults of spec §16.1, name tables, validation keys.
#include "rotorlab/estimation/estimation_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rotorlab {
namespace {

bool HasKey(const ValidationIssues& issues, std::string_view key) {
  for (const auto& i : issues) {
    if (i.key == key) return true;
  }
  return false;
}

TEST(EstimationParams, DefaultsAreTheSpecsAndValid) {
  const PositionEstimatorParams pe;
  EXPECT_TRUE(pe.Validate().empty());
  EXPECT_DOUBLE_EQ(pe.accel_noise_intensity(), 0.1 * 0.1);  // q_a = (2 * 0.05)^2
  EXPECT_EQ(pe.gps_sigma_m, Vec3(0.10, 0.10, 0.15));
  EXPECT_EQ(pe.input, AccelerationInput::kAccelerometer);
  EXPECT_FALSE(pe.estimate_accel_bias);
  const ObserverParams ob;
  EXPECT_TRUE(ob.Validate().empty());
  EXPECT_EQ(ob.kind, ObserverKind::kEso);
  EXPECT_EQ(ob.position_bandwidth_radps, 4.0);
  EXPECT_EQ(ob.attitude_bandwidth_radps, 30.0);
  EXPECT_EQ(ob.accel_filter_radps, 5.0);
  EXPECT_EQ(ob.discretisation, EsoDiscretisation::kEuler);
  // 4 * 0.01 = 0.04 and 30 * 0.002 = 0.06 (spec §10.1).
  EXPECT_TRUE(ValidateObserverRates(ob, 0.01, 0.002).empty());
}

TEST(EstimationParams, NameTablesRoundTrip) {
  for (const auto& [name, value] : kObserverKindNames) {
    EXPECT_EQ(ObserverKindName(value), name);
    EXPECT_EQ(ParseObserverKind(name), value);
  }
  for (const auto& [name, value] : kEsoDiscretisationNames) {
    EXPECT_EQ(EsoDiscretisationName(value), name);
    EXPECT_EQ(ParseEsoDiscretisation(name), value);
  }
  for (const auto& [name, value] : kAccelerationInputNames) {
    EXPECT_EQ(AccelerationInputName(value), name);
    EXPECT_EQ(ParseAccelerationInput(name), value);
  }
  EXPECT_EQ(ParseObserverKind("ESO"), std::nullopt);
  EXPECT_EQ(ParseObserverKind("variant_b"), std::nullopt);
  EXPECT_EQ(ObserverKindName(ObserverKind::kAcceleration), "acceleration");
}

TEST(EstimationParams, PositionEstimatorRejectsNanAndNegative) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* key;
    void (*set)(PositionEstimatorParams&, double);
    double value;
  };
  const Case cases[] = {
      {"accel_sigma_mps2", [](PositionEstimatorParams& p, double v) { p.accel_sigma_mps2 = v; },
       nan},
      {"accel_sigma_mps2", [](PositionEstimatorParams& p, double v) { p.accel_sigma_mps2 = v; },
       0.0},
      {"accel_noise_scale", [](PositionEstimatorParams& p, double v) { p.accel_noise_scale = v; },
       -2.0},
      {"gps_sigma_m[2]", [](PositionEstimatorParams& p, double v) { p.gps_sigma_m.z() = v; }, nan},
      {"gps_sigma_m[0]", [](PositionEstimatorParams& p, double v) { p.gps_sigma_m.x() = v; }, -0.1},
      {"altimeter_sigma_m", [](PositionEstimatorParams& p, double v) { p.altimeter_sigma_m = v; },
       inf},
      {"initial_velocity_sigma_mps",
       [](PositionEstimatorParams& p, double v) { p.initial_velocity_sigma_mps = v; }, 0.0},
      {"initial_accel_bias_sigma_mps2",
       [](PositionEstimatorParams& p, double v) { p.initial_accel_bias_sigma_mps2 = v; }, -1.0},
      {"accel_bias_walk_mps2_per_sqrt_s",
       [](PositionEstimatorParams& p, double v) { p.accel_bias_walk_mps2_per_sqrt_s = v; }, nan},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.key);
    PositionEstimatorParams p;
    c.set(p, c.value);
    const ValidationIssues issues = p.Validate();
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].key, c.key);
  }
  PositionEstimatorParams p;
  p.input = static_cast<AccelerationInput>(5);
  EXPECT_TRUE(HasKey(p.Validate(), "input"));
  // Zero bias walk and zero initial bias σ are legitimate (a constant, known-zero bias).
  p = PositionEstimatorParams{};
  p.accel_bias_walk_mps2_per_sqrt_s = 0.0;
  p.initial_accel_bias_sigma_mps2 = 0.0;
  EXPECT_TRUE(p.Validate().empty());
}

TEST(EstimationParams, ObserverRejectsNanNegativeAndUnknownEnums) {
  for (const double bad : {std::nan(""), -4.0, 0.0}) {
    ObserverParams p;
    p.position_bandwidth_radps = bad;
    p.attitude_bandwidth_radps = bad;
    p.accel_filter_radps = bad;
    const ValidationIssues issues = p.Validate();
    EXPECT_EQ(issues.size(), 3u);
    EXPECT_TRUE(HasKey(issues, "position_bandwidth_radps"));
    EXPECT_TRUE(HasKey(issues, "attitude_bandwidth_radps"));
    EXPECT_TRUE(HasKey(issues, "accel_filter_radps"));
  }
  ObserverParams p;
  p.kind = static_cast<ObserverKind>(9);
  p.discretisation = static_cast<EsoDiscretisation>(9);
  EXPECT_TRUE(HasKey(p.Validate(), "kind"));
  EXPECT_TRUE(HasKey(p.Validate(), "discretisation"));
}

TEST(EstimationParams, EulerStepLimitNamesTheBandwidthThatIsTooHigh) {
  ObserverParams p;
  p.position_bandwidth_radps = 12.0;  // 0.12 at 100 Hz
  ValidationIssues issues = ValidateObserverRates(p, 0.01, 0.002);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "position_bandwidth_radps");
  EXPECT_NE(issues[0].reason.find("zoh"), std::string::npos);
  // Variant B has no position ESO; ZOH has no step limit; no observer checks nothing.
  p.kind = ObserverKind::kAcceleration;
  EXPECT_TRUE(ValidateObserverRates(p, 0.01, 0.002).empty());
  p.kind = ObserverKind::kEso;
  p.discretisation = EsoDiscretisation::kZoh;
  EXPECT_TRUE(ValidateObserverRates(p, 0.01, 0.002).empty());
  p = ObserverParams{};
  p.attitude_bandwidth_radps = 30.0;
  issues = ValidateObserverRates(p, 0.01, 0.004);  // 0.12 at 250 Hz
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "attitude_bandwidth_radps");
  EXPECT_TRUE(HasKey(ValidateObserverRates(p, -0.01, 0.002), "outer_dt_s"));
  EXPECT_TRUE(HasKey(ValidateObserverRates(p, 0.01, std::nan("")), "inner_dt_s"));
}

}  // namespace
}  // namespace rotorlab
