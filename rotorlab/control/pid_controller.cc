#include "rotorlab/control/pid_controller.h"

#include <algorithm>
#include <cmath>

#include "rotorlab/control/laws/attitude_geometry.h"
#include "rotorlab/control/laws/thrust_vector.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

double LowPassCoefficient(double dt, double cutoff_hz) {
  return dt / (dt + 1.0 / (2.0 * kPi * cutoff_hz));
}

}  // namespace

PidController::PidController(const PidParams& params, const ControllerContext& context)
    : params_(params), context_(context) {
  const QuadrotorParams& m = context_.model;
  const double rotor_range = m.max_rotor_thrust_N - m.min_rotor_thrust_N;
  f_min_ = params_.min_thrust_frac * 4.0 * m.max_rotor_thrust_N / m.mass_kg;
  f_max_ = params_.max_thrust_frac * 4.0 * m.max_rotor_thrust_N / m.mass_kg;
  torque_max_ = Vec3(m.arm_length_m * rotor_range, m.arm_length_m * rotor_range,
                     2.0 * m.drag_coeff / m.thrust_coeff * rotor_range);
  attitude_gain_ = params_.attitude_p;
  velocity_lpf_ = LowPassCoefficient(context_.outer_dt_s, params_.velocity_d_cutoff_hz);
  rate_lpf_ = LowPassCoefficient(context_.inner_dt_s, params_.rate_d_cutoff_hz);
  DoReset();
}

void PidController::DoReset() {
  velocity_int_.setZero();
  rate_int_.setZero();
  previous_velocity_.setZero();
  accel_filtered_.setZero();
  previous_rate_.setZero();
  rate_dot_filtered_.setZero();
  has_previous_velocity_ = false;
  has_previous_rate_ = false;
  velocity_setpoint_.setZero();
  thrust_sp_ = Vec3(0.0, 0.0, context_.model.gravity_mps2);
  rate_sp_.setZero();
  q_d_ = Eigen::Quaterniond::Identity();
  thrust_N_ = context_.model.hover_thrust_N();
  has_setpoint_ = false;
}

std::unique_ptr<Controller> PidController::DoClone() const {
  return std::make_unique<PidController>(*this);
}

void PidController::RunOuterLoop(const ControlInput& in) {
  const StateEstimate& x = in.state;
  const double dt = context_.outer_dt_s;
  const double g = context_.model.gravity_mps2;

  Vec3 v_sp = in.ref.v_W + params_.position_p.cwiseProduct(in.ref.p_W - x.p_W);
  const double v_xy = v_sp.head<2>().norm();
  if (v_xy > params_.max_velocity_xy_mps) v_sp.head<2>() *= params_.max_velocity_xy_mps / v_xy;
  v_sp.z() = std::clamp(v_sp.z(), -params_.max_velocity_down_mps, params_.max_velocity_up_mps);
  velocity_setpoint_ = v_sp;

  if (has_previous_velocity_) {
    accel_filtered_ += velocity_lpf_ * ((x.v_W - previous_velocity_) / dt - accel_filtered_);
  }
  previous_velocity_ = x.v_W;
  has_previous_velocity_ = true;

  const Vec3 e_v = v_sp - x.v_W;
  const Vec3 a_sp = in.ref.a_W + params_.velocity_p.cwiseProduct(e_v) + velocity_int_ +
                    params_.velocity_d.cwiseProduct(in.ref.a_W - accel_filtered_) -
                    in.dhat.translational;
  const Vec3 f = a_sp + Vec3(0.0, 0.0, g);
  const laws::LimitedThrust lim = laws::LimitThrustVector(f, params_.max_tilt_rad, f_min_, f_max_);

  Vec3 e_int = e_v;
  if ((lim.vertical_at_max && e_v.z() > 0.0) || (lim.vertical_at_min && e_v.z() < 0.0)) {
    e_int.z() = 0.0;
  }
  for (int i = 0; i < 2; ++i) {
    if (params_.velocity_p[i] > 0.0) e_int[i] -= 2.0 / params_.velocity_p[i] * (f[i] - lim.f[i]);
  }
  velocity_int_ += params_.velocity_i.cwiseProduct(e_int) * dt;
  velocity_int_ = velocity_int_.cwiseMax(-params_.velocity_integrator_limit_mps2)
                      .cwiseMin(params_.velocity_integrator_limit_mps2);

  thrust_sp_ = lim.f;
  thrust_N_ = context_.model.mass_kg * lim.f.norm();
  q_d_ = Eigen::Quaterniond(RotationZYX(laws::AttitudeFromThrustDirection(lim.f, in.ref.yaw)));
  has_setpoint_ = true;
}

Command PidController::DoCompute(const ControlInput& in) {
  if (in.outer_tick || !has_setpoint_) RunOuterLoop(in);

  const StateEstimate& x = in.state;
  const double dt = context_.inner_dt_s;
  const Mat3 R = RotationZYX(x.euler);
  const Eigen::Quaterniond q(R);

  // Attitude P, plus the world yaw rate of the reference expressed in body axes.
  rate_sp_ = laws::AttitudeRateSetpoint(q, q_d_, attitude_gain_, params_.yaw_weight) +
             R.row(2).transpose() * in.ref.yaw_rate;
  rate_sp_ = rate_sp_.cwiseMax(-params_.max_rate_radps).cwiseMin(params_.max_rate_radps);

  if (has_previous_rate_) {
    rate_dot_filtered_ += rate_lpf_ * ((x.w_B - previous_rate_) / dt - rate_dot_filtered_);
  }
  previous_rate_ = x.w_B;
  has_previous_rate_ = true;

  const Vec3 e_w = rate_sp_ - x.w_B;
  const Vec3 alpha = params_.rate_p.cwiseProduct(e_w) + rate_int_ -
                     params_.rate_d.cwiseProduct(rate_dot_filtered_) - in.dhat.rotational;
  const Vec3 tau = laws::TorqueForAngularAcceleration(context_.model.inertia_kgm2, x.w_B, alpha);

  Command cmd;
  cmd.thrust_N = thrust_N_;
  for (int i = 0; i < 3; ++i) {
    cmd.tau_B[i] = std::clamp(tau[i], -torque_max_[i], torque_max_[i]);
    const bool pushes_further =
        (tau[i] > torque_max_[i] && e_w[i] > 0.0) || (tau[i] < -torque_max_[i] && e_w[i] < 0.0);
    if (!pushes_further) rate_int_[i] += params_.rate_i[i] * e_w[i] * dt;
    rate_int_[i] = std::clamp(rate_int_[i], -params_.rate_integrator_limit_radps2[i],
                              params_.rate_integrator_limit_radps2[i]);
  }
  return cmd;
}

}  // namespace rotorlab
