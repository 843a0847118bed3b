#include "rotorlab/sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab {

const char* SimExitName(SimExit exit) {
  switch (exit) {
    case SimExit::kRunning: return "running";
    case SimExit::kCompleted: return "completed";
    case SimExit::kDiverged: return "diverged";
  }
  return "unknown";
}

namespace {

std::int64_t TotalSteps(const ScenarioParams& s) {
  return static_cast<std::int64_t>(std::llround(s.horizon_s * s.rates.physics_hz));
}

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

Simulation::Simulation(const ScenarioParams& scenario, Controller& controller)
    : scenario_(scenario),
      controller_(controller),
      controller_model_(MakeControllerContext(scenario).model),
      plant_(scenario.airframe, scenario.plant),
      mixer_(controller_model_),
      trajectory_(MakeTrajectory(scenario.trajectory)),
      h_(1.0 / scenario.rates.physics_hz),
      total_steps_(TotalSteps(scenario)),
      inner_every_(scenario.rates.inner_every()),
      outer_every_(scenario.rates.outer_every()),
      log_every_(scenario.rates.log_every()) {
  for (std::size_t i = 0; i < scenario.disturbances.size(); ++i) {
    auto d = MakeDisturbance(scenario.disturbances[i], scenario.airframe, static_cast<int>(i));
    if (d) disturbances_.push_back(std::move(d));
  }
  controller_ns_.resize(static_cast<std::size_t>(total_steps_ / inner_every_ + 2));
  Reset();
}

void Simulation::Reset() {
  n_ = 0;
  status_ = SimStatus{};
  inner_ticks_ = saturated_ticks_ = compute_calls_ = timed_calls_ = 0;
  for (auto& d : disturbances_) d->Reset(scenario_.seed);
  controller_.Reset();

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
}

void Simulation::LogRow(SimLog& log, double t) {
  if (!log.BeginRow()) return;
  const StateVector xdot = plant_.CalcDerivatives(x_, input_);
  const ChannelDisturbance d = CalcChannelDisturbance(x_, xdot, controller_model_);
  const Vec3 p = Position(x_), v = Velocity(x_), w = BodyRate(x_);
  const Vec4 omega = RotorSpeed(x_);
  const Command& u = mix_.achieved;
  const double l = controller_model_.arm_length_m;
  log.Set(LogColumn::kT, t);
  log.Set(LogColumn::kX, p.x());
  log.Set(LogColumn::kY, p.y());
  log.Set(LogColumn::kZ, p.z());
  log.Set(LogColumn::kVx, v.x());
  log.Set(LogColumn::kVy, v.y());
  log.Set(LogColumn::kVz, v.z());
  log.Set(LogColumn::kPhi, x_[state_index::kEuler]);
  log.Set(LogColumn::kTheta, x_[state_index::kEuler + 1]);
  log.Set(LogColumn::kPsi, WrapAngle(x_[state_index::kEuler + 2]));
  log.Set(LogColumn::kP, w.x());
  log.Set(LogColumn::kQ, w.y());
  log.Set(LogColumn::kR, w.z());
  log.Set(LogColumn::kXRef, ref_.p_W.x());
  log.Set(LogColumn::kYRef, ref_.p_W.y());
  log.Set(LogColumn::kZRef, ref_.p_W.z());
  log.Set(LogColumn::kVxRef, ref_.v_W.x());
  log.Set(LogColumn::kVyRef, ref_.v_W.y());
  log.Set(LogColumn::kVzRef, ref_.v_W.z());
  log.Set(LogColumn::kPsiRef, ref_.yaw);
  log.Set(LogColumn::kU1, u.thrust_N);
  log.Set(LogColumn::kU2, u.tau_B.x() / l);
  log.Set(LogColumn::kU3, u.tau_B.y() / l);
  log.Set(LogColumn::kU4, u.tau_B.z());
  log.Set(LogColumn::kOmega1, omega[0]);
  log.Set(LogColumn::kOmega2, omega[1]);
  log.Set(LogColumn::kOmega3, omega[2]);
  log.Set(LogColumn::kOmega4, omega[3]);
  log.Set(LogColumn::kDx, d.translational.x());
  log.Set(LogColumn::kDy, d.translational.y());
  log.Set(LogColumn::kDz, d.translational.z());
  log.Set(LogColumn::kDPhi, d.rotational.x());
  log.Set(LogColumn::kDTheta, d.rotational.y());
  log.Set(LogColumn::kDPsi, d.rotational.z());
  log.Set(LogColumn::kSaturated, mix_.saturated ? 1.0 : 0.0);
}

bool Simulation::Step(SimLog& log) {
  if (status_.exit != SimExit::kRunning) return false;
  const double t = time();

  if (n_ >= total_steps_) {
    // Final sample at t = T with the inputs of the last step.
    if (n_ % log_every_ == 0) LogRow(log, t);
    status_.exit = SimExit::kCompleted;
    status_.end_time_s = t;
    status_.steps = n_;
    return false;
  }

  // 1. Disturbances and faults over [t_n, t_n+1).
  input_.effects.Clear();
  for (auto& d : disturbances_) d->Apply(t, h_, x_, input_.effects);

  // 3./4. Controller and mixer on inner ticks.
  if (n_ % inner_every_ == 0) {
    ref_ = trajectory_->Sample(t);
    ControlInput in;
    in.t = t;
    in.outer_tick = (n_ % outer_every_ == 0);
    in.state.p_W = Position(x_);
    in.state.v_W = Velocity(x_);
    in.state.euler = Euler(x_);
    in.state.w_B = BodyRate(x_);
    in.ref = ref_;

    const auto start = std::chrono::steady_clock::now();
    const Command cmd = controller_.Compute(in);
    const auto stop = std::chrono::steady_clock::now();
    if (compute_calls_++ >= ControllerTiming::kWarmupCalls &&
        timed_calls_ < static_cast<std::int64_t>(controller_ns_.size())) {
      controller_ns_[static_cast<std::size_t>(timed_calls_++)] =
          std::chrono::duration<double, std::nano>(stop - start).count();
    }

    mix_ = mixer_.Mix(cmd);
    input_.rotor_speed_cmd = mix_.rotor_speed_cmd;
    ++inner_ticks_;
    if (mix_.saturated) ++saturated_ticks_;
  }
  ApplyInstantRotors(plant_, x_, input_);

  // 5. Log.
  if (n_ % log_every_ == 0) LogRow(log, t);

  // 6. Integrate to t_n+1.
  StateVector next = x_;
  StepRk4(plant_, next, input_, h_);
  const DivergenceReason reason = CheckDivergence(next);
  if (reason != DivergenceReason::kNone) {
    status_.exit = SimExit::kDiverged;
    status_.reason = reason;
    status_.end_time_s = t;
    status_.steps = n_;
    return false;
  }
  x_ = next;
  ++n_;
  return true;
}

SimResult Simulate(const ScenarioParams& scenario, Controller& controller, SimLog& log) {
  log.Reserve(LogCapacity(scenario));
  Simulation sim(scenario, controller);
  const auto start = std::chrono::steady_clock::now();
  while (sim.Step(log)) {
  }
  const auto stop = std::chrono::steady_clock::now();

  SimResult result;
  result.status = sim.status();
  result.wall_time_s = std::chrono::duration<double>(stop - start).count();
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

}  // namespace rotorlab
