#pragma once
// Parameters of PidController ("pid"), the cascaded PID in the structure of PX4's multicopter
// position, attitude and rate controllers (see pid_controller.h for the equations). Gains are per
// unit mass / per unit inertia (accelerations), so they carry over between airframes. Where PX4 has
// the same quantity the default is PX4's (v1.14 parameter in brackets); the rate loop, which PX4
// tunes in normalised torque, is tuned here in rad/s² for this airframe's attitude bandwidth
// (ω_n ≈ 12.7 rad/s roll/pitch, 5.8 rad/s yaw, both ζ ≈ 1, below the 50 rad/s motor-lag pole).

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

struct PidParams {
  // Position P: v_sp = v_ref + position_p ⊙ (p_ref − p).
  Vec3 position_p{0.95, 0.95, 1.0};  // 1/s    [MPC_XY_P, MPC_Z_P]
  // Velocity limits on v_sp (horizontal norm; vertical up / down).
  double max_velocity_xy_mps = 12.0;   // m/s    [MPC_XY_VEL_MAX]
  double max_velocity_up_mps = 3.0;    // m/s    [MPC_Z_VEL_MAX_UP]
  double max_velocity_down_mps = 1.5;  // m/s    [MPC_Z_VEL_MAX_DN]
  // Velocity PID: a_sp = a_ref + P e_v + I ∫e_v + D (a_ref − â), â the low-passed dv/dt.
  Vec3 velocity_p{1.8, 1.8, 4.0};  // 1/s    [MPC_XY_VEL_P_ACC, MPC_Z_VEL_P_ACC]
  Vec3 velocity_i{0.4, 0.4, 2.0};  // 1/s²   [MPC_XY_VEL_I_ACC, MPC_Z_VEL_I_ACC]
  Vec3 velocity_d{0.2, 0.2, 0.0};  // -      [MPC_XY_VEL_D_ACC, MPC_Z_VEL_D_ACC]
  Vec3 velocity_integrator_limit_mps2{3.0, 3.0, 9.81};  // |∫| per axis (PX4 caps z at g)
  double velocity_d_cutoff_hz = 5.0;                    // Hz     [MPC_VELD_LP]
  // Thrust vector: tilt limit and collective-thrust limits as fractions of the model's maximum
  // 4 max_rotor_thrust_N. PX4's MPC_THR_MAX is 1; 0.9 keeps headroom for the torques.
  double max_tilt_rad = 0.7853981633974483;  // 45°    [MPC_TILTMAX_AIR]
  double min_thrust_frac = 0.12;             // -      [MPC_THR_MIN]
  double max_thrust_frac = 0.9;              // -
  // Attitude P on the quaternion error, tilt prioritised over yaw by yaw_weight.
  Vec3 attitude_p{6.5, 6.5, 2.8};  // 1/s    [MC_ROLL_P, MC_PITCH_P, MC_YAW_P]
  double yaw_weight = 0.4;         // -      [MC_YAW_WEIGHT]
  // Rate-setpoint limits: 220, 220, 200 °/s [MC_ROLLRATE_MAX, MC_PITCHRATE_MAX, MC_YAWRATE_MAX].
  Vec3 max_rate_radps{3.839724354387525, 3.839724354387525, 3.490658503988659};
  // Body-rate PID: α = P e_ω + I ∫e_ω − D ω̇ (D on the low-passed measured ω̇).
  Vec3 rate_p{25.0, 25.0, 12.0};  // 1/s
  Vec3 rate_i{10.0, 10.0, 5.0};   // 1/s²
  Vec3 rate_d{0.05, 0.05, 0.0};   // -
  Vec3 rate_integrator_limit_radps2{15.0, 15.0, 10.0};
  double rate_d_cutoff_hz = 30.0;  // Hz     [IMU_DGYRO_CUTOFF]

  // Every invalid field, keyed by field name ("velocity_p[2]").
  static void Declare(ParamDeclaration<PidParams>& d);
  ValidationIssues Validate() const;
};

}  // namespace rotorlab
