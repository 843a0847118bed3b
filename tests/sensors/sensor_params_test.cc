#include "rotorlab/sensors/sensor_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace rotorlab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The single issue of `p`, which must have exactly one.
ValidationIssue OnlyIssue(const SensorParams& p) {
  const ValidationIssues issues = p.Validate();
  EXPECT_EQ(issues.size(), 1u);
  return issues.empty() ? ValidationIssue{} : issues.front();
}

TEST(SensorParams, DefaultsMatchSpecTableAndAreValid) {
  const SensorParams p;
  EXPECT_TRUE(p.Validate().empty());
  EXPECT_FALSE(p.noise_free);
  EXPECT_EQ(p.gyro_sigma_radps, 0.002);
  EXPECT_EQ(p.attitude_sigma_rad, 0.002);
  EXPECT_EQ(p.accel_sigma_mps2, 0.05);
  EXPECT_EQ(p.gps_sigma_m, Vec3(0.10, 0.10, 0.15));
  EXPECT_EQ(p.gps_latency_s, 0.0);
  EXPECT_FALSE(p.lidar_enabled);
  EXPECT_EQ(p.lidar_sigma_m, 0.02);
  EXPECT_EQ(p.lidar_hz, 50.0);
  EXPECT_TRUE(SensorRates{}.Validate().empty());
}

TEST(SensorParams, RejectsNegativeSigmasWithFieldKeys) {
  struct Case {
    double SensorParams::*field;
    const char* key;
  };
  const Case cases[] = {
      {&SensorParams::gyro_sigma_radps, "gyro_sigma_radps"},
      {&SensorParams::gyro_bias_walk_radps_per_sqrt_s, "gyro_bias_walk_radps_per_sqrt_s"},
      {&SensorParams::attitude_sigma_rad, "attitude_sigma_rad"},
      {&SensorParams::accel_sigma_mps2, "accel_sigma_mps2"},
      {&SensorParams::accel_bias_walk_mps2_per_sqrt_s, "accel_bias_walk_mps2_per_sqrt_s"},
      {&SensorParams::lidar_sigma_m, "lidar_sigma_m"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.key);
    SensorParams p;
    p.*c.field = -0.001;
    const ValidationIssue issue = OnlyIssue(p);
    EXPECT_EQ(issue.key, c.key);
    EXPECT_EQ(issue.value, "-0.001");
    EXPECT_EQ(issue.reason, "must be in [0, inf)");
    p.*c.field = kNaN;
    EXPECT_EQ(OnlyIssue(p).reason, "must be finite");
  }
}

TEST(SensorParams, RejectsBadVectorEntriesByIndex) {
  SensorParams p;
  p.gps_sigma_m[1] = -0.1;
  EXPECT_EQ(OnlyIssue(p).key, "gps_sigma_m[1]");
  p = SensorParams{};
  p.gyro_bias_radps[2] = kInf;
  EXPECT_EQ(OnlyIssue(p).key, "gyro_bias_radps[2]");
  p = SensorParams{};
  p.accel_bias_mps2[0] = kNaN;
  EXPECT_EQ(OnlyIssue(p).key, "accel_bias_mps2[0]");
  // Biases may have either sign.
  p = SensorParams{};
  p.gyro_bias_radps = Vec3(-0.1, 0.2, -0.3);
  p.accel_bias_mps2 = Vec3(0.5, -0.5, 0.1);
  EXPECT_TRUE(p.Validate().empty());
}

TEST(SensorParams, LatencyMustLieInZeroToHalfSecond) {
  SensorParams p;
  for (const double ok : {0.0, 0.1, 0.5}) {
    p.gps_latency_s = ok;
    EXPECT_TRUE(p.Validate().empty()) << ok;
  }
  for (const double bad : {-0.01, 0.5001, kNaN, kInf}) {
    p.gps_latency_s = bad;
    const ValidationIssue issue = OnlyIssue(p);
    EXPECT_EQ(issue.key, "gps_latency_s") << bad;
    if (std::isfinite(bad)) {
      EXPECT_EQ(issue.reason, "must be in [0, 0.5]");
    }
  }
}

TEST(SensorParams, LidarRateMustBePositiveEvenWhenDisabled) {
  SensorParams p;
  for (const double bad : {0.0, -50.0, kNaN, kInf}) {
    p.lidar_hz = bad;
    EXPECT_EQ(OnlyIssue(p).key, "lidar_hz") << bad;
  }
}

TEST(SensorParams, ReportsEveryProblemAtOnce) {
  SensorParams p;
  p.gyro_sigma_radps = -1.0;
  p.gps_latency_s = 1.0;
  p.lidar_hz = 0.0;
  const ValidationIssues issues = p.Validate();
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].key, "gyro_sigma_radps");
  EXPECT_EQ(issues[1].key, "gps_latency_s");
  EXPECT_EQ(issues[2].key, "lidar_hz");
}

TEST(SensorRates, RejectsNonPositiveRates) {
  SensorRates r;
  r.gps_hz = 0.0;
  r.inner_hz = -1.0;
  const ValidationIssues issues = r.Validate();
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].key, "inner_hz");
  EXPECT_EQ(issues[1].key, "gps_hz");
}

TEST(EffectiveSensorParams, NoiseFreeZeroesEveryErrorAndKeepsTheRest) {
  SensorParams p;
  p.gyro_bias_radps = Vec3(0.1, 0.2, 0.3);
  p.gyro_bias_walk_radps_per_sqrt_s = 0.01;
  p.accel_bias_mps2 = Vec3(0.1, 0.2, 0.3);
  p.accel_bias_walk_mps2_per_sqrt_s = 0.01;
  p.gps_latency_s = 0.1;
  p.lidar_enabled = true;
  p.lidar_hz = 25.0;

  const SensorParams same = EffectiveSensorParams(p);
  EXPECT_EQ(same.gyro_sigma_radps, p.gyro_sigma_radps);
  EXPECT_EQ(same.accel_bias_mps2, p.accel_bias_mps2);

  p.noise_free = true;
  const SensorParams q = EffectiveSensorParams(p);
  EXPECT_EQ(q.gyro_sigma_radps, 0.0);
  EXPECT_EQ(q.gyro_bias_radps, Vec3::Zero());
  EXPECT_EQ(q.gyro_bias_walk_radps_per_sqrt_s, 0.0);
  EXPECT_EQ(q.attitude_sigma_rad, 0.0);
  EXPECT_EQ(q.accel_sigma_mps2, 0.0);
  EXPECT_EQ(q.accel_bias_mps2, Vec3::Zero());
  EXPECT_EQ(q.accel_bias_walk_mps2_per_sqrt_s, 0.0);
  EXPECT_EQ(q.gps_sigma_m, Vec3::Zero());
  EXPECT_EQ(q.lidar_sigma_m, 0.0);
  EXPECT_EQ(q.gps_latency_s, 0.1);  // latency is timing, not noise
  EXPECT_TRUE(q.lidar_enabled);
  EXPECT_EQ(q.lidar_hz, 25.0);
  EXPECT_TRUE(q.Validate().empty());
}

}  // namespace
}  // namespace rotorlab
