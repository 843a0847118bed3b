// Parameter validation (keys, ranges), kind names and the factory (spec §13).

#include "rotorlab/disturbance/disturbance_params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "rotorlab/disturbance/disturbance.h"

namespace rotorlab {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::string> Keys(const ValidationIssues& issues) {
  std::vector<std::string> keys;
  for (const auto& i : issues) keys.push_back(i.key);
  return keys;
}

// Exactly one issue, for `key`.
void ExpectOnly(const ValidationIssues& issues, const std::string& key) {
  ASSERT_EQ(issues.size(), 1u) << (issues.empty() ? "no issue" : FormatIssue(issues.front()));
  EXPECT_EQ(issues.front().key, key) << FormatIssue(issues.front());
  EXPECT_FALSE(issues.front().reason.empty());
}

std::vector<DisturbanceConfig> AllDefaults() {
  return {PaperRandomParams{}, WindParams{},         StepForceParams{},
          PayloadParams{},     RotorLossParams{},    ParameterMismatchParams{},
          GpsOutageParams{},   AccelBiasStepParams{}};
}

TEST(DisturbanceConfig, DefaultsAreValid) {
  for (const auto& p : AllDefaults()) {
    EXPECT_TRUE(p.Validate().empty()) << p.name();
  }
  WindParams dryden;
  dryden.turbulence = TurbulenceModel::kDryden;
  EXPECT_TRUE(dryden.Validate().empty());
}

TEST(DisturbanceConfig, KindNames) {
  const std::vector<std::string> expected{"paper_random", "wind",           "step_force",
                                          "payload",      "rotor_loss",     "parameter_mismatch",
                                          "gps_outage",   "accel_bias_step"};
  const auto all = AllDefaults();
  ASSERT_EQ(all.size(), expected.size());
  for (size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].name(), expected[i]);
}

TEST(DisturbanceConfig, PaperRandomRejects) {
  auto check = [](auto mutate, const std::string& key) {
    PaperRandomParams p;
    mutate(p);
    ExpectOnly(p.Validate(), key);
    ExpectOnly(p.Validate(), key);
  };
  check([](PaperRandomParams& p) { p.start_s = -1.0; }, "start_s");
  check([](PaperRandomParams& p) { p.start_s = kInf; }, "start_s");
  check([](PaperRandomParams& p) { p.mean_mps2[1] = kNan; }, "mean_mps2[1]");
  check([](PaperRandomParams& p) { p.sigma_mps2 = -0.1; }, "sigma_mps2");
  check([](PaperRandomParams& p) { p.hold_s = 0.0; }, "hold_s");
  check([](PaperRandomParams& p) { p.filter_tau_s = -0.3; }, "filter_tau_s");
  check([](PaperRandomParams& p) { p.yaw_mean_radps2 = kInf; }, "yaw_mean_radps2");
  check([](PaperRandomParams& p) { p.yaw_sigma_radps2 = -1.0; }, "yaw_sigma_radps2");
  PaperRandomParams ok;
  ok.filter_tau_s = 0.0;  // 0 = no filter
  ok.sigma_mps2 = 0.0;
  EXPECT_TRUE(ok.Validate().empty());
}

TEST(DisturbanceConfig, WindRejects) {
  auto check = [](auto mutate, const std::string& key) {
    WindParams p;
    mutate(p);
    ExpectOnly(p.Validate(), key);
  };
  check([](WindParams& p) { p.start_s = -0.1; }, "start_s");
  check([](WindParams& p) { p.mean_wind_mps[0] = kNan; }, "mean_wind_mps[0]");
  check([](WindParams& p) { p.drag_coeff_Nspm[2] = -0.35; }, "drag_coeff_Nspm[2]");
  check([](WindParams& p) { p.gust_amplitude_mps = kInf; }, "gust_amplitude_mps");
  check([](WindParams& p) { p.gust_direction = Vec3::Zero(); }, "gust_direction");
  check([](WindParams& p) { p.gust_direction[2] = kNan; }, "gust_direction[2]");
  check([](WindParams& p) { p.gust_start_s = -5.0; }, "gust_start_s");
  check([](WindParams& p) { p.gust_duration_s = 0.0; }, "gust_duration_s");
  check([](WindParams& p) { p.turbulence_w20_mps = -1.0; }, "turbulence_w20_mps");
  WindParams calm;
  calm.gust_amplitude_mps = 0.0;
  calm.gust_direction = Vec3::Zero();  // no gust: direction unused
  EXPECT_TRUE(calm.Validate().empty());
}

TEST(DisturbanceConfig, EventKindsReject) {
  StepForceParams step;
  step.start_s = 2.0;
  step.end_s = 2.0;
  ExpectOnly(step.Validate(), "end_s");
  step.end_s = 3.0;
  step.force_N[2] = kNan;
  ExpectOnly(step.Validate(), "force_N[2]");
  step.force_N[2] = 0.0;
  step.torque_Nm[0] = kInf;
  ExpectOnly(step.Validate(), "torque_Nm[0]");

  PayloadParams payload;
  payload.added_mass_kg = -0.1;
  ExpectOnly(payload.Validate(), "added_mass_kg");
  payload.added_mass_kg = 100.5;
  ExpectOnly(payload.Validate(), "added_mass_kg");
  payload.added_mass_kg = 0.2;
  payload.release_s = payload.start_s;
  ExpectOnly(payload.Validate(), "release_s");
  payload.release_s = payload.start_s + 1.0;
  EXPECT_TRUE(payload.Validate().empty());
  payload.start_s = -1.0;
  ExpectOnly(payload.Validate(), "start_s");

  RotorLossParams loss;
  for (int bad : {0, 5, -1}) {
    loss.rotor = bad;
    ExpectOnly(loss.Validate(), "rotor");
  }
  loss.rotor = 4;
  for (double bad : {0.0, -0.2, 1.01, kNan}) {
    loss.effectiveness = bad;
    ExpectOnly(loss.Validate(), "effectiveness");
  }
  loss.effectiveness = 1.0;
  EXPECT_TRUE(loss.Validate().empty());

  GpsOutageParams gps;
  gps.duration_s = 0.0;
  ExpectOnly(gps.Validate(), "duration_s");
  gps.duration_s = 1.0;
  gps.start_s = kNan;
  ExpectOnly(gps.Validate(), "start_s");

  AccelBiasStepParams bias;
  bias.bias_mps2[1] = kNan;
  ExpectOnly(bias.Validate(), "bias_mps2[1]");
  bias.bias_mps2[1] = 0.0;
  bias.start_s = -2.0;
  ExpectOnly(bias.Validate(), "start_s");
}

TEST(DisturbanceConfig, MismatchRejects) {
  auto check = [](auto mutate, const std::string& key) {
    ParameterMismatchParams p;
    mutate(p);
    ExpectOnly(p.Validate(), key);
  };
  check([](ParameterMismatchParams& p) { p.mass_rel = 1.0; }, "mass_rel");
  check([](ParameterMismatchParams& p) { p.inertia_rel = -1.0; }, "inertia_rel");
  check([](ParameterMismatchParams& p) { p.thrust_coeff_rel = kNan; }, "thrust_coeff_rel");
  check([](ParameterMismatchParams& p) { p.drag_coeff_rel = 2.0; }, "drag_coeff_rel");
  check([](ParameterMismatchParams& p) { p.random_range = 0.95; }, "random_range");
  check([](ParameterMismatchParams& p) { p.random_range = -0.1; }, "random_range");
  ParameterMismatchParams ok;
  ok.mass_rel = 0.99;
  ok.random_range = 0.9;
  EXPECT_TRUE(ok.Validate().empty());
}

TEST(DisturbanceConfig, SeveralIssuesAllReported) {
  PaperRandomParams p;
  p.hold_s = -1.0;
  p.sigma_mps2 = -1.0;
  const auto keys = Keys(p.Validate());
  EXPECT_EQ(keys.size(), 2u);
  EXPECT_NE(std::find(keys.begin(), keys.end(), "hold_s"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "sigma_mps2"), keys.end());
}

TEST(DisturbanceFactory, MakesEachKindAndNoneForMismatch) {
  const QuadrotorParams plant = PaperAirframe();
  const auto all = AllDefaults();
  for (size_t i = 0; i < all.size(); ++i) {
    auto d = MakeDisturbance(all[i], plant, static_cast<int>(i));
    if (all[i].Holds<ParameterMismatchParams>()) {
      EXPECT_EQ(d, nullptr);
      continue;
    }
    ASSERT_NE(d, nullptr) << all[i].name();
    EXPECT_EQ(d->name(), all[i].name());
    d->Reset(1);
    ExternalEffects e;
    StateVector x = StateVector::Zero();
    d->Apply(0.0, 0.001, x, e);  // every default starts later than 0
    EXPECT_EQ(e.force_W, Vec3::Zero()) << d->name();
    EXPECT_EQ(e.rotor_effectiveness, Vec4::Ones());
    EXPECT_FALSE(e.sensor_faults.gps_outage);
  }
  // The factory wires the plant in: D1 with sigma = 0 pushes m mu.
  PaperRandomParams p;
  p.sigma_mps2 = 0.0;
  p.start_s = 0.0;
  QuadrotorParams heavy = plant;
  heavy.mass_kg = 4.0;
  auto d = MakeDisturbance(p, heavy, 0);
  d->Reset(0);
  ExternalEffects e;
  d->Apply(0.0, 0.001, StateVector::Zero(), e);
  EXPECT_NEAR((e.force_W - 4.0 * p.mean_mps2).norm(), 0.0, 1e-12);
}

// The factory's index names the stream: the same params at two positions draw differently.
TEST(DisturbanceFactory, IndexSelectsTheStream) {
  PaperRandomParams p;
  p.start_s = 0.0;
  auto a = MakeDisturbance(p, PaperAirframe(), 0);
  auto b = MakeDisturbance(p, PaperAirframe(), 1);
  auto c = MakeDisturbance(p, PaperAirframe(), 0);
  a->Reset(3);
  b->Reset(3);
  c->Reset(3);
  ExternalEffects ea, eb, ec;
  a->Apply(0.0, 0.001, StateVector::Zero(), ea);
  b->Apply(0.0, 0.001, StateVector::Zero(), eb);
  c->Apply(0.0, 0.001, StateVector::Zero(), ec);
  EXPECT_NE(ea.force_W, eb.force_W);
  EXPECT_EQ(ea.force_W, ec.force_W);
}

}  // namespace
}  // namespace rotorlab
