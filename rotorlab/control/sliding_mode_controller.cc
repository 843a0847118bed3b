#include "rotorlab/control/sliding_mode_controller.h"

#include <algorithm>
#include <cmath>

#include "rotorlab/control/laws/attitude_errors.h"
#include "rotorlab/control/laws/lqr_design.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

SlidingModeParams WithReaching(SlidingModeParams p, ReachingLaw reaching) {
  p.reaching = reaching;
  return p;
}

}  // namespace

SlidingModeController::SlidingModeController(const SlidingModeParams& params,
                                             const ControllerContext& context)
    : params_(params),
      context_(context),
      reaching_{params.reaching, params.t_norm, params.alpha},
      limits_{params.max_tilt_rad, params.min_vertical_accel_g, params.min_cos_tilt},
      gains_{params.x, params.y, params.z, params.roll, params.pitch, params.yaw},
      inner_(params.command_filter_omega_radps, params.command_filter_zeta,
             laws::CalcAttitudeChannelModel(context.model)) {
  const Vec3& b_att = inner_.model().b;
  b_ = {1.0, 1.0, 1.0, b_att.x(), b_att.y(), b_att.z()};
  if (params_.surface_from_lqr) {
    for (int i = 0; i < 3; ++i) {
      gains_[i].lambda = laws::SlidingSlopeFromLqrWeight(b_[i], params_.lqr_q_position[i]);
      gains_[i + 3].lambda = laws::SlidingSlopeFromLqrWeight(b_[i + 3], params_.lqr_q_attitude[i]);
    }
  }
  base_gains_ = gains_;
  DoReset();
}

SlidingModeController::SlidingModeController(const SlidingModeParams& params,
                                             const ControllerContext& context, ReachingLaw reaching)
    : SlidingModeController(WithReaching(params, reaching), context) {}

void SlidingModeController::DoReset() {
  gains_ = base_gains_;
  for (int c = 0; c < kSlidingChannelCount; ++c) {
    scales_[c] = laws::CalcReachingScales(reaching_, gains_[c]);
  }
  position_error_m_ = 0.0;
  inner_.Reset();
  channels_.fill(laws::ChannelResult{});
  setpoint_ = laws::AttitudeSetpoint{0.0, 0.0, context_.model.gravity_mps2};
  exact_thrust_N_ = context_.model.hover_thrust_N();
  has_setpoint_ = false;
}

void SlidingModeController::AdaptChannel(int c, double t, double d_hat, double error_bound,
                                         double dt) {
  const SlidingAdaptationParams& a = params_.adaptation;
  if (!a.enabled) return;
  if (t < a.freeze_before_s || position_error_m_ > a.freeze_error_m) return;
  const bool position = c < 3;
  const SlidingChannelGains& base = base_gains_[c];
  SlidingChannelGains& g = gains_[c];
  const double k_min = position ? a.k_min_position : a.k_min_attitude;
  g.k = std::clamp(k_min + a.kappa * error_bound, k_min, base.k);
  const double d_ref = position ? a.d_ref_position_mps2 : a.d_ref_attitude_radps2;
  const double lambda_target =
      base.lambda * (1.0 + a.gamma_lambda * std::min(std::abs(d_hat) / d_ref, 1.0));
  const double max_step = a.lambda_rate_limit * base.lambda * dt;
  g.lambda += std::clamp(lambda_target - g.lambda, -max_step, max_step);
  scales_[c] = laws::CalcReachingScales(reaching_, g);
}

std::unique_ptr<Controller> SlidingModeController::DoClone() const {
  return std::make_unique<SlidingModeController>(*this);
}

void SlidingModeController::RunOuterLoop(const ControlInput& in) {
  const StateEstimate& x = in.state;
  const Vec3 e = in.ref.p_W - x.p_W;
  const Vec3 e_dot = in.ref.v_W - x.v_W;
  position_error_m_ = e.norm();
  Vec3 u;
  for (int i = 0; i < 3; ++i) {
    AdaptChannel(i, in.t, in.dhat.translational[i], in.dhat_error_bound.translational[i],
                 context_.outer_dt_s);
    channels_[i] = laws::ComputeSlidingChannel(reaching_, gains_[i], scales_[i],
                                               laws::ChannelModel{b_[i], 0.0}, e[i], e_dot[i],
                                               in.ref.a_W[i], in.dhat.translational[i]);
    u[i] = channels_[i].u;
  }
  const double yaw = x.euler.z();
  const double g = context_.model.gravity_mps2;
  if (params_.exact_inverse_mapping) {
    const laws::ThrustAndAttitude m =
        laws::MapExactInverse(u, yaw, context_.model.mass_kg, g, limits_);
    setpoint_ = {m.phi_d, m.theta_d, std::max(u.z() + g, limits_.min_vertical_accel_g * g)};
    exact_thrust_N_ = m.thrust_N;
  } else {
    setpoint_ = laws::MapTanh(u, yaw, g, limits_);
  }
  has_setpoint_ = true;
}

Command SlidingModeController::DoCompute(const ControlInput& in) {
  // §5 order: the outer law and the mapping first on an outer tick, then the inner loop.
  if (in.outer_tick || !has_setpoint_) RunOuterLoop(in);

  const StateEstimate& x = in.state;
  const double h = context_.inner_dt_s;
  // One evaluation of the measured attitude's trigonometry for W(η̂) and the thrust compensation.
  const laws::AttitudeTrig trig = laws::CalcAttitudeTrig(x.euler);
  const laws::AttitudeChannelErrors err =
      inner_.Step(setpoint_.phi_d, setpoint_.theta_d, x.euler, trig, x.w_B, in.ref, h);
  const Vec3& f = err.f;
  const Vec3& e = err.e;
  const Vec3& e_dot = err.e_dot;
  const Vec3& r_ddot = err.r_ddot;

  Vec3 u;
  for (int i = 0; i < 3; ++i) {
    const int c = i + 3;
    AdaptChannel(c, in.t, in.dhat.rotational[i], in.dhat_error_bound.rotational[i], h);
    channels_[c] = laws::ComputeSlidingChannel(reaching_, gains_[c], scales_[c],
                                               laws::ChannelModel{b_[c], f[i]}, e[i], e_dot[i],
                                               r_ddot[i], in.dhat.rotational[i]);
    u[i] = channels_[c].u;
  }

  const QuadrotorParams& model = context_.model;
  Command cmd;
  cmd.thrust_N = params_.exact_inverse_mapping
                     ? exact_thrust_N_
                     : laws::TiltCompensatedThrustFromCos(model.mass_kg, setpoint_.vertical_accel,
                                                          trig.cf, trig.ct, limits_.min_cos_tilt);
  cmd.tau_B = inner_.model().BodyTorque(u);
  return cmd;
}

std::unique_ptr<SlidingModeController> MakeSlidingModeController(const SlidingModeParams& params,
                                                                 const ControllerContext& context) {
  switch (params.reaching) {
    case ReachingLaw::kFuzzy2D:
      return std::make_unique<FuzzySlidingModeController>(params, context);
    case ReachingLaw::kSignedDistance:
      return std::make_unique<DlsdfSlidingModeController>(params, context);
    case ReachingLaw::kSign:
    case ReachingLaw::kSaturation:
      break;
  }
  return std::make_unique<SlidingModeController>(params, context);
}

}  // namespace rotorlab
