#include "rotorlab/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/pd_controller.h"
#include "sim_runs.h"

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
  return testing::SimulateToLog(s, result);
}

using testing::BitwiseEqual;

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
    const auto column = static_cast<LogColumn>(c);
    // Without a battery its two columns are nan by definition (docs/log-format.md).
    if (column == LogColumn::kBatteryVoltage || column == LogColumn::kBatterySoc) continue;
    for (double v : log.column(column)) ASSERT_TRUE(std::isfinite(v));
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

// ---------------------------------------------------------------- issue 19

// Every controller flies every rotor layout: each returns U1 and body torques, the mixer maps them
// through the layout's allocation.
TEST(Simulator, EveryControllerFliesEveryLayout) {
  QuadrotorParams x = PaperAirframe();
  x.rotor_layout = RotorLayout::kX;
  x.rotor_directions = Vec4(1, -1, 1, -1);
  QuadrotorParams skewed = PaperAirframe();
  skewed.rotor_layout = RotorLayout::kExplicit;
  skewed.rotor_positions_m << 0.22, 0.08, 0.0,  //
      0.05, -0.26, 0.01,                        //
      -0.24, -0.05, 0.0,                        //
      -0.02, 0.21, -0.01;
  for (const ControllerKind* kind : ControllerKinds()) {
    for (const QuadrotorParams& airframe : {x, skewed}) {
      SCOPED_TRACE(kind->name + " " + std::string(RotorLayoutName(airframe.rotor_layout)));
      ScenarioParams s;
      s.estimation.state_source = StateSource::kTruth;
      s.horizon_s = 15.0;
      s.airframe = airframe;
      s.trajectory = HoverParams{};
      s.controller = ControllerConfig(kind->name);
      ASSERT_TRUE(s.Validate().empty()) << FormatIssue(s.Validate().front());
      SimResult r;
      const SimLog log = RunScenario(s, &r);
      ASSERT_EQ(r.status.exit, SimExit::kCompleted);
      const std::size_t k = log.rows() - 1;
      const Vec3 p(log.at(k, LogColumn::kX), log.at(k, LogColumn::kY), log.at(k, LogColumn::kZ));
      EXPECT_LT((p - Vec3(1, 0, 1)).norm(), 0.05) << "final position " << p.transpose();
    }
  }
}

ScenarioParams BatteryHover() {
  ScenarioParams s;
  s.estimation.state_source = StateSource::kTruth;
  s.horizon_s = 20.0;
  s.trajectory = HoverParams{};
  s.battery.enabled = true;
  return s;
}

TEST(Simulator, BatteryIsLoggedAndSagsUnderLoad) {
  const ScenarioParams s = BatteryHover();
  SimResult r;
  const SimLog log = RunScenario(s, &r);
  ASSERT_EQ(r.status.exit, SimExit::kCompleted);
  const std::size_t k = log.rows() - 1;
  const Battery reference(s.battery);
  const double soc = log.at(k, LogColumn::kBatterySoc);
  EXPECT_LT(soc, 1.0);
  EXPECT_GT(soc, 0.9);
  EXPECT_LT(log.at(k, LogColumn::kBatteryVoltage), reference.OpenCircuitVoltage(soc));
  EXPECT_GT(log.at(k, LogColumn::kBatteryVoltage), 0.9 * reference.OpenCircuitVoltage(soc));
  for (std::size_t i = 1; i < log.rows(); ++i) {
    ASSERT_LE(log.at(i, LogColumn::kBatterySoc), log.at(i - 1, LogColumn::kBatterySoc));
  }
  // Hover draws P = 4 K_d Omega_h^3 / efficiency; the charge used is its integral over V.
  const double omega = s.airframe.hover_rotor_speed();
  const double p = 4.0 * s.airframe.drag_coeff * omega * omega * omega / s.battery.efficiency;
  const double used = (1.0 - soc) * s.battery.capacity_mAh * 3.6;
  const double expected = p / log.at(k, LogColumn::kBatteryVoltage) * s.horizon_s;
  EXPECT_NEAR(used, expected, 0.05 * expected);
}

TEST(Simulator, AnEmptyBatteryEndsTheRun) {
  ScenarioParams s = BatteryHover();
  s.battery.capacity_mAh = 10.0;  // about 2.5 s of hover at 15 A
  SimResult r;
  const SimLog log = RunScenario(s, &r);
  EXPECT_EQ(r.status.exit, SimExit::kBatteryEmpty);
  EXPECT_STREQ(SimExitName(r.status.exit), "battery_empty");
  EXPECT_LT(r.status.end_time_s, 5.0);
  EXPECT_GT(r.status.end_time_s, 1.0);
  EXPECT_NEAR(log.at(log.rows() - 1, LogColumn::kT), r.status.end_time_s, 1e-9);
  EXPECT_GT(log.at(log.rows() - 1, LogColumn::kBatterySoc), 0.0);
}

TEST(Simulator, VoltageSagCapsTheRotorSpeeds) {
  // A pack whose resistance sags the voltage hard under load cannot give the airframe's top speed:
  // with instant rotors every rotor stays at or below Omega_max V / V_full, and a hard climb sits
  // on that limit.
  ScenarioParams s = BatteryHover();
  s.horizon_s = 3.0;
  s.plant.motor_lag = false;
  s.battery.internal_resistance_ohm = 3.0;
  s.trajectory = HoverParams{Vec3(0, 0, 3)};  // climb hard: the mixer asks for the top speed
  const SimLog log = RunScenario(s);
  const double omega_max = s.airframe.max_rotor_speed();
  const double v_full = s.battery.cell_count * s.battery.ocv_per_cell_V[10];
  int on_limit = 0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    const double limit = omega_max * log.at(i, LogColumn::kBatteryVoltage) / v_full;
    for (LogColumn c :
         {LogColumn::kOmega1, LogColumn::kOmega2, LogColumn::kOmega3, LogColumn::kOmega4}) {
      ASSERT_LE(log.at(i, c), limit * (1.0 + 1e-12)) << "t = " << log.at(i, LogColumn::kT);
      on_limit += log.at(i, c) > limit * (1.0 - 1e-12);
    }
  }
  EXPECT_GT(on_limit, 100);
  EXPECT_LT(log.at(10, LogColumn::kBatteryVoltage), 0.9 * v_full);
}

TEST(Simulator, AeroOffLogsZerosAndNoBatteryLogsNan) {
  const SimLog log = RunScenario(ShortHelix(1.0));
  EXPECT_EQ(log.at(500, LogColumn::kAeroFx), 0.0);
  EXPECT_EQ(log.at(500, LogColumn::kAeroMz), 0.0);
  EXPECT_EQ(log.at(500, LogColumn::kGroundEffect), 1.0);
  EXPECT_TRUE(std::isnan(log.at(500, LogColumn::kBatteryVoltage)));
  EXPECT_TRUE(std::isnan(log.at(500, LogColumn::kBatterySoc)));
}

TEST(Simulator, ReplayFollowsTheSchedule) {
  ScenarioParams s;
  s.horizon_s = 0.05;
  s.plant.motor_lag = false;
  s.initial.position_m = Vec3(0, 0, 5);
  RotorCommandSchedule c;
  const double w = s.airframe.hover_rotor_speed();
  c.t_s = {0.0, 0.02, 0.05};
  c.command_radps = {Vec4::Constant(w), Vec4(w, 1e6, w, w), Vec4::Constant(w)};
  SimLog log;
  const SimResult r = Replay(s, c, log);
  ASSERT_EQ(r.status.exit, SimExit::kCompleted);
  ASSERT_EQ(log.rows(), 51u);
  EXPECT_EQ(log.at(19, LogColumn::kOmega2), w);
  // Row 2 is clipped to the airframe's limit, and counted as saturated.
  EXPECT_EQ(log.at(20, LogColumn::kOmega2), s.airframe.max_rotor_speed());
  EXPECT_EQ(log.at(20, LogColumn::kSaturated), 1.0);
  EXPECT_EQ(log.at(19, LogColumn::kSaturated), 0.0);
  EXPECT_GT(r.saturated_ticks, 0);
  // Hover speeds at rest in still air: nothing moves until the step.
  EXPECT_NEAR(log.at(19, LogColumn::kZ), 5.0, 1e-12);
}

}  // namespace
}  // namespace rotorlab
