#include "rotorlab/control/pd_controller.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "rotorlab/core/rotation.h"

namespace rotorlab {

Vec3 AttitudeFromThrustDirection(const Vec3& f_W, double yaw) {
  // For ZYX angles the first column of R is (c_psi c_theta, s_psi c_theta, -s_theta), so x_b must
  // be orthogonal to y_c = (-s_psi, c_psi, 0) for the Euler yaw to equal `yaw` exactly.
  const Vec3 z_b = f_W.normalized();
  const Vec3 y_c(-std::sin(yaw), std::cos(yaw), 0.0);
  // z_b is never horizontal here (the tilt cap keeps it within 90 deg), so the norm is > 0.
  const Vec3 x_b = y_c.cross(z_b).normalized();
  const Vec3 y_b = z_b.cross(x_b);
  const double phi = std::atan2(y_b.z(), z_b.z());
  const double theta = std::asin(std::clamp(-x_b.z(), -1.0, 1.0));
  const double psi = std::atan2(x_b.y(), x_b.x());
  return {phi, theta, psi};
}

CascadedPdController::CascadedPdController(const PdParams& params, const ControllerContext& context)
    : params_(params), context_(context) {
  DoReset();
}

void CascadedPdController::DoReset() {
  force_per_mass_W_ = Vec3(0.0, 0.0, context_.model.gravity_mps2);
  euler_des_.setZero();
  has_setpoint_ = false;
}

std::unique_ptr<Controller> CascadedPdController::DoClone() const {
  return std::make_unique<CascadedPdController>(*this);
}

Command CascadedPdController::DoCompute(const ControlInput& in) {
  const QuadrotorParams& model = context_.model;
  const double g = model.gravity_mps2;
  const StateEstimate& x = in.state;

  if (in.outer_tick || !has_setpoint_) {
    const Vec3 e_p = in.ref.p_W - x.p_W;
    const Vec3 e_v = in.ref.v_W - x.v_W;
    const Vec3 a_cmd = in.ref.a_W + params_.position_kp.cwiseProduct(e_p) +
                       params_.position_kd.cwiseProduct(e_v) - in.dhat.translational;
    Vec3 f = a_cmd + Vec3(0.0, 0.0, g);
    // Keep enough vertical thrust to stay controllable, then cap the tilt.
    f.z() = std::max(f.z(), 0.3 * g);
    const double horizontal = f.head<2>().norm();
    const double max_horizontal = f.z() * std::tan(params_.max_tilt_rad);
    if (horizontal > max_horizontal) f.head<2>() *= max_horizontal / horizontal;
    force_per_mass_W_ = f;
    euler_des_ = AttitudeFromThrustDirection(f, in.ref.yaw);
    has_setpoint_ = true;
  }

  Command cmd;
  const Vec3 z_body_W = ThrustDirectionW(x.euler);
  cmd.thrust_N = std::max(0.0, model.mass_kg * force_per_mass_W_.dot(z_body_W));

  Vec3 e_eta = euler_des_ - x.euler;
  e_eta.z() = WrapAngle(e_eta.z());
  const Vec3 w_des(0.0, 0.0, in.ref.yaw_rate);
  const Vec3 alpha = params_.attitude_kp.cwiseProduct(e_eta) +
                     params_.attitude_kd.cwiseProduct(w_des - x.w_B) - in.dhat.rotational;
  const Vec3& J = model.inertia_kgm2;
  cmd.tau_B = J.cwiseProduct(alpha) + x.w_B.cross(J.cwiseProduct(x.w_B));
  return cmd;
}

}  // namespace rotorlab
