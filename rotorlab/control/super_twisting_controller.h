#pragma once
// SuperTwistingController ("stsmc"): second-order sliding mode, Levant's super-twisting algorithm
// (STA), per channel on the same cascade as the paper's SMC (spec §5–§7). Like for like with
// SlidingModeController: the outer channels, the §6 tanh mapping (laws/tanh_mapping.h), the §6
// command filter (laws/command_filter.h), the Euler-rate channel models and the outputs are the
// same; only the reaching law differs.
//
// Channel model (spec §7.1): ÿ = f + b u + d. With e = r − y, ė = ṙ − ẏ, s = ė + λe:
//   u = (1/b) [ r̈ − f + λė + k1 |s|^½ sign(s) + v − d̂ ],    v̇ = k2 sign(s),  v(0) = 0
// Substituting, ṡ = r̈ − f − b u − d + λė gives, with Δ = d − d̂ (and any model error in f, b),
//   ṡ = −k1 |s|^½ sign(s) + w,   ẇ = −k2 sign(s) − Δ̇,   w = −v − Δ,
// the standard STA form: s = ṡ = 0 in finite time for |Δ̇| ≤ L when k1 = 1.5√L, k2 = 1.1L
// (SuperTwistingParams). The control is continuous (the discontinuity is integrated), so it does
// not chatter like the sign-law SMC. Discrete time: u_n uses v_n, then v_{n+1} = v_n + h k2
// sign(s_n) (forward Euler at the channel's loop rate h; sign(0) = 0).
//
// Outer loop (outer ticks, h = outer_dt_s): x, y, z with y = p̂, ẏ = v̂, b = 1, f = 0, r = p_d,
//   d̂ = dhat.translational → virtual accelerations u → tanh mapping with the measured yaw:
//   φ_d, θ_d, w = max(u_z + g, w_min).
// Inner loop (every tick, h = inner_dt_s): command filters on φ_d, θ_d → (r, ṙ, r̈) for roll and
//   pitch; ψ_d, ψ̇_d, ψ̈_d from the trajectory; y = η̂, ẏ = η̇ = W(η̂) ω; yaw error wrapped;
//   f = (a1 θ̇ψ̇, a2 φ̇ψ̇, a3 φ̇θ̇), a1 = (J_θ − J_ψ)/J_φ, a2 = (J_ψ − J_φ)/J_θ, a3 = (J_φ − J_θ)/J_ψ;
//   b = (l/J_φ, l/J_θ, 1/J_ψ); d̂ = dhat.rotational → U2, U3, U4;
//   U1 = m w / max(cos φ̂ cos θ̂, c_min). Output Command{U1, (l U2, l U3, U4)}.
//   (The filters, the channel model and the errors: laws::AttitudeInnerLoop, as for the SMC.)
// At hover with a hover reference every s is 0, so v stays 0, u = 0, U1 = m g and τ = 0 exactly.
// Assumes |θ̂| < 90° (W(η̂)); the mapping keeps |φ_d|, |θ_d| ≤ max_tilt_rad. Compute() allocates
// nothing.

#include <array>
#include <cmath>
#include <memory>
#include <string_view>

#include "rotorlab/control/controller.h"
#include "rotorlab/control/laws/attitude_errors.h"
#include "rotorlab/control/laws/command_filter.h"
#include "rotorlab/control/laws/tanh_mapping.h"
#include "rotorlab/control/super_twisting_params.h"

namespace rotorlab {

// One super-twisting channel. Gains from the surface slope and the Lipschitz bound L of Δ̇.
class SuperTwistingChannel {
 public:
  SuperTwistingChannel() = default;
  SuperTwistingChannel(double lambda, double lipschitz)
      : lambda_(lambda), k1_(1.5 * std::sqrt(lipschitz)), k2_(1.1 * lipschitz) {}

  // u for the channel ÿ = f + b u + d at this tick, then v advanced by h.
  double Step(double b, double f, double e, double e_dot, double r_ddot, double d_hat, double h);
  void Reset() {
    v_ = 0.0;
    s_ = 0.0;
  }

  double lambda() const { return lambda_; }
  double k1() const { return k1_; }
  double k2() const { return k2_; }
  double v() const { return v_; }  // the integral term (after the last step)
  double s() const { return s_; }  // s of the last step

 private:
  double lambda_ = 1.0;
  double k1_ = 1.5;
  double k2_ = 1.1;
  double v_ = 0.0;
  double s_ = 0.0;
};

class SuperTwistingController final : public Controller {
 public:
  enum Channel { kX, kY, kZ, kRoll, kPitch, kYaw };

  SuperTwistingController(const SuperTwistingParams& params, const ControllerContext& context);

  const SuperTwistingParams& params() const { return params_; }
  const SuperTwistingChannel& channel(Channel c) const { return channels_[c]; }
  const laws::AttitudeSetpoint& attitude_setpoint() const { return setpoint_; }
  const laws::FilteredCommand& roll_command() const { return inner_.roll_command(); }
  const laws::FilteredCommand& pitch_command() const { return inner_.pitch_command(); }

 private:
  Command DoCompute(const ControlInput& input) override;
  void DoReset() override;
  std::unique_ptr<Controller> DoClone() const override;
  std::string_view DoName() const override { return "stsmc"; }

  void RunOuterLoop(const ControlInput& input);

  SuperTwistingParams params_;
  ControllerContext context_;
  laws::TiltMappingLimits limits_;

  // State (restored by Reset()).
  laws::AttitudeInnerLoop inner_;  // command filters, attitude channel model and errors
  std::array<SuperTwistingChannel, 6> channels_;
  laws::AttitudeSetpoint setpoint_;
  bool has_setpoint_ = false;
};

}  // namespace rotorlab
