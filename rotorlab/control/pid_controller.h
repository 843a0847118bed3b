#pragma once
// PidController ("pid"): the cascaded PID of PX4's multicopter stack (mc_pos_control ->
// mc_att_control -> mc_rate_control), re-derived for this project's conventions (world z up,
// e = reference − actual, spec §0) and expressed in accelerations. A baseline next to the paper's
// sliding-mode controllers (spec §5 cascade, same Command and mixer).
//
// Outer loop, on outer ticks (dt_o = ControllerContext::outer_dt_s):
//   v_sp = v_ref + K_p (p_ref − p),  |v_sp,xy| ≤ v_xy,max,  −v_down ≤ v_sp,z ≤ v_up
//   â    = low-pass( (v − v_prev)/dt_o ),  cut-off velocity_d_cutoff_hz (0 on the first tick)
//   a_sp = a_ref + K_v e_v + I_v + K_dv (a_ref − â) − d̂_trans,   e_v = v_sp − v       [m/s²]
//   f    = a_sp + g e3 (specific force), then limited in this order (laws::LimitThrustVector):
//          f_min ≤ f_z ≤ f_max;  |f_xy| ≤ f_z tan(tilt_max);  |f_xy| ≤ √(f_max² − f_z²)
//          with f_min,max = {min,max}_thrust_frac · 4 F_rotor,max / m (the model's rotors)
//   U1   = m |f_lim|   (held until the next outer tick; PX4 applies no tilt compensation)
//   R_d  : z_B along f_lim, ZYX heading yaw_ref (laws::AttitudeFromThrustDirection)
//   anti-windup of I_v (I_v += K_iv e_int dt_o, then |I_v,i| ≤ limit_i):
//          z: conditional integration, e_int,z = 0 while f_z is clamped and e_v,z pushes further;
//          x, y: PX4's tracking anti-windup, e_int,xy = e_v,xy − (2/K_v)(f_xy − f_lim,xy).
//   The D term differs from PX4 (which uses −K_dv â): on the error derivative a_ref − â it does not
//   fight the acceleration feed-forward in steady tracking.
// Inner loops, every tick (dt_i = ControllerContext::inner_dt_s):
//   attitude P on the quaternion error with tilt priority (laws::AttitudeRateSetpoint), plus the
//   yaw-rate feed-forward R^T e3 ψ̇_ref; each component clamped to ±max_rate_radps;
//   ω̇̂  = low-pass( (ω − ω_prev)/dt_i ),  cut-off rate_d_cutoff_hz
//   α   = K_pω e_ω + I_ω − K_dω ω̇̂ − d̂_rot,  e_ω = ω_sp − ω                          [rad/s²]
//   τ   = J α + ω × Jω (laws::TorqueForAngularAcceleration), each axis clamped to what the
//         model's rotors can give:
//         l (F_max − F_min) for roll and pitch, 2 (K_d/K_t)(F_max − F_min) for yaw;
//   anti-windup of I_ω: an axis does not integrate while its torque is clamped and e_ω pushes
//   further (conditional integration), and |I_ω,i| ≤ limit_i.
// At hover with a hover reference every term is exactly zero: U1 = m g, τ = 0. Thrust is never
// negative (f_z ≥ f_min ≥ 0). Compute() allocates nothing. The pure pieces are in
// laws/thrust_vector.h and laws/attitude_geometry.h; this class keeps the filters and integrators.

#include <Eigen/Geometry>
#include <memory>
#include <string_view>

#include "rotorlab/control/controller.h"
#include "rotorlab/control/pid_params.h"

namespace rotorlab {

class PidController final : public Controller {
 public:
  PidController(const PidParams& params, const ControllerContext& context);

  const PidParams& params() const { return params_; }
  // Values of the last outer tick.
  const Vec3& velocity_setpoint() const { return velocity_setpoint_; }
  const Vec3& thrust_setpoint() const { return thrust_sp_; }  // f_lim [m/s²]
  const Eigen::Quaterniond& attitude_setpoint() const { return q_d_; }
  const Vec3& velocity_integrator() const { return velocity_int_; }  // I_v [m/s²]
  // Values of the last inner tick.
  const Vec3& rate_setpoint() const { return rate_sp_; }
  const Vec3& rate_integrator() const { return rate_int_; }  // I_ω [rad/s²]
  const Vec3& torque_limit() const { return torque_max_; }   // per axis [N m]

 private:
  Command DoCompute(const ControlInput& input) override;
  void DoReset() override;
  std::unique_ptr<Controller> DoClone() const override;
  std::string_view DoName() const override { return "pid"; }

  void RunOuterLoop(const ControlInput& input);

  PidParams params_;
  ControllerContext context_;
  double f_min_, f_max_;  // specific-force limits [m/s²]
  Vec3 torque_max_;
  Vec3 attitude_gain_;
  double velocity_lpf_, rate_lpf_;  // first-order low-pass coefficients dt/(dt + 1/(2π f_c))

  // State (restored by Reset()).
  Vec3 velocity_int_, rate_int_;
  Vec3 previous_velocity_, accel_filtered_;
  Vec3 previous_rate_, rate_dot_filtered_;
  bool has_previous_velocity_, has_previous_rate_;
  Vec3 velocity_setpoint_, thrust_sp_, rate_sp_;
  Eigen::Quaterniond q_d_;
  double thrust_N_;
  bool has_setpoint_;
};

}  // namespace rotorlab
