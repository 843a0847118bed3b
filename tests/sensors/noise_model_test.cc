// Statistics of the individual sensor models (spec §3, §2.5). Every test uses fixed seeds, so it is
// deterministic; the tolerances are ~5 standard errors of the estimate, so a model whose sigma or
// bias were off by a few percent fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "rotorlab/core/rng.h"
#include "rotorlab/sensors/accelerometer.h"
#include "rotorlab/sensors/attitude_sensor.h"
#include "rotorlab/sensors/biased_vector_noise.h"
#include "rotorlab/sensors/gps.h"
#include "rotorlab/sensors/gyro.h"
#include "rotorlab/sensors/lidar_altimeter.h"
#include "sensor_test_util.h"

namespace rotorlab {
namespace {

using sensor_test::Correlation;
using sensor_test::Mean;
using sensor_test::StdDev;

constexpr int kDraws = 100'000;

// Mean within 5 standard errors of `mean`, standard deviation within 5 standard errors of `sigma`
// (the standard error of a sample std is about sigma / sqrt(2 N)).
void ExpectMoments(const std::vector<double>& e, double mean, double sigma) {
  const double n = static_cast<double>(e.size());
  EXPECT_NEAR(Mean(e), mean, 5.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(StdDev(e), sigma, 5.0 * sigma / std::sqrt(2.0 * n));
}

// Per-axis errors reading - truth of a three-axis sensor over kDraws samples.
template <typename SampleFn>
std::vector<std::vector<double>> AxisErrors(SampleFn sample, const Vec3& truth) {
  std::vector<std::vector<double>> e(3);
  for (int k = 0; k < kDraws; ++k) {
    const Vec3 y = sample(0.002 * k);
    for (int i = 0; i < 3; ++i) e[static_cast<std::size_t>(i)].push_back(y[i] - truth[i]);
  }
  return e;
}

TEST(NoiseModel, NoiseFreeReadingsAreTheTruthExactly) {
  SensorParams p;
  p.noise_free = true;  // overrides every sigma, bias and walk below
  p.gyro_sigma_radps = p.attitude_sigma_rad = p.accel_sigma_mps2 = 1.0;
  p.gyro_bias_radps = p.accel_bias_mps2 = Vec3(0.3, -0.2, 0.1);
  p.gyro_bias_walk_radps_per_sqrt_s = p.accel_bias_walk_mps2_per_sqrt_s = 1.0;
  p.gps_sigma_m = Vec3::Ones();
  p.lidar_sigma_m = 1.0;
  Gyro gyro(p);
  AttitudeSensor attitude(p);
  Accelerometer accel(p);
  Gps gps(p, 10.0);
  LidarAltimeter lidar(p);
  for (int k = 0; k < 200; ++k) {
    const double t = 0.01 * k;
    const StateVector x = sensor_test::MovingState(t);
    const Vec3 f_B(0.01 * k, -0.3, 9.81 + 0.001 * k);
    const Vec3 fault(0.0, 0.25, 0.0);
    EXPECT_EQ(gyro.Sample(t, BodyRate(x)), BodyRate(x));
    EXPECT_EQ(attitude.Sample(t, Euler(x)), Euler(x));
    EXPECT_EQ(accel.Sample(t, f_B, Vec3::Zero()), f_B);
    EXPECT_EQ(accel.Sample(t, f_B, fault), Vec3(f_B + fault));  // the fault stays in
    gps.Measure(t, Position(x), false);
    const auto fix = gps.Deliver(t, false);
    ASSERT_TRUE(fix.has_value());
    EXPECT_EQ(fix->p_W, Position(x));
    EXPECT_EQ(fix->t_meas_s, t);
    EXPECT_EQ(lidar.Sample(t, x[2]), x[2]);
  }
  EXPECT_EQ(gyro.bias_B(), Vec3::Zero());
  EXPECT_EQ(accel.bias_B(), Vec3::Zero());
}

TEST(NoiseModel, GyroErrorIsZeroMeanWithSpecSigma) {
  const SensorParams p;
  Gyro gyro(p);
  gyro.Reset(11);
  const Vec3 w(0.3, -0.1, 0.05);
  const auto e = AxisErrors([&](double t) { return gyro.Sample(t, w); }, w);
  for (const auto& axis : e) ExpectMoments(axis, 0.0, 0.002);
}

TEST(NoiseModel, GyroErrorMeanIsTheConstantBias) {
  SensorParams p;
  p.gyro_bias_radps = Vec3(0.01, -0.02, 0.003);
  Gyro gyro(p);
  gyro.Reset(12);
  const Vec3 w(0.3, -0.1, 0.05);
  const auto e = AxisErrors([&](double t) { return gyro.Sample(t, w); }, w);
  for (int i = 0; i < 3; ++i)
    ExpectMoments(e[static_cast<std::size_t>(i)], p.gyro_bias_radps[i], 0.002);
  EXPECT_EQ(gyro.bias_B(), p.gyro_bias_radps);  // no walk: the bias never moves
}

TEST(NoiseModel, AttitudeErrorIsZeroMeanWithSpecSigma) {
  const SensorParams p;
  AttitudeSensor attitude(p);
  attitude.Reset(13);
  const Vec3 eta(0.1, -0.2, 3.0);
  const auto e = AxisErrors([&](double t) { return attitude.Sample(t, eta); }, eta);
  for (const auto& axis : e) ExpectMoments(axis, 0.0, 0.002);
}

TEST(NoiseModel, AccelerometerErrorIsBiasPlusSpecSigma) {
  SensorParams p;
  p.accel_bias_mps2 = Vec3(0.05, 0.0, -0.1);
  Accelerometer accel(p);
  accel.Reset(14);
  const Vec3 f(0.2, -0.1, 9.81);
  const auto e = AxisErrors([&](double t) { return accel.Sample(t, f, Vec3::Zero()); }, f);
  for (int i = 0; i < 3; ++i)
    ExpectMoments(e[static_cast<std::size_t>(i)], p.accel_bias_mps2[i], 0.05);
}

TEST(NoiseModel, GpsErrorHasPerAxisSigma) {
  const SensorParams p;  // (0.10, 0.10, 0.15) m
  Gps gps(p, 10.0);
  gps.Reset(15);
  const Vec3 pos(1.0, -2.0, 3.0);
  const auto e = AxisErrors(
      [&](double t) {
        gps.Measure(t, pos, false);
        return gps.Deliver(t, false).value().p_W;
      },
      pos);
  for (int i = 0; i < 3; ++i) ExpectMoments(e[static_cast<std::size_t>(i)], 0.0, p.gps_sigma_m[i]);
}

TEST(NoiseModel, LidarErrorIsZeroMeanWithSpecSigma) {
  const SensorParams p;
  LidarAltimeter lidar(p);
  lidar.Reset(16);
  std::vector<double> e;
  for (int k = 0; k < kDraws; ++k) e.push_back(lidar.Sample(0.02 * k, 1.5) - 1.5);
  ExpectMoments(e, 0.0, 0.02);
}

// Var[b(t) - b(0)] = sigma_w^2 t, estimated over independent seeds (3 axes each).
void ExpectWalkVarianceGrowsLinearly(double rate_hz, double sigma_w) {
  constexpr int kSeeds = 2000;
  const double checkpoints[] = {0.2, 0.5, 1.0};
  std::vector<std::vector<double>> at(3);
  for (int s = 0; s < kSeeds; ++s) {
    BiasedVectorNoise walk(0.0, Vec3(0.1, -0.1, 0.2), sigma_w);
    walk.Reset(MixSeed(static_cast<std::uint64_t>(s)));
    const auto last = static_cast<int>(std::lround(rate_hz * 1.0));
    for (int k = 0; k <= last; ++k) {
      const double t = static_cast<double>(k) / rate_hz;
      const Vec3 y = walk.Apply(t, Vec3::Zero());  // sigma = 0: the reading is the bias
      for (std::size_t c = 0; c < 3; ++c) {
        if (std::abs(t - checkpoints[c]) < 1e-9) {
          for (int i = 0; i < 3; ++i) at[c].push_back(y[i] - Vec3(0.1, -0.1, 0.2)[i]);
        }
      }
    }
  }
  for (std::size_t c = 0; c < 3; ++c) {
    SCOPED_TRACE(checkpoints[c]);
    ASSERT_EQ(at[c].size(), 3u * kSeeds);
    const double expected = sigma_w * sigma_w * checkpoints[c];
    const double var = StdDev(at[c]) * StdDev(at[c]);
    // Standard error of a variance: sqrt(2 / N) = 1.8 % for N = 6000.
    EXPECT_NEAR(var / expected, 1.0, 0.08);
    EXPECT_NEAR(Mean(at[c]), 0.0, 5.0 * std::sqrt(expected / (3.0 * kSeeds)));
  }
}

TEST(NoiseModel, BiasRandomWalkVarianceIsSigmaSquaredTimesTimeAtGyroRate) {
  ExpectWalkVarianceGrowsLinearly(500.0, 0.01);
}

TEST(NoiseModel, BiasRandomWalkVarianceIsSigmaSquaredTimesTimeAtAccelerometerRate) {
  ExpectWalkVarianceGrowsLinearly(100.0, 0.03);
}

TEST(NoiseModel, BiasWalkStartsAtTheInitialBiasAndIsSeenInTheReading) {
  SensorParams p;
  p.gyro_sigma_radps = 0.0;
  p.gyro_bias_radps = Vec3(0.01, 0.02, 0.03);
  p.gyro_bias_walk_radps_per_sqrt_s = 0.05;
  Gyro gyro(p);
  gyro.Reset(3);
  const Vec3 w(1.0, 2.0, 3.0);
  EXPECT_EQ(gyro.Sample(0.0, w), w + p.gyro_bias_radps);  // no walk before the first interval
  EXPECT_EQ(gyro.bias_B(), p.gyro_bias_radps);
  const Vec3 y = gyro.Sample(0.002, w);
  EXPECT_NE(gyro.bias_B(), p.gyro_bias_radps);
  EXPECT_EQ(y, w + gyro.bias_B());
}

TEST(NoiseModel, EachSensorsStreamIsIndependentOfTheOthers) {
  const SensorParams p;
  constexpr std::uint64_t kSeed = 42;
  Gyro gyro(p);
  AttitudeSensor attitude(p);
  Accelerometer accel(p);
  Gps gps(p, 10.0);
  LidarAltimeter lidar(p);
  gyro.Reset(kSeed);
  attitude.Reset(kSeed);
  accel.Reset(kSeed);
  gps.Reset(kSeed);
  lidar.Reset(kSeed);
  constexpr int kN = 20'000;
  std::vector<std::vector<double>> series(8);
  for (int k = 0; k < kN; ++k) {
    const double t = 0.01 * k;
    const Vec3 g = gyro.Sample(t, Vec3::Zero());
    const Vec3 a = attitude.Sample(t, Vec3::Zero());
    const Vec3 f = accel.Sample(t, Vec3::Zero(), Vec3::Zero());
    gps.Measure(t, Vec3::Zero(), false);
    const Vec3 q = gps.Deliver(t, false).value().p_W;
    series[0].push_back(g.x());
    series[1].push_back(g.y());
    series[2].push_back(a.x());
    series[3].push_back(f.x());
    series[4].push_back(f.z());
    series[5].push_back(q.x());
    series[6].push_back(q.z());
    series[7].push_back(lidar.Sample(t, 0.0));
  }
  // Uncorrelated series of length N have |rho| ~ 1/sqrt(N) = 0.007.
  const double bound = 5.0 / std::sqrt(static_cast<double>(kN));
  for (std::size_t i = 0; i < series.size(); ++i) {
    for (std::size_t j = i + 1; j < series.size(); ++j) {
      EXPECT_LT(std::abs(Correlation(series[i], series[j])), bound) << i << " vs " << j;
    }
  }
  // Same stream, consecutive samples: white.
  std::vector<double> now(series[0].begin() + 1, series[0].end());
  std::vector<double> before(series[0].begin(), series[0].end() - 1);
  EXPECT_LT(std::abs(Correlation(now, before)), bound);
}

TEST(NoiseModel, SameSeedRepeatsAndDifferentSeedDiffers) {
  const SensorParams p;
  Gyro a(p), b(p), c(p);
  a.Reset(5);
  b.Reset(5);
  c.Reset(6);
  int equal_to_other_seed = 0;
  for (int k = 0; k < 1000; ++k) {
    const double t = 0.002 * k;
    const Vec3 ya = a.Sample(t, Vec3::Zero());
    EXPECT_EQ(ya, b.Sample(t, Vec3::Zero()));
    if (ya == c.Sample(t, Vec3::Zero())) ++equal_to_other_seed;
  }
  EXPECT_EQ(equal_to_other_seed, 0);
}

TEST(NoiseModel, StreamsAreNamedPerSensor) {
  const SensorParams p;
  Gyro gyro(p);
  AttitudeSensor attitude(p);
  gyro.Reset(9);
  attitude.Reset(9);
  Rng g(DeriveStreamSeed(9, "sensor/gyro"));
  Rng a(DeriveStreamSeed(9, "sensor/attitude"));
  // Gyro: 3 walk draws (discarded on the first sample), then 3 noise draws.
  for (int i = 0; i < 3; ++i) g.Gaussian();
  Vec3 ng, na;
  for (int i = 0; i < 3; ++i) ng[i] = 0.002 * g.Gaussian();
  for (int i = 0; i < 3; ++i) na[i] = 0.002 * a.Gaussian();
  EXPECT_EQ(gyro.Sample(0.0, Vec3::Zero()), ng);
  EXPECT_EQ(attitude.Sample(0.0, Vec3::Zero()), na);
}

}  // namespace
}  // namespace rotorlab
