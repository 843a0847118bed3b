// The simulation step allocates nothing after construction (DEVELOPERS.md, issue 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <string>

#include "allocation_counter.h"
#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/sliding_mode_controller.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

// Steps `sim` through its scenario, counting allocations after 200 warm-up steps.
void ExpectNoAllocationInSteps(Simulation& sim, const ScenarioParams& s) {
  SimLog log(LogCapacity(s));
  for (int i = 0; i < 200 && sim.Tick(log); ++i) {
  }
  testing::StartCountingAllocations();
  while (sim.Tick(log)) {
  }
  EXPECT_EQ(testing::StopCountingAllocations(), 0) << "heap allocations inside Simulation::Tick()";
  EXPECT_EQ(sim.status().exit, SimExit::kCompleted);
}

void ExpectNoAllocationInSteps(const ScenarioParams& s) {
  auto controller = MakeScenarioController(s);
  Simulation sim(s, *controller);
  ExpectNoAllocationInSteps(sim, s);
}

TEST(NoAllocation, CountingWorks) {
  testing::StartCountingAllocations();
  double* volatile p = new double(1.0);  // volatile: the new/delete pair must not be elided
  const long n = testing::StopCountingAllocations();
  delete p;
  EXPECT_EQ(n, 1);
}

TEST(NoAllocation, StepWithEveryDisturbance) {
  ScenarioParams s;
  s.horizon_s = 12.0;
  PaperRandomParams d1 = PaperRandomYaw();
  d1.start_s = 1.0;
  WindParams wind;
  wind.start_s = 2.0;
  wind.gust_start_s = 3.0;
  wind.turbulence = TurbulenceModel::kDryden;
  s.disturbances = {d1,
                    wind,
                    PayloadParams{0.2, 4.0, 8.0},
                    RotorLossParams{2, 0.9, 5.0},
                    StepForceParams{6.0, 7.0, Vec3(0.1, 0, 0), Vec3(0, 0, 0.01)},
                    GpsOutageParams{6.0, 1.0},
                    AccelBiasStepParams{7.0, Vec3(0.1, 0, 0)},
                    ParameterMismatchParams{0.1, 0.0, 0.0, 0.0, 0.0}};
  ExpectNoAllocationInSteps(s);
}

TEST(NoAllocation, EveryRegisteredController) {
  for (const ControllerKind* kind : ControllerKinds()) {
    SCOPED_TRACE(kind->name);
    ScenarioParams s;
    s.horizon_s = 4.0;
    s.disturbances = {PaperRandomParams{1.0}};
    s.controller = ControllerConfig(kind->name);
    ExpectNoAllocationInSteps(s);
  }
}

TEST(NoAllocation, DesignModelWithoutMotorLag) {
  ScenarioParams s;
  s.horizon_s = 3.0;
  s.plant.model = PlantModel::kDesign;
  s.plant.motor_lag = false;
  ExpectNoAllocationInSteps(s);
}

// ---------------------------------------------------------------- sensors, estimator, observers

// What the run's sensors and controller did while allocations were counted: plain values, read
// after each Tick() without allocating.
struct FullStackRun {
  long allocations = -1;
  SimExit exit = SimExit::kRunning;
  double end_time_s = 0.0;
  int gps_fixes = 0;  // distinct fixes delivered
  double min_latency_s = std::numeric_limits<double>::infinity();
  double max_latency_s = -std::numeric_limits<double>::infinity();
  double longest_fix_gap_s = 0.0;  // between the measurement times of consecutive fixes
  int lidar_steps = 0;             // steps after which a LiDAR reading was present
  int adapted_steps = 0;           // steps after which some controller gain differed from its base
  // What the simulation actually ran.
  ObserverKind observer = ObserverKind::kNone;
  StateSource state_source = StateSource::kTruth;
  AccelerationInput pe_input = AccelerationInput::kAccelerometer;
};

bool AnyGainAdapted(const SlidingModeController& c) {
  for (int i = 0; i < kSlidingChannelCount; ++i) {
    const auto ch = static_cast<SlidingChannel>(i);
    if (c.gains(ch).k != c.base_gains(ch).k || c.gains(ch).lambda != c.base_gains(ch).lambda) {
      return true;
    }
  }
  return false;
}

FullStackRun RunCounted(const ScenarioParams& s, SlidingModeController& controller) {
  Simulation sim(s, controller);
  SimLog log(LogCapacity(s));
  for (int i = 0; i < 200 && sim.Tick(log); ++i) {
  }
  FullStackRun run;
  // Fixes delivered during the warm-up are not counted.
  double last_t_meas =
      sim.sensors().gps_fix().has_value() ? sim.sensors().gps_fix()->t_meas_s : -1.0;
  const double h = 1.0 / s.rates.physics_hz;
  testing::StartCountingAllocations();
  while (sim.Tick(log)) {
    const SensorSuite& sensors = sim.sensors();
    if (sensors.gps_fix().has_value() && sensors.gps_fix()->t_meas_s != last_t_meas) {
      const double t_meas = sensors.gps_fix()->t_meas_s;
      // Delivered during the step just taken, which started at time() − h.
      const double latency = sim.time() - h - t_meas;
      run.min_latency_s = std::min(run.min_latency_s, latency);
      run.max_latency_s = std::max(run.max_latency_s, latency);
      if (last_t_meas >= 0.0) {
        run.longest_fix_gap_s = std::max(run.longest_fix_gap_s, t_meas - last_t_meas);
      }
      last_t_meas = t_meas;
      ++run.gps_fixes;
    }
    if (sensors.lidar_z().has_value()) ++run.lidar_steps;
    if (AnyGainAdapted(controller)) ++run.adapted_steps;
  }
  run.allocations = testing::StopCountingAllocations();
  run.exit = sim.status().exit;
  run.observer = sim.estimation().observer.kind;
  run.state_source = sim.estimation().state_source;
  run.pe_input = sim.estimator().params().input;
  run.end_time_s = sim.status().end_time_s;
  return run;
}

// The adapted gains stay inside their §11.3 ranges: k ∈ [k_min, k_max], λ ∈ [λ₀, λ₀(1 + γ_λ)].
void ExpectGainsInRange(const SlidingModeController& c) {
  const SlidingAdaptationParams& a = c.params().adaptation;
  for (int i = 0; i < kSlidingChannelCount; ++i) {
    SCOPED_TRACE("channel " + std::to_string(i));
    const auto ch = static_cast<SlidingChannel>(i);
    const double k_min = i < 3 ? a.k_min_position : a.k_min_attitude;
    const double lambda0 = c.base_gains(ch).lambda;
    EXPECT_GE(c.gains(ch).k, k_min);
    EXPECT_LE(c.gains(ch).k, c.base_gains(ch).k);
    EXPECT_GE(c.gains(ch).lambda, lambda0 * (1.0 - 1e-12));
    EXPECT_LE(c.gains(ch).lambda, lambda0 * (1.0 + a.gamma_lambda) * (1.0 + 1e-12));
  }
}

// C-DLSDF (spec §15.2) with the adaptation on: DLSDF-SMC, the LESO on all six channels, the
// estimator as state source, 32 s so the adaptation unfreezes at 10 s.
ScenarioParams AdaptiveDlsdf() {
  ScenarioParams s;
  s.horizon_s = 32.0;
  s.initial.start_on_path = true;
  SlidingModeParams c = DlsdfDefaults();
  c.adaptation.enabled = true;
  s.controller = c;
  s.estimation.state_source = StateSource::kEstimator;
  s.estimation.observer.kind = ObserverChoice::kEso;
  PaperRandomParams d1;
  d1.start_s = 12.0;
  s.disturbances = {d1};
  return s;
}

TEST(NoAllocation, DlsdfWithTheEsoAndAdaptation) {
  const ScenarioParams s = AdaptiveDlsdf();
  ASSERT_TRUE(s.Validate().empty());
  auto controller =
      MakeSlidingModeController(s.controller.Get<SlidingModeParams>(), MakeControllerContext(s));
  const FullStackRun run = RunCounted(s, *controller);
  EXPECT_EQ(run.allocations, 0) << "heap allocations inside Simulation::Tick()";
  EXPECT_EQ(run.exit, SimExit::kCompleted);
  EXPECT_NEAR(run.end_time_s, s.horizon_s, 1e-9);
  // 10 Hz without latency or outage: a fix every 0.1 s, delivered on the step it is measured.
  EXPECT_GE(run.gps_fixes, 300);
  EXPECT_NEAR(run.max_latency_s, 0.0, 1e-9);
  EXPECT_NEAR(run.longest_fix_gap_s, 0.1, 1e-9);
  EXPECT_EQ(run.lidar_steps, 0);
  EXPECT_EQ(run.observer, ObserverKind::kEso);
  EXPECT_EQ(run.state_source, StateSource::kEstimator);
  // The adaptation ran: frozen before freeze_before_s = 10 s, active from the step at t = 10 s on
  // (steps 10000 … 31999 of 1 ms), the gains held where they are by the error guard afterwards.
  EXPECT_GE(run.adapted_steps, 21990);
  EXPECT_LE(run.adapted_steps, 22000);
  ExpectGainsInRange(*controller);
}

// Everything at once: variant B (accelerometer-based) observer, the model-based PE input with the
// bias state, GPS latency, the LiDAR, a GPS outage and an accelerometer bias step in the window.
TEST(NoAllocation, FullStackWithOutageLatencyLidarAndAdaptation) {
  ScenarioParams s = AdaptiveDlsdf();
  s.estimation.observer.kind = ObserverChoice::kAcceleration;
  s.estimation.position_estimator.input = AccelerationInput::kModel;
  s.estimation.position_estimator.estimate_accel_bias = true;
  s.sensors.gps_latency_s = 0.08;
  s.sensors.lidar_enabled = true;
  s.sensors.lidar_hz = 50.0;
  PaperRandomParams d1;
  d1.start_s = 12.0;
  s.disturbances = {d1, GpsOutageParams{14.0, 3.0}, AccelBiasStepParams{20.0, Vec3(0.1, 0, 0)}};
  ASSERT_TRUE(s.Validate().empty());
  auto controller =
      MakeSlidingModeController(s.controller.Get<SlidingModeParams>(), MakeControllerContext(s));
  const FullStackRun run = RunCounted(s, *controller);
  EXPECT_EQ(run.allocations, 0) << "heap allocations inside Simulation::Tick()";
  EXPECT_EQ(run.exit, SimExit::kCompleted);
  EXPECT_NEAR(run.end_time_s, s.horizon_s, 1e-9);
  // Delayed fixes: each delivered 0.08 s after it was measured (to the physics step).
  EXPECT_GE(run.gps_fixes, 250);
  EXPECT_NEAR(run.min_latency_s, 0.08, 1.5e-3);
  EXPECT_NEAR(run.max_latency_s, 0.08, 1.5e-3);
  // The outage: no fix measured for 3 s.
  EXPECT_GE(run.longest_fix_gap_s, 3.0 - 1e-9);
  EXPECT_LE(run.longest_fix_gap_s, 3.0 + 0.1 + 1e-9);
  EXPECT_GT(run.lidar_steps, 0);
  EXPECT_EQ(run.observer, ObserverKind::kAcceleration);
  EXPECT_EQ(run.state_source, StateSource::kEstimator);
  EXPECT_EQ(run.pe_input, AccelerationInput::kModel);
  EXPECT_GE(run.adapted_steps, 21990);
  EXPECT_LE(run.adapted_steps, 22000);
  ExpectGainsInRange(*controller);
}
TEST(NoAllocation, AeroGroundEffectBatteryAndAnyLayout) {
  ScenarioParams s;
  s.horizon_s = 6.0;
  s.airframe = HummingbirdAirframe();
  s.aero.enabled = true;
  s.ground_effect.enabled = true;
  s.battery.enabled = true;
  WindParams wind;
  wind.start_s = 1.0;
  wind.drag_coeff_Nspm.setZero();
  wind.turbulence = TurbulenceModel::kDryden;
  s.disturbances = {wind};
  ExpectNoAllocationInSteps(s);
}

// The step API's Step(), Step(command) and StepRotorSpeeds with the aerodynamics, ground effect
// and the battery on.
TEST(NoAllocation, StepApiWithAeroGroundEffectAndBattery) {
  ScenarioParams s;
  s.horizon_s = 3.0;
  s.airframe = HummingbirdAirframe();
  s.aero.enabled = true;
  s.ground_effect.enabled = true;
  s.battery.enabled = true;
  s.controller = ControllerConfig("dlsdf");
  Simulation sim(s);
  for (int i = 0; i < 100; ++i) sim.Step();
  const Vec4 hover = Vec4::Constant(s.airframe.hover_rotor_speed());
  const Command thrust{s.airframe.hover_thrust_N(), Vec3::Zero()};
  testing::StartCountingAllocations();
  while (!sim.done()) {
    sim.Step();
    sim.Step(thrust, 2);
    sim.StepRotorSpeeds(hover, 2);
  }
  EXPECT_EQ(testing::StopCountingAllocations(), 0) << "heap allocations inside the step API";
  EXPECT_EQ(sim.status().exit, SimExit::kCompleted);
}

TEST(NoAllocation, Replay) {
  ScenarioParams s;
  s.horizon_s = 3.0;
  RotorCommandSchedule c;
  for (int k = 0; k <= 3000; ++k) {
    c.t_s.push_back(0.001 * k);
    c.command_radps.push_back(Vec4::Constant(s.airframe.hover_rotor_speed() * (1.0 + 1e-4 * k)));
  }
  Simulation sim(s, c);
  ExpectNoAllocationInSteps(sim, s);
}

}  // namespace
}  // namespace rotorlab
