// No Sample call allocates (DEVELOPERS.md): the suite is driven for 20 s of 1 kHz ticks with every
// sensor on, GPS latency, an outage and a bias fault, after construction.
#include <gtest/gtest.h>

#include <cstdint>

#include "allocation_counter.h"
#include "rotorlab/sensors/sensor_suite.h"

namespace rotorlab {
namespace {

TEST(SensorsNoAllocation, CountingWorks) {
  testing::StartCountingAllocations();
  double* volatile p = new double(1.0);  // volatile: the new/delete pair must not be elided
  const long n = testing::StopCountingAllocations();
  delete p;
  EXPECT_EQ(n, 1);
}

void ExpectNoAllocation(const SensorParams& p) {
  SensorSuite s(p, SensorRates{});
  StateVector x = StateVector::Zero();
  testing::StartCountingAllocations();
  s.Reset(7);
  int fixes = 0;
  for (std::int64_t n = 0; n < 20'000; ++n) {
    const double t = static_cast<double>(n) * 0.001;
    Position(x) = Vec3(t, -t, 1.0);
    BodyRate(x) = Vec3(0.1, 0.0, -0.1);
    SensorFaults faults;
    faults.gps_outage = t >= 5.0 && t < 7.0;
    if (t >= 10.0) faults.accel_bias_B = Vec3(0.1, 0.0, 0.0);
    s.SampleInner(t, x);
    s.SampleAccelerometer(t, Vec3(0.0, 0.0, 9.81), faults);
    fixes += s.SampleGps(t, x, faults);
    s.SampleLidar(t, x);
  }
  EXPECT_EQ(testing::StopCountingAllocations(), 0) << "heap allocations inside the sensor step";
  EXPECT_GT(fixes, 150);
}

TEST(SensorsNoAllocation, NoisyWithLatencyLidarAndFaults) {
  SensorParams p;
  p.lidar_enabled = true;
  p.gps_latency_s = kMaxGpsLatency_s;
  p.gyro_bias_walk_radps_per_sqrt_s = 0.01;
  p.accel_bias_walk_mps2_per_sqrt_s = 0.01;
  ExpectNoAllocation(p);
}

TEST(SensorsNoAllocation, NoiseFree) {
  SensorParams p;
  p.noise_free = true;
  p.lidar_enabled = true;
  ExpectNoAllocation(p);
}

}  // namespace
}  // namespace rotorlab
