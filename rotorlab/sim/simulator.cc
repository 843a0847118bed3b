#include "rotorlab/sim/simulator.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/laws/attitude_errors.h"
#include "rotorlab/core/rotation.h"
#include "rotorlab/estimation/acceleration.h"
#include "rotorlab/sim/run_memory.h"

namespace rotorlab {

const char* SimExitName(SimExit exit) {
  switch (exit) {
    case SimExit::kRunning:
      return "running";
    case SimExit::kCompleted:
      return "completed";
    case SimExit::kDiverged:
      return "diverged";
    case SimExit::kBatteryEmpty:
      return "battery_empty";
  }
  return "unknown";
}

namespace {

std::int64_t TotalSteps(const ScenarioParams& s) {
  return static_cast<std::int64_t>(std::llround(s.horizon_s * s.rates.physics_hz));
}

SensorRates MakeSensorRates(const RateParams& r) {
  SensorRates rates;
  rates.inner_hz = r.inner_hz;
  rates.outer_hz = r.outer_hz;
  rates.gps_hz = r.gps_hz;
  return rates;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

ControllerContext MakeControllerContext(const ScenarioParams& s) {
  ControllerContext c;
  c.model = ApplyParameterMismatch(s.disturbances, s.airframe, s.seed);
  c.inner_dt_s = 1.0 / s.rates.inner_hz;
  c.outer_dt_s = 1.0 / s.rates.outer_hz;
  return c;
}

std::unique_ptr<Controller> MakeScenarioController(const ScenarioParams& scenario) {
  return MakeController(scenario.controller, MakeControllerContext(scenario));
}

std::size_t LogCapacity(const ScenarioParams& scenario) {
  return static_cast<std::size_t>(TotalSteps(scenario) / scenario.rates.log_every()) + 2;
}

RunMemory RunMemoryOf(const ScenarioParams& scenario) {
  RunMemory m;
  m.log_rows = LogCapacity(scenario);
  const std::uint64_t stride = (m.log_rows + SimLog::kBlockRows - 1) / SimLog::kBlockRows *
                               SimLog::kBlockRows;  // SimLog::Reserve
  m.log_bytes = stride * kLogColumnCount * sizeof(double);
  // controller_ns_ (one double per inner tick) and Summarize's copy of it.
  const std::uint64_t calls =
      static_cast<std::uint64_t>(TotalSteps(scenario) / scenario.rates.inner_every() + 2);
  m.other_bytes = calls * 2 * sizeof(double);
  return m;
}

Simulation::Simulation(const ScenarioParams& scenario, Controller& controller)
    : Simulation(scenario, nullptr, &controller, nullptr, StepApiOptions{}) {}

Simulation::Simulation(const ScenarioParams& scenario, const RotorCommandSchedule& commands)
    : Simulation(scenario, nullptr, nullptr, &commands, StepApiOptions{}) {}

Simulation::Simulation(const ScenarioParams& scenario, StepApiOptions options)
    : Simulation(scenario, MakeScenarioController(scenario), nullptr, nullptr, options) {}

Simulation::Simulation(const ScenarioParams& scenario, std::unique_ptr<Controller> owned,
                       Controller* external, const RotorCommandSchedule* commands,
                       StepApiOptions options)
    : scenario_(scenario),
      owned_controller_(std::move(owned)),
      controller_(external != nullptr ? external : owned_controller_.get()),
      commands_(commands),
      controller_model_(MakeControllerContext(scenario).model),
      resolved_(ResolveEstimation(scenario)),
      plant_(scenario.airframe, ResolvedPlantOptions(scenario), scenario.aero,
             scenario.ground_effect),
      mixer_(controller_model_),
      sensors_(scenario.sensors, MakeSensorRates(scenario.rates)),
      estimator_(scenario.estimation.position_estimator, 0.0),
      observers_(resolved_.observer, 1.0 / scenario.rates.outer_hz, 1.0 / scenario.rates.inner_hz,
                 controller_model_.gravity_mps2),
      trajectory_(MakeTrajectory(scenario.trajectory)),
      h_(1.0 / scenario.rates.physics_hz),
      inner_dt_(1.0 / scenario.rates.inner_hz),
      outer_dt_(1.0 / scenario.rates.outer_hz),
      total_steps_(TotalSteps(scenario)),
      inner_every_(scenario.rates.inner_every()),
      outer_every_(scenario.rates.outer_every()),
      log_every_(scenario.rates.log_every()),
      motor_decay_(controller_model_.motor_time_constant_s > 0.0
                       ? std::exp(-inner_dt_ / controller_model_.motor_time_constant_s)
                       : 0.0),
      battery_(scenario.battery),
      battery_on_(scenario.battery.enabled),
      aero_outputs_(plant_.rotor_model() != RotorModel::kPaper &&
                    plant_.rotor_model() != RotorModel::kGeometry),
      max_rotor_speed_(scenario.airframe.max_rotor_speed()),
      min_rotor_speed_(scenario.airframe.min_rotor_speed()) {
  for (std::size_t i = 0; i < scenario.disturbances.size(); ++i) {
    auto d = MakeDisturbance(scenario.disturbances[i], scenario.airframe, static_cast<int>(i));
    if (d) disturbances_.push_back(std::move(d));
  }
  AttachController();
  if (options.keep_log) {
    controller_ns_.resize(static_cast<std::size_t>(total_steps_ / inner_every_ + 2));
  }
  ResetState();
  if (external == nullptr && commands == nullptr) {
    owning_ = true;
    owned_log_ = std::make_unique<SimLog>();
    if (options.keep_log) owned_log_->Reserve(LogCapacity(scenario));
    AdvanceToControlTick();
  }
}

void Simulation::AttachController() {
  if (auto* aware = dynamic_cast<SimulationAware*>(controller_)) aware->AttachSimulation(*this);
}

void Simulation::Reset() {
  if (owning_) {
    Reset(std::nullopt);
  } else {
    ResetState();
  }
}

void Simulation::ResetState() {
  n_ = 0;
  inner_phase_ = outer_phase_ = log_phase_ = 0;
  staged_rows_ = 0;
  status_ = SimStatus{};
  inner_ticks_ = saturated_ticks_ = compute_calls_ = timed_calls_ = 0;
  for (auto& d : disturbances_) d->Reset(scenario_.seed);
  sensors_.Reset(scenario_.seed);
  estimator_.Reset(0.0);
  observers_.Reset();
  if (controller_ != nullptr) controller_->Reset();
  battery_.Reset();
  aero_ = PlantAeroOutputs{};
  replay_row_ = 0;

  x_ = plant_.HoverState();
  const auto& ic = scenario_.initial;
  if (ic.start_on_path) {
    const Reference r0 = trajectory_->Sample(0.0);
    Position(x_) = r0.p_W;
    Velocity(x_) = r0.v_W;
    Euler(x_) = Vec3(0.0, 0.0, r0.yaw);
  } else {
    Position(x_) = ic.position_m;
    Velocity(x_) = ic.velocity_mps;
    Euler(x_) = ic.euler_rad;
  }
  input_ = PlantInput{};
  input_.rotor_speed_cmd = RotorSpeed(x_);
  mix_ = MixerOutput{};
  mix_.rotor_speed_cmd = RotorSpeed(x_);
  mix_.achieved = mixer_.Forward(RotorSpeed(x_));
  ref_ = trajectory_->Sample(0.0);

  launch_p_W_ = Position(x_);
  launch_v_W_ = Velocity(x_);
  euler_seen_ = Euler(x_);
  w_seen_B_ = BodyRate(x_);
  rotor_speed_hat_ = RotorSpeed(x_);
  applied_hat_ = mix_.achieved;
  pe_input_W_.setZero();
  have_pe_input_ = false;
  specific_force_sum_B_.setZero();
  specific_force_count_ = 0;
  euler_at_last_accel_ = Euler(x_);
  control_input_ = ControlInput{};
}

Vec3 Simulation::AccelerometerInputB() {
  if (scenario_.sensors.accel_averaging && specific_force_count_ > 0) {
    const Vec3 mean = specific_force_sum_B_ / static_cast<double>(specific_force_count_);
    specific_force_sum_B_.setZero();
    specific_force_count_ = 0;
    return mean;
  }
  specific_force_sum_B_.setZero();
  specific_force_count_ = 0;
  const StateVector xdot = plant_.CalcDerivatives(x_, input_);
  return plant_.CalcSpecificForceB(x_, xdot);
}

void Simulation::RunOuterEstimation(double t, const Vec3& f_B_true,
                                    const std::optional<double>& lidar_z) {
  const double g = controller_model_.gravity_mps2;
  const double m = controller_model_.mass_kg;
  const Vec3 f_B_meas = sensors_.accel_B();
  const Vec3& euler_meas = sensors_.euler();
  const bool model_input =
      scenario_.estimation.position_estimator.input == AccelerationInput::kModel;

  // PE: predict over the outer period that just ended, then apply the fixes delivered now (a
  // delayed fix is replayed from its measurement time). An averaging accelerometer's reading is
  // the mean over exactly that period, rotated with the attitude at its midpoint; a point sample
  // (and the model input) is the value of the previous outer tick, held.
  if (t > 0.0 && scenario_.sensors.accel_averaging && !model_input) {
    const Vec3 euler_mid = 0.5 * (euler_at_last_accel_ + euler_meas);
    estimator_.Predict(WorldAccelerationFromImu(euler_mid, f_B_meas, g), outer_dt_);
  } else if (have_pe_input_) {
    estimator_.Predict(pe_input_W_, outer_dt_);
  }
  euler_at_last_accel_ = euler_meas;
  if (sensors_.gps_new_fix()) {
    const GpsFix& fix = *sensors_.gps_fix();
    estimator_.CorrectPosition(fix.p_W, fix.t_meas_s);
  }
  if (lidar_z) estimator_.CorrectAltitude(*lidar_z, t);
  pe_input_W_ = model_input ? ModelBasedAcceleration(applied_hat_.thrust_N, m, euler_meas, g,
                                                     observers_.estimate().translational)
                            : WorldAccelerationFromImu(euler_meas, f_B_meas, g);
  have_pe_input_ = true;

  if (observers_.kind() == ObserverKind::kNone) return;
  const bool truth = resolved_.state_source == StateSource::kTruth;
  if (!truth && !estimator_.initialized()) return;
  PositionObserverInput in;
  in.p_hat_W = truth ? Vec3(Position(x_)) : estimator_.p_W();
  in.euler_hat = euler_seen_;
  in.thrust_accel_mps2 = applied_hat_.thrust_N / m;
  in.f_B = truth ? f_B_true : f_B_meas;
  observers_.UpdatePosition(in, outer_dt_);
}

void Simulation::RunAttitudeObserver() {
  if (observers_.kind() == ObserverKind::kNone) return;
  const Vec3& J = controller_model_.inertia_kgm2;
  // The attitude channels' known coupling f_c(η̇) of the controller's model, as the cascades use it.
  const Vec3 eta_dot = EulerRateMatrix(euler_seen_) * w_seen_B_;
  const Vec3 f_att = laws::CalcEulerCoupling(laws::CalcEulerCouplingCoefficients(J), eta_dot);
  const Vec3 u_mod = applied_hat_.tau_B.cwiseQuotient(J);
  observers_.UpdateAttitude(euler_seen_, f_att, u_mod, inner_dt_);
}

void Simulation::UpdateMotorModel() {
  if (!resolved_.motor_model) {
    applied_hat_ = mix_.achieved;
    return;
  }
  rotor_speed_hat_ =
      mix_.rotor_speed_cmd + motor_decay_ * (rotor_speed_hat_ - mix_.rotor_speed_cmd);
  applied_hat_ = mixer_.Forward(rotor_speed_hat_);
}

StateVector Simulation::DerivativeForStep(const EulerTrig& trig, bool log_tick) {
  if (log_tick && aero_outputs_) return plant_.CalcDerivatives(x_, input_, trig, aero_);
  return plant_.CalcDerivatives(x_, input_, trig);
}

void Simulation::LogRow(SimLog& log, double t, const StateVector& xdot, const EulerTrig& trig) {
  const PlantAeroOutputs& aero = aero_;
  if (log.rows() + staged_rows_ >= log.capacity()) return;
  LogRowValues& row = staged_[staged_rows_];
  const ChannelDisturbance d = CalcChannelDisturbance(x_, xdot, controller_model_, trig);
  const Vec3 p = Position(x_), v = Velocity(x_), w = BodyRate(x_);
  const Vec4 omega = RotorSpeed(x_);
  const Command& u = mix_.achieved;
  const double l = controller_model_.arm_length_m;
  row.Set(LogColumn::kT, t);
  row.Set(LogColumn::kX, p.x());
  row.Set(LogColumn::kY, p.y());
  row.Set(LogColumn::kZ, p.z());
  row.Set(LogColumn::kVx, v.x());
  row.Set(LogColumn::kVy, v.y());
  row.Set(LogColumn::kVz, v.z());
  row.Set(LogColumn::kPhi, x_[state_index::kEuler]);
  row.Set(LogColumn::kTheta, x_[state_index::kEuler + 1]);
  row.Set(LogColumn::kPsi, WrapAngle(x_[state_index::kEuler + 2]));
  row.Set(LogColumn::kP, w.x());
  row.Set(LogColumn::kQ, w.y());
  row.Set(LogColumn::kR, w.z());
  row.Set(LogColumn::kXRef, ref_.p_W.x());
  row.Set(LogColumn::kYRef, ref_.p_W.y());
  row.Set(LogColumn::kZRef, ref_.p_W.z());
  row.Set(LogColumn::kVxRef, ref_.v_W.x());
  row.Set(LogColumn::kVyRef, ref_.v_W.y());
  row.Set(LogColumn::kVzRef, ref_.v_W.z());
  row.Set(LogColumn::kAxRef, ref_.a_W.x());
  row.Set(LogColumn::kAyRef, ref_.a_W.y());
  row.Set(LogColumn::kAzRef, ref_.a_W.z());
  row.Set(LogColumn::kPsiRef, ref_.yaw);
  row.Set(LogColumn::kU1, u.thrust_N);
  row.Set(LogColumn::kU2, u.tau_B.x() / l);
  row.Set(LogColumn::kU3, u.tau_B.y() / l);
  row.Set(LogColumn::kU4, u.tau_B.z());
  row.Set(LogColumn::kOmega1, omega[0]);
  row.Set(LogColumn::kOmega2, omega[1]);
  row.Set(LogColumn::kOmega3, omega[2]);
  row.Set(LogColumn::kOmega4, omega[3]);
  row.Set(LogColumn::kDx, d.translational.x());
  row.Set(LogColumn::kDy, d.translational.y());
  row.Set(LogColumn::kDz, d.translational.z());
  row.Set(LogColumn::kDPhi, d.rotational.x());
  row.Set(LogColumn::kDTheta, d.rotational.y());
  row.Set(LogColumn::kDPsi, d.rotational.z());
  const ChannelDisturbance& dhat = observers_.estimate();
  row.Set(LogColumn::kDhatX, dhat.translational.x());
  row.Set(LogColumn::kDhatY, dhat.translational.y());
  row.Set(LogColumn::kDhatZ, dhat.translational.z());
  row.Set(LogColumn::kDhatPhi, dhat.rotational.x());
  row.Set(LogColumn::kDhatTheta, dhat.rotational.y());
  row.Set(LogColumn::kDhatPsi, dhat.rotational.z());
  const bool pe = estimator_.initialized();
  const Vec3 p_hat = pe ? estimator_.p_W() : Vec3::Constant(kNaN);
  const Vec3 v_hat = pe ? estimator_.v_W() : Vec3::Constant(kNaN);
  row.Set(LogColumn::kXHat, p_hat.x());
  row.Set(LogColumn::kYHat, p_hat.y());
  row.Set(LogColumn::kZHat, p_hat.z());
  row.Set(LogColumn::kVxHat, v_hat.x());
  row.Set(LogColumn::kVyHat, v_hat.y());
  row.Set(LogColumn::kVzHat, v_hat.z());
  const auto& fix = sensors_.gps_fix();
  const Vec3 gps = fix ? fix->p_W : Vec3::Constant(kNaN);
  row.Set(LogColumn::kGpsX, gps.x());
  row.Set(LogColumn::kGpsY, gps.y());
  row.Set(LogColumn::kGpsZ, gps.z());
  row.Set(LogColumn::kSaturated, mix_.saturated ? 1.0 : 0.0);
  row.Set(LogColumn::kAeroFx, aero.force_B.x());
  row.Set(LogColumn::kAeroFy, aero.force_B.y());
  row.Set(LogColumn::kAeroFz, aero.force_B.z());
  row.Set(LogColumn::kAeroMx, aero.moment_B.x());
  row.Set(LogColumn::kAeroMy, aero.moment_B.y());
  row.Set(LogColumn::kAeroMz, aero.moment_B.z());
  row.Set(LogColumn::kGroundEffect, aero.ground_effect_factor);
  row.Set(LogColumn::kBatteryVoltage, battery_on_ ? battery_.state().voltage_V : kNaN);
  row.Set(LogColumn::kBatterySoc, battery_on_ ? battery_.state().soc : kNaN);
  if (++staged_rows_ == staged_.size()) AppendStagedRows(log);
}

void Simulation::AppendStagedRows(SimLog& log) {
  log.AppendRows(std::span<const LogRowValues>(staged_.data(), staged_rows_));
  staged_rows_ = 0;
}

void Simulation::FlushLog(SimLog& log) {
  AppendStagedRows(log);
  log.FenceStreamedRows();
}

Simulation::TickPhase Simulation::BeginTick(SimLog& log) {
  if (status_.exit != SimExit::kRunning) return TickPhase::kEnded;
  const double t = time();

  if (n_ >= total_steps_) {
    // Final sample at t = T with the inputs of the last step.
    if (log_phase_ == 0) {
      const EulerTrig trig = CalcEulerTrig(Euler(x_));
      LogRow(log, t, DerivativeForStep(trig, true), trig);
    }
    FlushLog(log);
    status_.exit = SimExit::kCompleted;
    status_.end_time_s = t;
    status_.steps = n_;
    return TickPhase::kEnded;
  }

  // 1. Disturbances and faults over [t_n, t_n+1).
  input_.effects.Clear();
  for (auto& d : disturbances_) d->Apply(t, h_, x_, input_.effects);

  // 2. Sensors, from the state at t_n.
  const bool inner_tick = inner_phase_ == 0;
  const bool outer_tick = outer_phase_ == 0;
  const bool truth = resolved_.state_source == StateSource::kTruth;
  if (inner_tick) {
    sensors_.SampleInner(t, x_);
    euler_seen_ = truth ? Vec3(Euler(x_)) : sensors_.euler();
    w_seen_B_ = truth ? Vec3(BodyRate(x_)) : sensors_.gyro_B();
  }
  if (outer_tick) {
    const Vec3 f_B_true = AccelerometerInputB();
    sensors_.SampleAccelerometer(t, f_B_true, input_.effects.sensor_faults);
    sensors_.SampleGps(t, x_, input_.effects.sensor_faults);
    const std::optional<double> lidar_z = sensors_.SampleLidar(t, x_);
    // 3. Position estimator and position observer.
    RunOuterEstimation(t, f_B_true, lidar_z);
  }
  if (!inner_tick) return TickPhase::kNoControl;

  // 4. Attitude observer and the controller's input on inner ticks.
  RunAttitudeObserver();
  ref_ = trajectory_->Sample(t);
  ControlInput& in = control_input_;
  in.t = t;
  in.outer_tick = outer_tick;
  if (truth) {
    in.state.p_W = Position(x_);
    in.state.v_W = Velocity(x_);
  } else if (estimator_.initialized()) {
    in.state.p_W = estimator_.p_W();
    in.state.v_W = estimator_.v_W();
  } else {
    in.state.p_W = launch_p_W_;
    in.state.v_W = launch_v_W_;
  }
  in.state.euler = euler_seen_;
  in.state.w_B = w_seen_B_;
  in.ref = ref_;
  in.dhat = observers_.estimate();
  in.dhat_error_bound = observers_.ErrorBound();
  return TickPhase::kControl;
}

Command Simulation::TimedCompute() {
  const auto start = std::chrono::steady_clock::now();
  const Command cmd = controller_->Compute(control_input_);
  const auto stop = std::chrono::steady_clock::now();
  if (compute_calls_++ >= ControllerTiming::kWarmupCalls &&
      timed_calls_ < static_cast<std::int64_t>(controller_ns_.size())) {
    controller_ns_[static_cast<std::size_t>(timed_calls_++)] =
        std::chrono::duration<double, std::nano>(stop - start).count();
  }
  return cmd;
}

// The mixer's output (mix_) goes to the rotors and the controller-side motor model.
void Simulation::ApplyMix() {
  input_.rotor_speed_cmd = mix_.rotor_speed_cmd;
  UpdateMotorModel();
  ++inner_ticks_;
  if (mix_.saturated) ++saturated_ticks_;
}

bool Simulation::FinishTick(SimLog& log) {
  const double t = time();
  if (battery_on_) ApplyBattery();
  ApplyInstantRotors(plant_, x_, input_);
  // The derivative at t_n with this step's inputs: the log's d_* and the accelerometer average use
  // it, and it is RK4's first stage. The three share one evaluation of the attitude's sin and cos.
  const EulerTrig trig = CalcEulerTrig(Euler(x_));
  // (A local, built in place: copying the returned vector into a member reloaded it at once, over
  // its still-pending stores.)
  // On a log tick the same evaluation gives the logged aerodynamic force and moment.
  const StateVector xdot_start = DerivativeForStep(trig, log_phase_ == 0);

  // 5. Log.
  if (log_phase_ == 0) LogRow(log, t, xdot_start, trig);

  // 6. Integrate to t_n+1.
  StateVector next = x_;
  StepRk4(plant_, next, input_, h_, xdot_start, trig);
  if (scenario_.sensors.accel_averaging) {
    specific_force_sum_B_ += plant_.CalcSpecificForceB(x_, xdot_start, trig);
    ++specific_force_count_;
  }
  const DivergenceReason reason = CheckDivergence(next);
  if (reason != DivergenceReason::kNone) {
    Finish(SimExit::kDiverged, reason, t, log);
    return false;
  }
  if (battery_on_ && !battery_.Drain(h_)) {
    Finish(SimExit::kBatteryEmpty, DivergenceReason::kNone, t, log);
    return false;
  }
  x_ = next;
  ++n_;
  if (++inner_phase_ == inner_every_) inner_phase_ = 0;
  if (++outer_phase_ == outer_every_) outer_phase_ = 0;
  if (++log_phase_ == log_every_) log_phase_ = 0;
  return true;
}

void Simulation::Finish(SimExit exit, DivergenceReason reason, double t, SimLog& log) {
  FlushLog(log);
  status_.exit = exit;
  status_.reason = reason;
  status_.end_time_s = t;
  status_.steps = n_;
}

void Simulation::ApplyBattery() {
  const Vec4 omega = RotorSpeed(x_);
  const Vec4 w_eff = input_.effects.rotor_effectiveness.cwiseProduct(omega.cwiseAbs2());
  // Shaft power sum Q_i |Omega_i| with Q_i = eta_i K_d Omega_i^2.
  battery_.Load(scenario_.airframe.drag_coeff * w_eff.dot(omega.cwiseAbs()));
  input_.rotor_speed_cmd =
      mix_.rotor_speed_cmd.cwiseMin(max_rotor_speed_ * battery_.SpeedLimitFactor());
}

MixerOutput Simulation::MixRotorSpeeds(const Vec4& rotor_speeds) const {
  // The rotors' own limits: the true airframe's, whatever the controller's model says.
  MixerOutput mixed;
  mixed.rotor_speed_cmd = rotor_speeds.cwiseMax(min_rotor_speed_).cwiseMin(max_rotor_speed_);
  mixed.saturated = mixed.rotor_speed_cmd != rotor_speeds;
  mixed.rotor_thrust_N = controller_model_.thrust_coeff * mixed.rotor_speed_cmd.array().square();
  mixed.achieved = mixer_.Forward(mixed.rotor_speed_cmd);
  return mixed;
}

void Simulation::MixReplayCommand(double t) {
  const RotorCommandSchedule& c = *commands_;
  const double tol = RotorCommandSchedule::kTimeTolerance * h_;
  const std::size_t row = replay_row_;
  while (replay_row_ + 1 < c.size() && c.t_s[replay_row_ + 1] <= t + tol) ++replay_row_;
  // A row is mixed once, when it takes effect (and at t = 0).
  if (replay_row_ != row || n_ == 0) mix_ = MixRotorSpeeds(c.command_radps[replay_row_]);
}

bool Simulation::Tick(SimLog& log) {
  const TickPhase phase = BeginTick(log);
  if (phase == TickPhase::kEnded) return false;
  if (commands_ != nullptr) {
    // Open loop: the schedule's command on every physics tick; the controller-side motor model and
    // the tick counts on inner ticks, as with a controller.
    MixReplayCommand(time());
    if (phase == TickPhase::kControl) {
      ApplyMix();
    } else {
      input_.rotor_speed_cmd = mix_.rotor_speed_cmd;
    }
  } else if (phase == TickPhase::kControl) {
    mix_ = mixer_.Mix(TimedCompute());
    ApplyMix();
  }
  return FinishTick(log);
}

// ---- step API ----

void Simulation::RequireOwned(const char* what) const {
  if (!owning_) {
    throw std::logic_error(std::string("Simulation::") + what +
                           " belongs to the step API: construct the simulation from the scenario "
                           "alone");
  }
}

void Simulation::AdvanceToControlTick() {
  while (true) {
    const TickPhase phase = BeginTick(*owned_log_);
    if (phase != TickPhase::kNoControl) break;
    FinishTick(*owned_log_);
  }
  FillObservation();
}

void Simulation::FillObservation() {
  Observation& o = observation_;
  o.control = control_input_;
  o.sensors.gyro_B = sensors_.gyro_B();
  o.sensors.euler = sensors_.euler();
  o.sensors.accel_B = sensors_.accel_B();
  const auto& fix = sensors_.gps_fix();
  o.sensors.gps_valid = fix.has_value();
  if (fix) {
    o.sensors.gps_p_W = fix->p_W;
    o.sensors.gps_t_meas_s = fix->t_meas_s;
  }
  o.truth.p_W = Position(x_);
  o.truth.v_W = Velocity(x_);
  o.truth.euler = Vec3(x_[state_index::kEuler], x_[state_index::kEuler + 1],
                       WrapAngle(x_[state_index::kEuler + 2]));
  o.truth.w_B = BodyRate(x_);
  o.truth.rotor_speed = RotorSpeed(x_);
  if (battery_on_) {
    o.truth.battery_voltage_V = battery_.state().voltage_V;
    o.truth.battery_soc = battery_.state().soc;
  }
}

const Observation& Simulation::Reset(std::optional<std::uint64_t> seed) {
  RequireOwned("Reset(seed)");
  if (seed && *seed != scenario_.seed) {
    scenario_.seed = *seed;
    // The controller's airframe model may depend on the seed (a random D5 mismatch): rebuild
    // what is made from it.
    const ControllerContext context = MakeControllerContext(scenario_);
    controller_model_ = context.model;
    mixer_ = Mixer(controller_model_);
    owned_controller_ = MakeController(scenario_.controller, context);
    controller_ = owned_controller_.get();
    AttachController();
  }
  ResetState();
  owned_log_->Clear();
  step_wall_s_ = 0.0;
  AdvanceToControlTick();
  return observation_;
}

const Observation& Simulation::Step() {
  RequireOwned("Step()");
  if (done()) return observation_;
  const auto start = std::chrono::steady_clock::now();
  mix_ = mixer_.Mix(TimedCompute());
  ApplyMix();
  FinishTick(*owned_log_);
  AdvanceToControlTick();
  step_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return observation_;
}

namespace {

void RequirePeriods(int periods) {
  if (periods < 1) {
    throw std::invalid_argument(fmt::format("periods: {} must be at least 1", periods));
  }
}

}  // namespace

const Observation& Simulation::Step(const Command& command, int periods) {
  RequireOwned("Step(command)");
  RequirePeriods(periods);
  if (!std::isfinite(command.thrust_N) || !command.tau_B.allFinite()) {
    throw std::invalid_argument(fmt::format(
        "command (U1, tau_x, tau_y, tau_z) = ({}, {}, {}, {}) is not finite: refused, nothing "
        "integrated",
        command.thrust_N, command.tau_B.x(), command.tau_B.y(), command.tau_B.z()));
  }
  const auto start = std::chrono::steady_clock::now();
  return HoldMix(mixer_.Mix(command), periods, start);
}

const Observation& Simulation::StepRotorSpeeds(const Vec4& rotor_speeds, int periods) {
  RequireOwned("StepRotorSpeeds");
  RequirePeriods(periods);
  if (!rotor_speeds.allFinite()) {
    throw std::invalid_argument(fmt::format(
        "rotor speeds ({}, {}, {}, {}) rad/s are not finite: refused, nothing integrated",
        rotor_speeds[0], rotor_speeds[1], rotor_speeds[2], rotor_speeds[3]));
  }
  const auto start = std::chrono::steady_clock::now();
  return HoldMix(MixRotorSpeeds(rotor_speeds), periods, start);
}

// The caller's command held for `periods` control periods (fewer when the run ends first); the
// step's wall time counts from `start`, before the mixing, as Step() counts the controller.
const Observation& Simulation::HoldMix(const MixerOutput& mixed, int periods,
                                       std::chrono::steady_clock::time_point start) {
  for (int k = 0; k < periods && !done(); ++k) {
    mix_ = mixed;
    ApplyMix();
    FinishTick(*owned_log_);
    AdvanceToControlTick();
  }
  step_wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return observation_;
}

const SimLog& Simulation::log() {
  RequireOwned("log()");
  FlushLog(*owned_log_);
  return *owned_log_;
}

namespace {

// Status, compute-time statistics and counters of a run; the wall time is the caller's.
SimResult Summarize(const Simulation& sim, double wall_time_s) {
  SimResult result;
  result.status = sim.status();
  result.wall_time_s = wall_time_s;
  result.real_time_factor =
      result.wall_time_s > 0.0 ? result.status.end_time_s / result.wall_time_s : 0.0;
  result.inner_ticks = sim.inner_ticks();
  result.saturated_ticks = sim.saturated_ticks();

  const auto n = static_cast<std::size_t>(sim.timed_calls());
  if (n > 0) {
    std::vector<double> times(sim.controller_times_ns().begin(),
                              sim.controller_times_ns().begin() + static_cast<std::ptrdiff_t>(n));
    double sum = 0.0;
    for (double v : times) sum += v;
    const std::size_t k = std::min(n - 1, static_cast<std::size_t>(std::ceil(0.99 * n)) - 1);
    std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(k), times.end());
    result.controller_timing.calls = static_cast<std::int64_t>(n);
    result.controller_timing.mean_us = sum / static_cast<double>(n) / 1000.0;
    result.controller_timing.p99_us = times[k] / 1000.0;
  }
  return result;
}

}  // namespace

SimResult Simulation::Result() const {
  RequireOwned("Result()");
  return Summarize(*this, step_wall_s_);
}

SimResult Simulate(const ScenarioParams& scenario, Controller& controller, SimLog& log) {
  log.Reserve(LogCapacity(scenario));
  Simulation sim(scenario, controller);
  const auto start = std::chrono::steady_clock::now();
  while (sim.Tick(log)) {
  }
  const auto stop = std::chrono::steady_clock::now();
  return Summarize(sim, std::chrono::duration<double>(stop - start).count());
}

SimResult Replay(const ScenarioParams& scenario, const RotorCommandSchedule& commands,
                 SimLog& log) {
  log.Reserve(LogCapacity(scenario));
  Simulation sim(scenario, commands);
  const auto start = std::chrono::steady_clock::now();
  while (sim.Tick(log)) {
  }
  const auto stop = std::chrono::steady_clock::now();
  return Summarize(sim, std::chrono::duration<double>(stop - start).count());
}

}  // namespace rotorlab
