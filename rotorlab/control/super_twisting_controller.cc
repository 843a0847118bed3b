#include "rotorlab/control/super_twisting_controller.h"

#include <cmath>

#include "rotorlab/control/laws/sliding_law.h"

namespace rotorlab {

double SuperTwistingChannel::Step(double b, double f, double e, double e_dot, double r_ddot,
                                  double d_hat, double h) {
  s_ = laws::SlidingSurface(e, e_dot, lambda_);
  const double sign_s = laws::SignReaching(s_);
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
      inner_(params.command_filter_omega_radps, params.command_filter_zeta,
             laws::CalcAttitudeChannelModel(context.model)) {
  for (int i = 0; i < 3; ++i) {
    channels_[i] = SuperTwistingChannel(params_.position_lambda[i], params_.position_lipschitz[i]);
    channels_[i + 3] =
        SuperTwistingChannel(params_.attitude_lambda[i], params_.attitude_lipschitz[i]);
  }
  DoReset();
}

void SuperTwistingController::DoReset() {
  for (auto& c : channels_) c.Reset();
  inner_.Reset();
  setpoint_ = laws::AttitudeSetpoint{0.0, 0.0, context_.model.gravity_mps2};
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
  const laws::AttitudeTrig trig = laws::CalcAttitudeTrig(x.euler);
  const laws::AttitudeChannelErrors err =
      inner_.Step(setpoint_.phi_d, setpoint_.theta_d, x.euler, trig, x.w_B, in.ref, h);
  const Vec3& f = err.f;
  const Vec3& e = err.e;
  const Vec3& e_dot = err.e_dot;
  const Vec3& r_ddot = err.r_ddot;

  const Vec3& b = inner_.model().b;
  Vec3 u;
  for (int i = 0; i < 3; ++i) {
    u[i] = channels_[i + 3].Step(b[i], f[i], e[i], e_dot[i], r_ddot[i], in.dhat.rotational[i], h);
  }

  const QuadrotorParams& model = context_.model;
  Command cmd;
  cmd.thrust_N = laws::TiltCompensatedThrustFromCos(model.mass_kg, setpoint_.vertical_accel,
                                                    trig.cf, trig.ct, limits_.min_cos_tilt);
  cmd.tau_B = inner_.model().BodyTorque(u);
  return cmd;
}

}  // namespace rotorlab
