#include "rotorlab/control/se3_controller.h"

#include <algorithm>

#include "rotorlab/core/rotation.h"

namespace rotorlab {

GeometricSe3Controller::GeometricSe3Controller(const Se3Params& params,
                                               const ControllerContext& context)
    : params_(params), context_(context) {
  DoReset();
}

void GeometricSe3Controller::DoReset() {
  force_ = Vec3(0.0, 0.0, context_.model.gravity_mps2);
  desired_ = laws::DesiredAttitude{};
  e_R_.setZero();
  e_W_.setZero();
}

std::unique_ptr<Controller> GeometricSe3Controller::DoClone() const {
  return std::make_unique<GeometricSe3Controller>(*this);
}

Command GeometricSe3Controller::DoCompute(const ControlInput& in) {
  const QuadrotorParams& model = context_.model;
  const double g = model.gravity_mps2;
  const StateEstimate& x = in.state;
  const Reference& ref = in.ref;
  const Vec3& kx = params_.position_gain;
  const Vec3& kv = params_.velocity_gain;
  const Vec3 e3 = Vec3::UnitZ();

  const Mat3 R = RotationZYX(x.euler);
  const Vec3 z_B = R.col(2);

  Vec3 F = ref.a_W + g * e3 - in.dhat.translational + kx.cwiseProduct(ref.p_W - x.p_W) +
           kv.cwiseProduct(ref.v_W - x.v_W);
  const double F_z_min = params_.min_vertical_accel_g * g;
  const bool floor_active = F.z() < F_z_min;
  if (floor_active) F.z() = F_z_min;
  const double thrust_per_mass = F.dot(z_B);

  if (params_.desired_rate_feedforward) {
    // The model's prediction of the vehicle's acceleration and jerk under this thrust.
    const double f = std::max(0.0, thrust_per_mass);
    const Vec3 z_B_dot = R * x.w_B.cross(e3);
    const Vec3 a_hat = f * z_B - g * e3 + in.dhat.translational;
    Vec3 F_dot = ref.j_W + kx.cwiseProduct(ref.v_W - x.v_W) + kv.cwiseProduct(ref.a_W - a_hat);
    if (floor_active) F_dot.z() = 0.0;
    const double f_dot = thrust_per_mass > 0.0 ? F_dot.dot(z_B) + F.dot(z_B_dot) : 0.0;
    const Vec3 j_hat = f_dot * z_B + f * z_B_dot;
    Vec3 F_ddot = ref.s_W + kx.cwiseProduct(ref.a_W - a_hat) + kv.cwiseProduct(ref.j_W - j_hat);
    if (floor_active) F_ddot.z() = 0.0;
    desired_ = laws::DesiredAttitudeFromForce(F, F_dot, F_ddot, ref.yaw, ref.yaw_rate, ref.yaw_acc);
  } else {
    desired_ = laws::DesiredAttitudeFromForce(F, Vec3::Zero(), Vec3::Zero(), ref.yaw, 0.0, 0.0);
  }
  force_ = F;

  const Mat3 Rt_Rd = R.transpose() * desired_.R_d;
  const Vec3 w_d_B = Rt_Rd * desired_.w_d;
  e_R_ = laws::AttitudeError(R, desired_.R_d);
  e_W_ = x.w_B - w_d_B;
  const Vec3& J = model.inertia_kgm2;
  const Vec3 alpha = -params_.attitude_gain.cwiseProduct(e_R_) -
                     params_.rate_gain.cwiseProduct(e_W_) - in.dhat.rotational;

  Command cmd;
  cmd.thrust_N = std::max(0.0, model.mass_kg * thrust_per_mass);
  cmd.tau_B = laws::TorqueForAngularAcceleration(J, x.w_B, alpha) -
              J.cwiseProduct(x.w_B.cross(w_d_B) - Rt_Rd * desired_.w_dot_d);
  return cmd;
}

}  // namespace rotorlab
