#pragma once
// The multi-rate closed loop (spec §5). One physics tick at t_n = n h runs, in this order:
//   1. disturbances and faults for [t_n, t_n+1) are sampled into ExternalEffects;
//   2. the sensors are sampled from the state at t_n (each at its own rate, sensors/README.md);
//   3. on an outer tick: PE predict over the last outer period with the acceleration of the
//      previous outer tick, GPS (and LiDAR) update when a fix is delivered, the position-DO update
//      with Û1 of the previous inner tick;
//   4. on an inner tick: the attitude-DO update with Û of the previous tick, reference,
//      controller (its outer loop flagged on outer ticks), mixer, controller-side motor model
//      (Û for the observers: Ω̂ follows the rotor command through e^{-h/τ_m} over the inner
//      period, Û = the nominal rotor map of Ω̂; without motor lag Û is the mixer output);
//   5. on a log tick: one SimLog row (true state, reference, achieved U, rotor speeds, true d_*,
//      d̂, the PE output and the last GPS fix);
//   6. the plant is integrated to t_n+1 with RK4, inputs held.
// The sensors, the PE and the observer always run; ResolveEstimation (scenario.h) says whether the
// controller sees their output or the truth. With the estimator as state source the controller
// sees p̂, v̂ (PE), η̃ (AHRS) and ω̃ (gyro); before the PE's first fix (GPS latency or an outage at
// take-off) it sees the launch position and velocity of the initial condition.
// With a battery (scenario `battery`), every physics tick loads it with the rotors' shaft power at
// t_n, caps the rotor commands at the speed limit its terminal voltage allows, and after the tick
// draws its current; a run whose charge reaches zero ends with exit battery_empty (in Tick() and
// the step API alike). After each step the state is checked for divergence (spec §2.3); a diverged
// run stops with the reason and time and never logs a non-finite state. Everything is allocated in
// the constructor: Tick() and the Step*() of the step API allocate nothing and do no I/O.
//
// Three ways to drive it:
//   - Tick(log), one physics tick with the controller given to the constructor acting on inner
//     ticks: Simulate() runs a whole scenario this way;
//   - Tick(log) open loop (the constructor with a RotorCommandSchedule, `rotorlab replay`): no
//     controller; on every physics tick the rotor commands are the schedule's row at t_n, clipped
//     to the airframe's rotor-speed limits and mixed as StepRotorSpeeds mixes them (Û and the
//     logged U1..U4 are the nominal rotor map of them); the sensors, the estimator and the observer
//     run as usual. Replay() runs a whole scenario this way;
//   - the step API: Simulation(scenario) owns the scenario's registered controller and its log,
//     and the caller advances it one control period (inner-loop tick) at a time, either letting
//     that controller act (Step()) or supplying the command itself: U1 and the body torques
//     (Step(command)) or the four rotor speeds (StepRotorSpeeds). Each returns the Observation at
//     the next control tick: what a controller would see, the raw sensor readings, the truth, the
//     reference with its derivatives and d̂. Reset(seed) reruns bit for bit. Driven with the
//     commands of a built-in controller, the step API logs exactly what Simulate() logs.

#include <array>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "rotorlab/control/controller.h"
#include "rotorlab/core/external_effects.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/core/state.h"
#include "rotorlab/disturbance/disturbance.h"
#include "rotorlab/dynamics/battery.h"
#include "rotorlab/dynamics/mixer.h"
#include "rotorlab/dynamics/plant.h"
#include "rotorlab/estimation/disturbance_observer_bank.h"
#include "rotorlab/estimation/position_estimator.h"
#include "rotorlab/sensors/sensor_suite.h"
#include "rotorlab/sim/replay.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/trajectory/trajectory.h"

namespace rotorlab {

// kBatteryEmpty: the battery's charge reached zero before the horizon.
enum class SimExit { kRunning, kCompleted, kDiverged, kBatteryEmpty };
const char* SimExitName(SimExit exit);

struct SimStatus {
  SimExit exit = SimExit::kRunning;
  DivergenceReason reason = DivergenceReason::kNone;
  double end_time_s = 0.0;  // time of the last valid state
  std::int64_t steps = 0;   // physics steps taken
};

// Wall-clock cost of the controller's Compute(), excluding the first kWarmupCalls calls (spec M9).
// Non-deterministic by nature: reported, never part of the log.
struct ControllerTiming {
  static constexpr int kWarmupCalls = 100;
  std::int64_t calls = 0;  // timed calls
  double mean_us = 0.0;
  double p99_us = 0.0;
};

struct SimResult {
  SimStatus status;
  ControllerTiming controller_timing;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;  // simulated seconds per wall second
  std::int64_t inner_ticks = 0;
  std::int64_t saturated_ticks = 0;
};

// Rows a SimLog needs for the whole horizon (including the final sample at t = T).
std::size_t LogCapacity(const ScenarioParams& scenario);

// The true state at a control tick.
struct TruthState {
  Vec3 p_W = Vec3::Zero();          // m
  Vec3 v_W = Vec3::Zero();          // m/s
  Vec3 euler = Vec3::Zero();        // (phi, theta, psi) rad, psi wrapped to (-pi, pi]
  Vec3 w_B = Vec3::Zero();          // rad/s
  Vec4 rotor_speed = Vec4::Zero();  // Omega_i rad/s
  // The battery's terminal voltage [V] and state of charge, as logged (NaN without a battery).
  double battery_voltage_V = std::numeric_limits<double>::quiet_NaN();
  double battery_soc = std::numeric_limits<double>::quiet_NaN();
};

// The sensors' latest readings at a control tick (sensors/README.md).
struct SensorReadings {
  Vec3 gyro_B = Vec3::Zero();   // rad/s
  Vec3 euler = Vec3::Zero();    // AHRS (phi, theta, psi) rad
  Vec3 accel_B = Vec3::Zero();  // specific force m/s^2 (the last outer-rate sample)
  bool gps_valid = false;       // a fix has been delivered
  Vec3 gps_p_W = Vec3::Zero();  // the last delivered fix, m
  double gps_t_meas_s = 0.0;    // when it was measured
};

// What the step API reports at each control tick.
struct Observation {
  // Exactly what a registered controller receives: t, whether the outer loop is due, the state
  // it sees (estimator output and gyro by default, the truth with state_source: truth), the
  // reference with its derivatives, d̂ and its error bound.
  ControlInput control;
  SensorReadings sensors;
  TruthState truth;
};

class Simulation;

// A controller that also reads the simulation flying it: the Python module's controllers, whose
// observation carries the true state beside what the controller sees. A Simulation whose
// controller implements this calls AttachSimulation(*this) when it is built (and when Reset(seed)
// rebuilds its controller); the controller may then read state() and time() inside Compute().
class SimulationAware {
 public:
  virtual void AttachSimulation(const Simulation& simulation) = 0;

 protected:
  ~SimulationAware() = default;
};

// How the step API's Simulation keeps its run.
struct StepApiOptions {
  // Log every sample (log(), and Result() plus ScoreRun for the metrics). Without it nothing is
  // logged and no horizon-sized buffer is allocated, neither the log nor the controller's
  // per-call times (the Python environments hold hundreds of simulations at once); log() is then
  // empty and Result() has no controller timing.
  bool keep_log = true;
};

class Simulation {
 public:
  // Validates nothing: call scenario.Validate() first (the config layer does). Builds the plant,
  // mixer, trajectory and disturbances and resets to t = 0. `controller` acts in Tick() and must
  // outlive the simulation.
  Simulation(const ScenarioParams& scenario, Controller& controller);
  // Open loop: the scenario's plant flown with `commands` (kept by reference: it must outlive the
  // simulation); the scenario's controller is not used. The schedule must cover [0, horizon]
  // (config/command_reader.h checks it).
  Simulation(const ScenarioParams& scenario, const RotorCommandSchedule& commands);
  // The step API: builds the scenario's registered controller (scenario.controller) and a log for
  // the whole horizon, and stops at the first control tick (t = 0).
  explicit Simulation(const ScenarioParams& scenario, StepApiOptions options = {});

  // Back to t = 0: initial condition, disturbances reseeded, controller reset (with the step API,
  // Reset(std::nullopt)).
  void Reset();

  // One physics tick. Returns false once the run has ended (horizon reached, diverged or the
  // battery empty); the final sample at t = T is logged when the horizon is reached. Rows reach
  // `log` in blocks of SimLog::kBlockRows (sim_log.h says why): all of them are there once Tick()
  // has returned false; mid-run, FlushLog(log) writes the ones still held (and fences the streamed
  // ones, for a reader on another thread). Reset() drops rows still held.
  bool Tick(SimLog& log);
  void FlushLog(SimLog& log);

  // ---- the step API (owning constructor only) ----
  // Back to t = 0 with the scenario's seed, or `seed` from now on; returns the first observation.
  const Observation& Reset(std::optional<std::uint64_t> seed);
  // One control period with the registered controller acting.
  const Observation& Step();
  // `periods` control periods with the caller's command held: U1 [N] and the body torques [N m]
  // through the mixer (clipped to the rotors' limits like any controller's), or the four rotor
  // speeds [rad/s] (clipped to the airframe's rotor-speed limits; with a battery, every physics
  // tick caps them at its voltage's limit as it does a controller's). A non-finite command or fewer
  // than one period throws std::invalid_argument and nothing is integrated. Once done(), the
  // observation stays that of the last tick.
  const Observation& Step(const Command& command, int periods = 1);
  const Observation& StepRotorSpeeds(const Vec4& rotor_speeds, int periods = 1);
  const Observation& observation() const { return observation_; }
  // The run has ended (horizon reached, diverged or the battery empty): status() says which.
  bool done() const { return status_.exit != SimExit::kRunning; }
  // Whether the last applied command was clipped by the mixer or the rotor-speed limits.
  bool last_command_saturated() const { return mix_.saturated; }
  // The step API's log (every row once done(); FlushLog semantics before).
  const SimLog& log();
  // Status, controller cost and wall time of the step API's run so far, as Simulate() reports.
  SimResult Result() const;

  const SimStatus& status() const { return status_; }
  const StateVector& state() const { return x_; }
  double time() const { return static_cast<double>(n_) * h_; }
  std::int64_t inner_ticks() const { return inner_ticks_; }
  std::int64_t saturated_ticks() const { return saturated_ticks_; }
  // Raw per-call controller times [ns], excluding warm-up (valid for timed calls only).
  const std::vector<double>& controller_times_ns() const { return controller_ns_; }
  std::int64_t timed_calls() const { return timed_calls_; }
  const QuadrotorParams& controller_model() const { return controller_model_; }
  const ResolvedEstimation& estimation() const { return resolved_; }
  const SensorSuite& sensors() const { return sensors_; }
  const PositionEstimator& estimator() const { return estimator_; }
  const DisturbanceObserverBank& observers() const { return observers_; }
  // What the controller saw on the last inner tick, and the applied input Û of the motor model.
  const ControlInput& last_control_input() const { return control_input_; }
  const Command& applied_input_estimate() const { return applied_hat_; }
  // The battery after the last step (nullptr without one).
  const Battery* battery() const { return battery_on_ ? &battery_ : nullptr; }

 private:
  Simulation(const ScenarioParams& scenario, std::unique_ptr<Controller> owned,
             Controller* external, const RotorCommandSchedule* commands, StepApiOptions options);
  void ResetState();
  void AttachController();  // SimulationAware
  enum class TickPhase { kEnded, kControl, kNoControl };
  // The physics tick up to the controller's input on an inner tick (kControl: the command is due),
  // the command's mixing, and the rest of the tick. Tick() is the three in a row.
  TickPhase BeginTick(SimLog& log);
  void ApplyMix();
  bool FinishTick(SimLog& log);
  // The controller's command, its cost recorded for M9.
  Command TimedCompute();
  // Step API: up to the next control tick (or the end), then the observation there.
  void AdvanceToControlTick();
  void FillObservation();
  void RequireOwned(const char* what) const;
  // Rotor-speed commands clipped to the airframe's limits, with the thrusts and the achieved
  // command of the nominal rotor map (StepRotorSpeeds and a replay).
  MixerOutput MixRotorSpeeds(const Vec4& rotor_speeds) const;
  const Observation& HoldMix(const MixerOutput& mixed, int periods,
                             std::chrono::steady_clock::time_point start);
  // A replay's mix for the tick at t (advances replay_row_).
  void MixReplayCommand(double t);
  // Loads the battery with the rotors' shaft power at t_n and caps the rotor command at its limit.
  void ApplyBattery();
  void Finish(SimExit exit, DivergenceReason reason, double t, SimLog& log);
  // `trig` is CalcEulerTrig of the current state's angles; aero_ holds what the aerodynamics and
  // the ground add at the state.
  void LogRow(SimLog& log, double t, const StateVector& xdot, const EulerTrig& trig);
  // The derivative at the current state; on a log tick of a plant with aerodynamics or ground
  // effect it also updates aero_ (one evaluation for both).
  StateVector DerivativeForStep(const EulerTrig& trig, bool log_tick);
  void AppendStagedRows(SimLog& log);
  void RunOuterEstimation(double t, const Vec3& f_B_true, const std::optional<double>& lidar_z);
  // The specific force the accelerometer sees at an outer tick: the mean over the period just
  // ended (accel_averaging) or the value at t_n.
  Vec3 AccelerometerInputB();
  void RunAttitudeObserver();
  void UpdateMotorModel();

  ScenarioParams scenario_;
  std::unique_ptr<Controller> owned_controller_;  // the step API's
  Controller* controller_;                        // null in a replay
  const RotorCommandSchedule* commands_;          // null in a closed loop
  QuadrotorParams controller_model_;
  ResolvedEstimation resolved_;
  QuadrotorPlant plant_;
  Mixer mixer_;
  SensorSuite sensors_;
  PositionEstimator estimator_;
  DisturbanceObserverBank observers_;
  std::unique_ptr<Trajectory> trajectory_;
  std::vector<std::unique_ptr<Disturbance>> disturbances_;

  double h_;
  double inner_dt_, outer_dt_;
  std::int64_t total_steps_;
  int inner_every_, outer_every_, log_every_;
  double motor_decay_;  // e^{-inner_dt/τ_m} of the controller-side motor model
  Battery battery_;
  bool battery_on_;
  bool aero_outputs_;      // the plant's aerodynamics or ground effect are on
  PlantAeroOutputs aero_;  // their force, moment and factor at the last logged state
  double max_rotor_speed_, min_rotor_speed_;  // the airframe's limits (battery, replay)
  std::size_t replay_row_ = 0;

  StateVector x_;
  PlantInput input_;
  MixerOutput mix_;
  Reference ref_;
  ControlInput control_input_;
  // The measured (or, with the truth source, true) attitude and body rate of the current tick.
  Vec3 euler_seen_ = Vec3::Zero();
  Vec3 w_seen_B_ = Vec3::Zero();
  Vec3 launch_p_W_ = Vec3::Zero();
  Vec3 launch_v_W_ = Vec3::Zero();
  Vec4 rotor_speed_hat_ = Vec4::Zero();  // Ω̂ of the controller-side motor model
  Command applied_hat_;                  // Û
  Vec3 pe_input_W_ = Vec3::Zero();       // a_W for the next PE predict (point-sampled input)
  bool have_pe_input_ = false;
  Vec3 specific_force_sum_B_ = Vec3::Zero();  // Σ f_B over the physics steps since the last
  int specific_force_count_ = 0;              // accelerometer sample (accel_averaging)
  Vec3 euler_at_last_accel_ = Vec3::Zero();   // AHRS reading at the previous outer tick
  std::int64_t n_ = 0;
  // n_ modulo inner_every_, outer_every_ and log_every_, counted rather than divided (three 64-bit
  // divisions per step were a measurable part of it).
  int inner_phase_ = 0, outer_phase_ = 0, log_phase_ = 0;
  SimStatus status_;
  std::int64_t inner_ticks_ = 0;
  std::int64_t saturated_ticks_ = 0;
  std::int64_t compute_calls_ = 0;
  std::int64_t timed_calls_ = 0;
  std::vector<double> controller_ns_;
  // Logged rows not yet appended to the log.
  std::array<LogRowValues, SimLog::kBlockRows> staged_;
  std::size_t staged_rows_ = 0;
  // Step API state.
  bool owning_ = false;
  std::unique_ptr<SimLog> owned_log_;
  Observation observation_;
  double step_wall_s_ = 0.0;
};

// The controller's context for a scenario: its airframe model (the nominal airframe under any D5
// mismatch) and the loop periods. One definition, used by the simulator and by every caller.
ControllerContext MakeControllerContext(const ScenarioParams& scenario);
// The scenario's controller, built from scenario.controller with MakeControllerContext().
std::unique_ptr<Controller> MakeScenarioController(const ScenarioParams& scenario);

// Runs the whole scenario into `log` (reserved here) and measures wall time and controller cost.
SimResult Simulate(const ScenarioParams& scenario, Controller& controller, SimLog& log);
// The same, open loop: the scenario's plant flown with `commands` (no controller).
SimResult Replay(const ScenarioParams& scenario, const RotorCommandSchedule& commands, SimLog& log);

}  // namespace rotorlab
