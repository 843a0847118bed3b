#include "rotorlab/control/lqr_controller.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>

#include "rotorlab/control/laws/riccati.h"
#include "rotorlab/control/shared_params.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab {
// Defined here rather than in a file of its own: LqrParams belongs to this controller.
void LqrParams::Declare(ParamDeclaration<LqrParams>& d) {
  using P = LqrParams;
  // A zero weight on a position or angle leaves that mode unobservable in the cost on the
  // imaginary axis (a double integrator), so the CARE has no stabilising solution.
  d.Field("position_q", &P::position_q)
      .Unit("1/m²")
      .Range({0.0, 1e6, true, false})
      .Doc("weight on e per axis");
  d.Field("position_qd", &P::position_qd).Unit("s²/m²").Closed(0.0, 1e6).Doc("weight on ė");
  d.Field("position_r", &P::position_r)
      .Unit("s⁴/m²")
      .Range({0.0, 1e6, true, false})
      .Doc("weight on the acceleration command");
  d.Field("attitude_q", &P::attitude_q)
      .Unit("1/rad²")
      .Range({0.0, 1e9, true, false})
      .Doc("q11, q33, q55: weights on φ, θ, ψ");
  d.Field("attitude_qd", &P::attitude_qd)
      .Unit("s²/rad²")
      .Closed(0.0, 1e9)
      .Doc("weights on φ̇, θ̇, ψ̇");
  d.Field("attitude_r", &P::attitude_r)
      .Unit("1/N², 1/N², 1/(N m)²")
      .Range({0.0, 1e6, true, false})
      .Doc("weights on U2, U3, U4");
  DeclareTiltMapping(d);
}

ValidationIssues LqrParams::Validate() const {
  return CheckDeclared(*this);
}

LqrController::LqrController(const LqrParams& params, const ControllerContext& context)
    : params_(params),
      context_(context),
      limits_{params.max_tilt_rad, params.min_vertical_accel_g, params.min_cos_tilt} {
  Eigen::Matrix2d A2;
  A2 << 0.0, 1.0, 0.0, 0.0;
  const Eigen::Vector2d B2(0.0, 1.0);
  for (int c = 0; c < 3; ++c) {
    const Eigen::Matrix2d Q =
        Eigen::Vector2d(params.position_q[c], params.position_qd[c]).asDiagonal();
    const Eigen::Matrix<double, 1, 1> R(params.position_r[c]);
    position_gain_.row(c) = laws::SolveContinuousRiccati(A2, B2, Q, R).K;
  }
  attitude_gain_ = laws::DesignAttitudeLqr(context.model, params.attitude_q, params.attitude_qd,
                                           params.attitude_r)
                       .K;
  input_gain_ = laws::AttitudeInputGains(context.model);
  DoReset();
}

void LqrController::DoReset() {
  vertical_accel_ = context_.model.gravity_mps2;
  euler_des_.setZero();
  has_setpoint_ = false;
}

std::unique_ptr<Controller> LqrController::DoClone() const {
  return std::make_unique<LqrController>(*this);
}

Command LqrController::DoCompute(const ControlInput& in) {
  const QuadrotorParams& model = context_.model;
  const StateEstimate& x = in.state;

  if (in.outer_tick || !has_setpoint_) {
    const Vec3 e_p = in.ref.p_W - x.p_W;
    const Vec3 e_v = in.ref.v_W - x.v_W;
    const Vec3 u = in.ref.a_W + position_gain_.col(0).cwiseProduct(e_p) +
                   position_gain_.col(1).cwiseProduct(e_v) - in.dhat.translational;
    const laws::AttitudeSetpoint sp = laws::MapTanh(u, x.euler.z(), model.gravity_mps2, limits_);
    euler_des_.x() = sp.phi_d;
    euler_des_.y() = sp.theta_d;
    vertical_accel_ = sp.vertical_accel;
    has_setpoint_ = true;
  }
  euler_des_.z() = in.ref.yaw;

  Command cmd;
  cmd.thrust_N = laws::TiltCompensatedThrust(model.mass_kg, vertical_accel_, x.euler.x(),
                                             x.euler.y(), limits_.min_cos_tilt);

  const Vec3 eta_dot = EulerRateMatrix(x.euler) * x.w_B;
  Eigen::Matrix<double, 6, 1> X_err;
  X_err << x.euler.x() - euler_des_.x(), eta_dot.x(), x.euler.y() - euler_des_.y(), eta_dot.y(),
      WrapAngle(x.euler.z() - euler_des_.z()), eta_dot.z() - in.ref.yaw_rate;
  const Vec3 alpha_ff(0.0, 0.0, in.ref.yaw_acc);
  const Vec3 U_att =
      -attitude_gain_ * X_err + (alpha_ff - in.dhat.rotational).cwiseQuotient(input_gain_);
  const double l = model.arm_length_m;
  const Vec3& J = model.inertia_kgm2;
  cmd.tau_B = Vec3(l * U_att.x(), l * U_att.y(), U_att.z()) + x.w_B.cross(J.cwiseProduct(x.w_B));
  return cmd;
}

}  // namespace rotorlab
