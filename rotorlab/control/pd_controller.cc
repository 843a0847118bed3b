#include "rotorlab/control/pd_controller.h"

#include <algorithm>
#include <limits>

#include "rotorlab/control/laws/attitude_geometry.h"
#include "rotorlab/control/laws/thrust_vector.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab {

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
    // Keep enough vertical thrust to stay controllable, then cap the tilt (no upper bound).
    const Vec3 f = laws::LimitThrustVector(a_cmd + Vec3(0.0, 0.0, g), params_.max_tilt_rad, 0.3 * g,
                                           std::numeric_limits<double>::infinity())
                       .f;
    force_per_mass_W_ = f;
    euler_des_ = laws::AttitudeFromThrustDirection(f, in.ref.yaw);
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
  cmd.tau_B = laws::TorqueForAngularAcceleration(model.inertia_kgm2, x.w_B, alpha);
  return cmd;
}

}  // namespace rotorlab
