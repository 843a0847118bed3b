#include "rotorlab/control/super_twisting_controller.h"

#include <cmath>

#include "rotorlab/control/laws/attitude_errors.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

double Sign(double s) {
  return s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
}

}  // namespace

double SuperTwistingChannel::Step(double b, double f, double e, double e_dot, double r_ddot,
                                  double d_hat, double h) {
  s_ = e_dot + lambda_ * e;
  const double sign_s = Sign(s_);
  const double u =
      (r_ddot - f + lambda_ * e_dot + k1_ * std::sqrt(std::abs(s_)) * sign_s + v_ - d_hat) / b;
  v_ += h * k2_ * sign_s;
  return u;
}

SuperTwistingController::SuperTwistingController(const SuperTwistingParams& params,
                                                 const ControllerContext& context)
    : params_(params),
      context_(context),
      limits_{params.max_tilt_rad, params.min_vertical_accel_g, params.min_cos_tilt},
      roll_filter_(params.command_filter_omega_radps, params.command_filter_zeta),
      pitch_filter_(params.command_filter_omega_radps, params.command_filter_zeta) {
  const QuadrotorParams& m = context_.model;
  const Vec3& J = m.inertia_kgm2;
  const double l = m.arm_length_m;
  b_att_ = Vec3(l / J.x(), l / J.y(), 1.0 / J.z());
  coupling_ = Vec3((J.y() - J.z()) / J.x(), (J.z() - J.x()) / J.y(), (J.x() - J.y()) / J.z());
  for (int i = 0; i < 3; ++i) {
    channels_[i] = SuperTwistingChannel(params_.position_lambda[i], params_.position_lipschitz[i]);
    channels_[i + 3] =
        SuperTwistingChannel(params_.attitude_lambda[i], params_.attitude_lipschitz[i]);
  }
  DoReset();
}

void SuperTwistingController::DoReset() {
  for (auto& c : channels_) c.Reset();
  roll_filter_.Reset();
  pitch_filter_.Reset();
  setpoint_ = laws::AttitudeSetpoint{0.0, 0.0, context_.model.gravity_mps2};
  roll_cmd_ = pitch_cmd_ = laws::FilteredCommand{};
  has_setpoint_ = false;
}

std::unique_ptr<Controller> SuperTwistingController::DoClone() const {
  return std::make_unique<SuperTwistingController>(*this);
}

void SuperTwistingController::RunOuterLoop(const ControlInput& in) {
  const StateEstimate& x = in.state;
  const Vec3 e = in.ref.p_W - x.p_W;
  const Vec3 e_dot = in.ref.v_W - x.v_W;
  Vec3 u;
  for (int i = 0; i < 3; ++i) {
    u[i] = channels_[i].Step(1.0, 0.0, e[i], e_dot[i], in.ref.a_W[i], in.dhat.translational[i],
                             context_.outer_dt_s);
  }
  setpoint_ = laws::MapTanh(u, x.euler.z(), context_.model.gravity_mps2, limits_);
  has_setpoint_ = true;
}

Command SuperTwistingController::DoCompute(const ControlInput& in) {
  if (in.outer_tick || !has_setpoint_) RunOuterLoop(in);

  const StateEstimate& x = in.state;
  const double h = context_.inner_dt_s;
  roll_cmd_ = roll_filter_.Step(setpoint_.phi_d, h);
  pitch_cmd_ = pitch_filter_.Step(setpoint_.theta_d, h);

  const laws::AttitudeTrig trig = laws::CalcAttitudeTrig(x.euler);
  const laws::AttitudeChannelErrors err = laws::CalcAttitudeChannelErrors(
      x.euler, trig, x.w_B, roll_cmd_, pitch_cmd_, in.ref, coupling_);
  const Vec3& f = err.f;
  const Vec3& e = err.e;
  const Vec3& e_dot = err.e_dot;
  const Vec3& r_ddot = err.r_ddot;

  Vec3 u;
  for (int i = 0; i < 3; ++i) {
    u[i] =
        channels_[i + 3].Step(b_att_[i], f[i], e[i], e_dot[i], r_ddot[i], in.dhat.rotational[i], h);
  }

  const QuadrotorParams& model = context_.model;
  Command cmd;
  cmd.thrust_N = laws::TiltCompensatedThrustFromCos(model.mass_kg, setpoint_.vertical_accel,
                                                    trig.cf, trig.ct, limits_.min_cos_tilt);
  const double l = model.arm_length_m;
  cmd.tau_B = Vec3(l * u.x(), l * u.y(), u.z());
  return cmd;
}

}  // namespace rotorlab
