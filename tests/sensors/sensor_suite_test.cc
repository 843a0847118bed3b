// The suite as the simulator drives it: one call per sensor group per 1 kHz physics tick.
#include "rotorlab/sensors/sensor_suite.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "rotorlab/dynamics/plant.h"
#include "rotorlab/dynamics/quadrotor_params.h"
#include "sensor_test_util.h"

namespace rotorlab {
namespace {

using sensor_test::MovingState;

constexpr double kH = 0.001;

double T(std::int64_t n) {
  return static_cast<double>(n) * kH;
}

// A specific force that changes with t, standing in for QuadrotorPlant::CalcSpecificForceB.
Vec3 SpecificForce(double t) {
  return Vec3(0.1 * std::sin(t), -0.2 * t, 9.81 + 0.05 * t);
}

// Every reading after each tick, for comparing two runs.
struct Readings {
  Vec3 gyro_B, euler, accel_B;
  bool has_fix;
  GpsFix fix;
  double lidar;
  bool operator==(const Readings& o) const {
    return gyro_B == o.gyro_B && euler == o.euler && accel_B == o.accel_B && has_fix == o.has_fix &&
           fix.p_W == o.fix.p_W && fix.t_meas_s == o.fix.t_meas_s && lidar == o.lidar;
  }
};

Readings Read(const SensorSuite& s) {
  return {s.gyro_B(),
          s.euler(),
          s.accel_B(),
          s.gps_fix().has_value(),
          s.gps_fix().value_or(GpsFix{}),
          s.lidar_z().value_or(-1.0)};
}

// Ticks n in [first, first + count), every sensor group called on every tick.
std::vector<Readings> RunTicks(SensorSuite& s, std::int64_t first, std::int64_t count,
                               const Vec3& fault_bias = Vec3::Zero()) {
  std::vector<Readings> out;
  SensorFaults faults;
  faults.accel_bias_B = fault_bias;
  for (std::int64_t n = first; n < first + count; ++n) {
    const double t = T(n);
    const StateVector x = MovingState(t);
    s.SampleInner(t, x);
    s.SampleAccelerometer(t, SpecificForce(t), faults);
    s.SampleGps(t, x, faults);
    s.SampleLidar(t, x);
    out.push_back(Read(s));
  }
  return out;
}

SensorParams WithLidar() {
  SensorParams p;
  p.lidar_enabled = true;
  p.gyro_bias_walk_radps_per_sqrt_s = 0.01;
  p.accel_bias_walk_mps2_per_sqrt_s = 0.02;
  p.gps_latency_s = 0.05;
  return p;
}

TEST(SensorSuite, NoiseFreeReadingsEqualTheTruthExactly) {
  SensorParams p = WithLidar();
  p.noise_free = true;
  p.gyro_bias_radps = Vec3(0.1, 0.1, 0.1);
  p.gps_latency_s = 0.0;
  SensorSuite s(p, SensorRates{});
  s.Reset(123);
  const SensorFaults none;
  for (std::int64_t n = 0; n < 1000; ++n) {
    const double t = T(n);
    const StateVector x = MovingState(t);
    if (n % 2 == 0) {
      ASSERT_TRUE(s.SampleInner(t, x));
      EXPECT_EQ(s.gyro_B(), BodyRate(x));
      EXPECT_EQ(s.euler(), Euler(x));
    }
    if (n % 10 == 0) {
      ASSERT_TRUE(s.SampleAccelerometer(t, SpecificForce(t), none));
      EXPECT_EQ(s.accel_B(), SpecificForce(t));
    }
    if (n % 100 == 0) {
      ASSERT_TRUE(s.SampleGps(t, x, none));
      EXPECT_EQ(s.gps_fix()->p_W, Position(x));
      EXPECT_EQ(s.gps_fix()->t_meas_s, t);
    }
    if (n % 20 == 0) {
      const auto z = s.SampleLidar(t, x);
      ASSERT_TRUE(z.has_value());
      EXPECT_EQ(*z, x[2]);
      EXPECT_EQ(s.lidar_z(), z);
    }
  }
  EXPECT_EQ(s.params().gyro_bias_radps, Vec3::Zero());  // the effective parameters
}

TEST(SensorSuite, AccelerometerOfHoveringPlantReadsGravityUp) {
  const QuadrotorParams airframe = PaperAirframe();
  const QuadrotorPlant plant(airframe, PlantOptions{});
  const StateVector x = plant.HoverState();
  PlantInput u;
  u.rotor_speed_cmd = RotorSpeed(x);
  const Vec3 f_B = plant.CalcSpecificForceB(x, plant.CalcDerivatives(x, u));
  SensorParams p;
  p.noise_free = true;
  SensorSuite s(p, SensorRates{});
  ASSERT_TRUE(s.SampleAccelerometer(0.0, f_B, SensorFaults{}));
  EXPECT_NEAR((s.accel_B() - Vec3(0.0, 0.0, airframe.gravity_mps2)).norm(), 0.0, 1e-12);
}

TEST(SensorSuite, EachSensorSamplesAtItsOwnRate) {
  SensorSuite s(WithLidar(), SensorRates{});
  int inner = 0, outer = 0, lidar = 0;
  const SensorFaults none;
  for (std::int64_t n = 0; n < 1000; ++n) {
    const double t = T(n);
    const StateVector x = MovingState(t);
    const Vec3 gyro_before = s.gyro_B(), accel_before = s.accel_B();
    const bool a = s.SampleInner(t, x);
    const bool b = s.SampleAccelerometer(t, SpecificForce(t), none);
    const bool c = s.SampleLidar(t, x).has_value();
    EXPECT_EQ(a, n % 2 == 0) << n;
    EXPECT_EQ(b, n % 10 == 0) << n;
    EXPECT_EQ(c, n % 20 == 0) << n;
    if (!a) {
      EXPECT_EQ(s.gyro_B(), gyro_before);  // held between samples
    }
    if (!b) {
      EXPECT_EQ(s.accel_B(), accel_before);
    }
    inner += a;
    outer += b;
    lidar += c;
  }
  EXPECT_EQ(inner, 500);
  EXPECT_EQ(outer, 100);
  EXPECT_EQ(lidar, 50);
}

TEST(SensorSuite, CallingOnlyOnRateTicksEqualsCallingOnEveryTick) {
  SensorSuite every(WithLidar(), SensorRates{});
  SensorSuite sparse(WithLidar(), SensorRates{});
  every.Reset(9);
  sparse.Reset(9);
  const SensorFaults none;
  for (std::int64_t n = 0; n < 2000; ++n) {
    const double t = T(n);
    const StateVector x = MovingState(t);
    every.SampleInner(t, x);
    every.SampleAccelerometer(t, SpecificForce(t), none);
    every.SampleGps(t, x, none);
    every.SampleLidar(t, x);
    if (n % 2 == 0) sparse.SampleInner(t, x);
    if (n % 10 == 0) {
      sparse.SampleAccelerometer(t, SpecificForce(t), none);
      sparse.SampleGps(t, x, none);  // on outer ticks: the 50 ms latency is a multiple of 10 ms
    }
    if (n % 20 == 0) sparse.SampleLidar(t, x);
    if (n % 10 == 0) {
      ASSERT_TRUE(Read(every) == Read(sparse)) << "tick " << n;
    }
  }
}

TEST(SensorSuite, DisabledLidarNeverReads) {
  SensorSuite s(SensorParams{}, SensorRates{});
  for (std::int64_t n = 0; n < 100; ++n) EXPECT_FALSE(s.SampleLidar(T(n), MovingState(T(n))));
  EXPECT_FALSE(s.lidar_z().has_value());
}

TEST(SensorSuite, AccelerometerBiasStepFaultAddsTheBias) {
  SensorParams p;
  p.noise_free = true;
  SensorSuite s(p, SensorRates{});
  const Vec3 bias(0.1, -0.05, 0.2);
  for (std::int64_t n = 0; n < 1000; n += 10) {
    const double t = T(n);
    SensorFaults faults;
    if (n >= 500) faults.accel_bias_B = bias;  // the D6 step at 0.5 s
    ASSERT_TRUE(s.SampleAccelerometer(t, SpecificForce(t), faults));
    const Vec3 expected = n >= 500 ? Vec3(SpecificForce(t) + bias) : SpecificForce(t);
    EXPECT_EQ(s.accel_B(), expected) << n;
  }
  EXPECT_EQ(s.accelerometer().bias_B(), Vec3::Zero());  // the fault is not the sensor's own bias
}

TEST(SensorSuite, NoiseDoesNotDependOnTheStateOrTheFaults) {
  // Paired comparison: two controllers fly different paths with the same seed and meet the same
  // noise. Reading - truth must match sample by sample.
  SensorSuite a(WithLidar(), SensorRates{});
  SensorSuite b(WithLidar(), SensorRates{});
  a.Reset(2024);
  b.Reset(2024);
  SensorFaults fa, fb;
  fb.accel_bias_B = Vec3(0.3, 0.0, 0.0);
  for (std::int64_t n = 0; n < 1000; ++n) {
    const double t = T(n);
    const StateVector xa = MovingState(t);
    const StateVector xb = MovingState(3.0 * t + 1.0);
    const Vec3 fa_B = SpecificForce(t), fb_B = SpecificForce(2.0 - t);
    if (a.SampleInner(t, xa) & b.SampleInner(t, xb)) {
      EXPECT_NEAR(((a.gyro_B() - BodyRate(xa)) - (b.gyro_B() - BodyRate(xb))).norm(), 0.0, 1e-15);
      EXPECT_NEAR(((a.euler() - Euler(xa)) - (b.euler() - Euler(xb))).norm(), 0.0, 1e-14);
    }
    if (a.SampleAccelerometer(t, fa_B, fa) & b.SampleAccelerometer(t, fb_B, fb)) {
      EXPECT_NEAR(((a.accel_B() - fa_B) - (b.accel_B() - fb_B - fb.accel_bias_B)).norm(), 0.0,
                  1e-14);
    }
    if (a.SampleGps(t, xa, fa) & b.SampleGps(t, xb, fb)) {
      const double ta = a.gps_fix()->t_meas_s;
      const Vec3 ea = a.gps_fix()->p_W - Position(MovingState(ta));
      const Vec3 eb = b.gps_fix()->p_W - Position(MovingState(3.0 * ta + 1.0));
      EXPECT_NEAR((ea - eb).norm(), 0.0, 1e-14);
    }
    const auto za = a.SampleLidar(t, xa), zb = b.SampleLidar(t, xb);
    ASSERT_EQ(za.has_value(), zb.has_value());
    if (za) {
      EXPECT_NEAR((*za - xa[2]) - (*zb - xb[2]), 0.0, 1e-14);
    }
  }
}

TEST(SensorSuite, SameSeedGivesIdenticalReadingsAndAnotherSeedDifferent) {
  SensorSuite a(WithLidar(), SensorRates{}), b(WithLidar(), SensorRates{}),
      c(WithLidar(), SensorRates{});
  a.Reset(5);
  b.Reset(5);
  c.Reset(6);
  const auto ra = RunTicks(a, 0, 1000), rb = RunTicks(b, 0, 1000), rc = RunTicks(c, 0, 1000);
  for (std::size_t i = 0; i < ra.size(); ++i) ASSERT_TRUE(ra[i] == rb[i]) << i;
  const Readings& la = ra.back();
  const Readings& lc = rc.back();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NE(la.gyro_B[i], lc.gyro_B[i]);
    EXPECT_NE(la.euler[i], lc.euler[i]);
    EXPECT_NE(la.accel_B[i], lc.accel_B[i]);
    EXPECT_NE(la.fix.p_W[i], lc.fix.p_W[i]);
  }
  EXPECT_NE(la.lidar, lc.lidar);
}

TEST(SensorSuite, ResetReplaysTheRunAndACopyContinuesIdentically) {
  SensorSuite s(WithLidar(), SensorRates{});
  s.Reset(31);
  const auto first = RunTicks(s, 0, 600);
  s.Reset(31);
  EXPECT_FALSE(s.gps_fix().has_value());
  EXPECT_EQ(s.gyro_B(), Vec3::Zero());
  const auto head = RunTicks(s, 0, 300);
  for (std::size_t i = 0; i < head.size(); ++i) ASSERT_TRUE(head[i] == first[i]) << i;
  SensorSuite copy = s;  // mid-run, with GPS fixes in flight
  const auto tail = RunTicks(s, 300, 300);
  const auto copy_tail = RunTicks(copy, 300, 300);
  for (std::size_t i = 0; i < tail.size(); ++i) {
    ASSERT_TRUE(tail[i] == first[300 + i]) << i;
    ASSERT_TRUE(copy_tail[i] == tail[i]) << i;
  }
}

}  // namespace
}  // namespace rotorlab
