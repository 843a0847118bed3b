// GPS latency and outage (spec §3, D6 of §13), driven on the simulator's 1 kHz grid t_n = n h.
#include "rotorlab/sensors/gps.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "rotorlab/sensors/sensor_suite.h"
#include "sensor_test_util.h"

namespace rotorlab {
namespace {

constexpr double kH = 0.001;

// The simulator's time of physics tick n.
double T(std::int64_t n) {
  return static_cast<double>(n) * kH;
}

struct Delivery {
  std::int64_t tick;
  GpsFix fix;
};

// Calls SampleGps on every physics tick n < steps with the moving truth state; `outage(t)` sets
// the fault. Returns every delivery.
std::vector<Delivery> RunGps(
    SensorSuite& suite, std::int64_t steps,
    const std::function<bool(double)>& outage = [](double) { return false; }) {
  std::vector<Delivery> out;
  for (std::int64_t n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * kH;
    SensorFaults faults;
    faults.gps_outage = outage(t);
    const bool fresh = suite.SampleGps(t, sensor_test::MovingState(t), faults);
    EXPECT_EQ(fresh, suite.gps_new_fix());
    if (fresh) out.push_back({n, *suite.gps_fix()});
  }
  return out;
}

SensorParams NoiseFree(double latency_s) {
  SensorParams p;
  p.noise_free = true;
  p.gps_latency_s = latency_s;
  return p;
}

TEST(GpsLatency, ZeroLatencyDeliversOnTheMeasurementTick) {
  SensorSuite suite(NoiseFree(0.0), SensorRates{});
  const auto d = RunGps(suite, 1000);
  ASSERT_EQ(d.size(), 10u);
  for (std::size_t k = 0; k < d.size(); ++k) {
    EXPECT_EQ(d[k].tick, static_cast<std::int64_t>(100 * k));
    EXPECT_EQ(d[k].fix.t_meas_s, static_cast<double>(d[k].tick) * kH);
    EXPECT_EQ(d[k].fix.p_W, Position(sensor_test::MovingState(d[k].fix.t_meas_s)));
  }
}

TEST(GpsLatency, FixMeasuredAtTArrivesExactlyLLaterWithTheOldPosition) {
  for (const double latency : {0.001, 0.05, 0.1, 0.23, 0.5}) {
    SCOPED_TRACE(latency);
    SensorSuite suite(NoiseFree(latency), SensorRates{});
    const auto d = RunGps(suite, 2000);
    const auto lag_ticks = static_cast<std::int64_t>(std::llround(latency / kH));
    // Measurements at ticks 0, 100, ..., 1900; those with 100 k + lag < 2000 arrive.
    std::size_t expected = 0;
    for (std::int64_t m = 0; m < 2000; m += 100) expected += (m + lag_ticks < 2000) ? 1 : 0;
    ASSERT_EQ(d.size(), expected);
    for (std::size_t k = 0; k < d.size(); ++k) {
      const std::int64_t measured_tick = 100 * static_cast<std::int64_t>(k);
      EXPECT_EQ(d[k].tick, measured_tick + lag_ticks);
      EXPECT_EQ(d[k].fix.t_meas_s, static_cast<double>(measured_tick) * kH);
      // The position at the measurement time, not at delivery.
      EXPECT_EQ(d[k].fix.p_W, Position(sensor_test::MovingState(d[k].fix.t_meas_s)));
      EXPECT_NE(d[k].fix.p_W,
                Position(sensor_test::MovingState(static_cast<double>(d[k].tick) * kH)));
    }
    EXPECT_EQ(suite.gps().dropped_on_overflow(), 0);
  }
}

TEST(GpsLatency, BufferHoldsEveryInFlightFixAtHighRateAndMaximumLatency) {
  SensorRates rates;
  rates.gps_hz = 100.0;
  SensorSuite suite(NoiseFree(kMaxGpsLatency_s), rates);
  const auto d = RunGps(suite, 1500);
  // Measurements every 10 ticks; 50 in flight at once; those measured before tick 1000 arrive.
  ASSERT_EQ(d.size(), 100u);
  for (std::size_t k = 0; k < d.size(); ++k)
    EXPECT_EQ(d[k].tick, static_cast<std::int64_t>(10 * k + 500));
  EXPECT_EQ(suite.gps().dropped_on_overflow(), 0);
  EXPECT_GE(suite.gps().capacity(), 51);
}

TEST(GpsLatency, OverflowDropsTheOldestAndDeliversTheNewest) {
  SensorParams p = NoiseFree(0.5);
  Gps gps(p, 10.0);  // sized for 10 Hz: 7 slots
  ASSERT_EQ(gps.capacity(), 7);
  for (int k = 0; k < 10; ++k) gps.Measure(0.001 * k, Vec3(k, 0, 0), false);  // far too fast
  EXPECT_EQ(gps.dropped_on_overflow(), 3);
  EXPECT_EQ(gps.in_flight(), 7);
  EXPECT_FALSE(gps.Deliver(0.4, false).has_value());
  const auto fix = gps.Deliver(0.5095, false);  // fixes 3..9 all due: the newest wins
  ASSERT_TRUE(fix.has_value());
  EXPECT_EQ(fix->p_W.x(), 9.0);
  EXPECT_EQ(gps.in_flight(), 0);
}

TEST(GpsOutage, NoFixDuringTheWindowAndFixesResumeAfter) {
  SensorSuite suite(NoiseFree(0.0), SensorRates{});
  const auto outage = [](double t) { return t >= 0.3 - 1e-9 && t < 0.6 - 1e-9; };
  std::vector<std::int64_t> ticks;
  for (std::int64_t n = 0; n < 1000; ++n) {
    const double t = static_cast<double>(n) * kH;
    SensorFaults faults;
    faults.gps_outage = outage(t);
    if (suite.SampleGps(t, sensor_test::MovingState(t), faults)) ticks.push_back(n);
    if (faults.gps_outage) {
      EXPECT_FALSE(suite.gps_new_fix());
      ASSERT_TRUE(suite.gps_fix().has_value());
      EXPECT_EQ(suite.gps_fix()->t_meas_s, T(200));  // the last fix before the outage is kept
    }
  }
  EXPECT_EQ(ticks, (std::vector<std::int64_t>{0, 100, 200, 600, 700, 800, 900}));
}

TEST(GpsOutage, WithLatencyFixesMeasuredDuringTheOutageNeverArrive) {
  SensorSuite suite(NoiseFree(0.05), SensorRates{});
  // Outage [0.3, 0.62): the 0.6 fix is measured inside it and would be due after it, at 0.65.
  const auto d = RunGps(suite, 1000, [](double t) { return t >= 0.3 - 1e-9 && t < 0.62 - 1e-9; });
  std::vector<double> measured;
  for (const auto& e : d) measured.push_back(e.fix.t_meas_s);
  // The 0.2 fix arrives at 0.25, before the outage; 0.3 to 0.6 never arrive; 0.7 arrives at 0.75.
  EXPECT_EQ(measured, (std::vector<double>{T(0), T(100), T(200), T(700), T(800), T(900)}));
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d[2].tick, 250);
  EXPECT_EQ(d[3].tick, 750);
}

TEST(GpsOutage, InFlightFixFallingDueDuringAnOutageIsDiscarded) {
  SensorSuite suite(NoiseFree(0.05), SensorRates{});
  // Outage [0.22, 0.27): the 0.2 fix (due 0.25) is lost; the 0.3 fix arrives at 0.35.
  const auto d = RunGps(suite, 500, [](double t) { return t >= 0.22 - 1e-9 && t < 0.27 - 1e-9; });
  std::vector<double> measured;
  for (const auto& e : d) measured.push_back(e.fix.t_meas_s);
  EXPECT_EQ(measured, (std::vector<double>{T(0), T(100), T(300), T(400)}));
  EXPECT_EQ(suite.gps().in_flight(), 0);
}

TEST(GpsOutage, DoesNotShiftTheNoiseOfLaterFixes) {
  const SensorParams p;  // noisy
  SensorSuite clean(p, SensorRates{});
  SensorSuite faulty(p, SensorRates{});
  clean.Reset(77);
  faulty.Reset(77);
  const auto a = RunGps(clean, 1000);
  const auto b = RunGps(faulty, 1000, [](double t) { return t >= 0.3 - 1e-9 && t < 0.6 - 1e-9; });
  ASSERT_EQ(a.size(), 10u);
  ASSERT_EQ(b.size(), 7u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(a[k].fix.p_W, b[k].fix.p_W);
  for (std::size_t k = 3; k < 7; ++k) EXPECT_EQ(a[k + 3].fix.p_W, b[k].fix.p_W);
}

}  // namespace
}  // namespace rotorlab
