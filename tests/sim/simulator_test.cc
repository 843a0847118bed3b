#include "rotorlab/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/pd_controller.h"

namespace rotorlab {
namespace {

ScenarioParams ShortHelix(double horizon = 20.0) {
  ScenarioParams s;
  s.estimation.state_source = StateSource::kTruth;
  s.name = "test-helix";
  s.horizon_s = horizon;
  return s;
}

SimLog RunScenario(const ScenarioParams& s, SimResult* result = nullptr) {
  auto controller = MakeScenarioController(s);
  SimLog log;
  const SimResult r = Simulate(s, *controller, log);
  if (result) *result = r;
  return log;
}

bool BitwiseEqual(const SimLog& a, const SimLog& b) {
  if (a.rows() != b.rows()) return false;
  for (std::size_t c = 0; c < kLogColumnCount; ++c) {
    const auto ca = a.column(static_cast<LogColumn>(c));
    const auto cb = b.column(static_cast<LogColumn>(c));
    if (std::memcmp(ca.data(), cb.data(), ca.size() * sizeof(double)) != 0) return false;
  }
  return true;
}

TEST(Simulator, HoverAtRestStaysAtRest) {
  ScenarioParams s;
  s.estimation.state_source = StateSource::kTruth;
  s.horizon_s = 5.0;
  s.trajectory = HoverParams{Vec3::Zero(), 0.0, 0.0, 1.0};
  SimResult r;
  const SimLog log = RunScenario(s, &r);
  EXPECT_EQ(r.status.exit, SimExit::kCompleted);
  ASSERT_EQ(log.rows(), 5001u);
  for (std::size_t i = 0; i < log.rows(); ++i) {
    ASSERT_NEAR(log.at(i, LogColumn::kZ), 0.0, 1e-9);
    ASSERT_NEAR(log.at(i, LogColumn::kU1), s.airframe.hover_thrust_N(), 1e-9);
    ASSERT_NEAR(log.at(i, LogColumn::kOmega1), s.airframe.hover_rotor_speed(), 1e-9);
    ASSERT_NEAR(log.at(i, LogColumn::kDz), 0.0, 1e-9);
  }
}

TEST(Simulator, LogTimesAndRowsFollowLogRate) {
  ScenarioParams s = ShortHelix(2.0);
  s.rates.log_hz = 100.0;
  const SimLog log = RunScenario(s);
  ASSERT_EQ(log.rows(), 201u);
  EXPECT_DOUBLE_EQ(log.at(0, LogColumn::kT), 0.0);
  EXPECT_NEAR(log.at(1, LogColumn::kT), 0.01, 1e-15);
  EXPECT_NEAR(log.at(200, LogColumn::kT), 2.0, 1e-12);
}

TEST(Simulator, PdTracksTheHelixWithTrueStates) {
  ScenarioParams s = ShortHelix(60.0);
  SimResult r;
  const SimLog log = RunScenario(s, &r);
  ASSERT_EQ(r.status.exit, SimExit::kCompleted);
  // Steady state over the last 10 s: the error must be small (no noise, no disturbance).
  double sum_sq = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    if (log.at(i, LogColumn::kT) < 50.0) continue;
    const double ex = log.at(i, LogColumn::kXRef) - log.at(i, LogColumn::kX);
    const double ey = log.at(i, LogColumn::kYRef) - log.at(i, LogColumn::kY);
    const double ez = log.at(i, LogColumn::kZRef) - log.at(i, LogColumn::kZ);
    sum_sq += ex * ex + ey * ey + ez * ez;
    ++n;
  }
  EXPECT_LT(std::sqrt(sum_sq / static_cast<double>(n)), 0.02);
}

TEST(Simulator, SameSeedBitIdenticalDifferentSeedDifferent) {
  ScenarioParams s = ShortHelix(30.0);
  s.disturbances.push_back(PaperRandomParams{});
  const SimLog a = RunScenario(s);
  const SimLog b = RunScenario(s);
  EXPECT_TRUE(BitwiseEqual(a, b));
  s.seed = 2;
  const SimLog c = RunScenario(s);
  EXPECT_FALSE(BitwiseEqual(a, c));
}

// A reused log keeps its storage without refilling it (issue 8: refilling 42 MB cost more than
// scoring a run), which relies on the simulator setting every column of every row it logs: a
// second run into the same log gives the bits of a run into a fresh one.
TEST(Simulator, ReusedLogIsOverwrittenInEveryColumn) {
  ScenarioParams s = ShortHelix(2.0);
  s.disturbances.push_back(PaperRandomParams{});
  s.estimation.state_source = StateSource::kEstimator;  // NaN estimates before the first fix
  const SimLog fresh = RunScenario(s);
  SimLog reused(LogCapacity(s));
  while (reused.BeginRow()) {
    for (std::size_t c = 0; c < kLogColumnCount; ++c) reused.Set(static_cast<LogColumn>(c), -7.5);
  }
  auto controller = MakeScenarioController(s);
  Simulate(s, *controller, reused);
  ASSERT_EQ(reused.capacity(), LogCapacity(s));
  EXPECT_TRUE(BitwiseEqual(reused, fresh));
}

TEST(Simulator, DisturbanceColumnsAreTheTrueChannelDisturbance) {
  // A constant 1.1 N force in x from t = 1 s on the nominal mass gives d_x = 1.1/m exactly.
  ScenarioParams s = ShortHelix(3.0);
  StepForceParams step;
  step.start_s = 1.0;
  step.force_N = Vec3(1.1, 0.0, 0.0);
  s.disturbances.push_back(step);
  const SimLog log = RunScenario(s);
  for (std::size_t i = 0; i < log.rows(); ++i) {
    const double t = log.at(i, LogColumn::kT);
    const double expected = t >= 1.0 - 1e-9 ? 1.1 / s.airframe.mass_kg : 0.0;
    ASSERT_NEAR(log.at(i, LogColumn::kDx), expected, 1e-9) << "t = " << t;
  }
}

TEST(Simulator, DivergenceEndsTheRunWithAReasonAndNoGarbage) {
  ScenarioParams s = ShortHelix(20.0);
  PdParams wild;
  wild.attitude_kp = Vec3(-50.0, -50.0, 10.0);  // positive feedback on attitude: unstable
  s.controller = wild;
  // Validate() rejects negative gains, but the simulator must still end cleanly when handed them.
  SimResult r;
  const SimLog log = RunScenario(s, &r);
  EXPECT_EQ(r.status.exit, SimExit::kDiverged);
  EXPECT_NE(r.status.reason, DivergenceReason::kNone);
  EXPECT_LT(r.status.end_time_s, 20.0);
  for (std::size_t c = 0; c < kLogColumnCount; ++c) {
    for (double v : log.column(static_cast<LogColumn>(c))) ASSERT_TRUE(std::isfinite(v));
  }
  EXPECT_NEAR(log.at(log.rows() - 1, LogColumn::kT), r.status.end_time_s, 1e-9);
}

TEST(Simulator, StartOnPathStartsOnTheReference) {
  ScenarioParams s = ShortHelix(1.0);
  s.initial.start_on_path = true;
  const SimLog log = RunScenario(s);
  EXPECT_NEAR(log.at(0, LogColumn::kX), 2.0, 1e-12);
  EXPECT_NEAR(log.at(0, LogColumn::kZ), 1.0, 1e-12);
  EXPECT_NEAR(log.at(0, LogColumn::kVy), 2.0 * 2.0 * kPi / 25.0, 1e-12);
}

TEST(Simulator, InnerLoopRunsAtItsRate) {
  // With a 100-Hz inner loop the logged (achieved) command changes at most every 10 physics steps.
  ScenarioParams s = ShortHelix(2.0);
  s.rates.inner_hz = 100.0;
  const SimLog log = RunScenario(s);
  for (std::size_t i = 1; i < log.rows() - 1; ++i) {
    if (i % 10 != 0) {
      ASSERT_EQ(log.at(i, LogColumn::kU1), log.at(i - 1, LogColumn::kU1)) << i;
    }
  }
}

TEST(Simulator, ResetReproducesTheRun) {
  ScenarioParams s = ShortHelix(5.0);
  s.disturbances.push_back(PaperRandomParams{1.0});
  auto controller = MakeScenarioController(s);
  Simulation sim(s, *controller);
  SimLog a(LogCapacity(s)), b(LogCapacity(s));
  while (sim.Tick(a)) {
  }
  sim.Reset();
  while (sim.Tick(b)) {
  }
  EXPECT_TRUE(BitwiseEqual(a, b));
}

TEST(Simulator, ControllerTimingIsMeasured) {
  SimResult r;
  RunScenario(ShortHelix(2.0), &r);
  EXPECT_EQ(r.controller_timing.calls, 1000 - ControllerTiming::kWarmupCalls);
  EXPECT_GT(r.controller_timing.mean_us, 0.0);
  EXPECT_GE(r.controller_timing.p99_us, 0.0);
  EXPECT_TRUE(std::isfinite(r.real_time_factor));
}

}  // namespace
}  // namespace rotorlab
