#pragma once
// The paper's dual-loop sliding-mode cascade (spec §5–§8, §11.1–11.2) and its three families:
//   SlidingModeController        "smc"     Ψ = sign(s)          (or any reaching law its params
//   name) FuzzySlidingModeController   "fsmc"    Ψ = FLC2(ξ_sn, ξ_o)/0.6 DlsdfSlidingModeController
//   "dlsdf"   Ψ = FLC1(G)/0.6       (SDF-SMC in both loops)
// name() follows the reaching law actually used (smc, smc_sat, fsmc, dlsdf).
//
// Outer loop (outer ticks, ControlInput::outer_tick): channels x, y, z with y = p̂, ẏ = v̂, b = 1,
// f = 0, reference p_d, ṗ_d, p̈_d and d̂ = dhat.translational:
//   u_c = r̈ + λė + ρs + kΨ − d̂_c                                        [m/s²]
//   → tanh mapping (§6, measured ψ̂): φ_d, θ_d and w = max(u_z + g, w_min).
// Inner loop (every tick):
//   command filters (§6) on φ_d, θ_d → (φ_c, φ̇_c, φ̈_c), (θ_c, θ̇_c, θ̈_c); ψ_d, ψ̇_d, ψ̈_d from the
//   trajectory; y = η̂, ẏ = η̇ = W(η̂) ω̃; yaw error wrapped to (−π, π];
//   f = (a1 θ̇ψ̇, a2 φ̇ψ̇, a3 φ̇θ̇), a1 = (J_θ − J_ψ)/J_φ, a2 = (J_ψ − J_φ)/J_θ, a3 = (J_φ − J_θ)/J_ψ;
//   b = (l/J_φ, l/J_θ, 1/J_ψ); d̂ = dhat.rotational;
//   U2, U3, U4 from the channel law, U1 = m w / max(cos φ̂ cos θ̂, c_min);
//   output Command{U1, (l U2, l U3, U4)}.
// The filters, the channel model and the errors: laws::AttitudeInnerLoop (attitude_errors.h),
// shared with SuperTwistingController.
// The model (m, g, l, J) is the controller's ControllerContext::model, which may differ from the
// truth. With surface_from_lqr, λ of every channel is the §8 LQR slope λ = (b² q/4)^{1/4}.
// Assumes |θ̂| < 90° (W(η̂)); the mapping keeps |φ_d|, |θ_d| ≤ 30°.
//
// Compute() allocates nothing and makes no virtual call below DoCompute.

#include <array>
#include <memory>
#include <string_view>

#include "rotorlab/control/controller.h"
#include "rotorlab/control/laws/attitude_errors.h"
#include "rotorlab/control/laws/command_filter.h"
#include "rotorlab/control/laws/sliding_law.h"
#include "rotorlab/control/laws/tanh_mapping.h"
#include "rotorlab/control/sliding_mode_params.h"

namespace rotorlab {

enum class SlidingChannel { kX, kY, kZ, kRoll, kPitch, kYaw };
inline constexpr int kSlidingChannelCount = 6;

class SlidingModeController : public Controller {
 public:
  SlidingModeController(const SlidingModeParams& params, const ControllerContext& context);

  const SlidingModeParams& params() const { return params_; }
  // The gains the laws use now: the params' gains, λ replaced by the LQR slope when
  // surface_from_lqr, k and λ adapted when params.adaptation.enabled (§11.3).
  const SlidingChannelGains& gains(SlidingChannel c) const { return gains_[Index(c)]; }
  const SlidingChannelGains& base_gains(SlidingChannel c) const { return base_gains_[Index(c)]; }
  // b_c of the channel model (1 for x, y, z; l/J_φ, l/J_θ, 1/J_ψ).
  double input_gain(SlidingChannel c) const { return b_[Index(c)]; }
  // The channel's values on its last evaluation (outer channels: last outer tick).
  const laws::ChannelResult& channel(SlidingChannel c) const { return channels_[Index(c)]; }
  // φ_d, θ_d and w of the last outer tick.
  const laws::AttitudeSetpoint& attitude_setpoint() const { return setpoint_; }
  // Filtered roll and pitch references of the last inner tick.
  const laws::FilteredCommand& roll_command() const { return inner_.roll_command(); }
  const laws::FilteredCommand& pitch_command() const { return inner_.pitch_command(); }

 protected:
  // For the named families: params with the reaching law replaced by `reaching`.
  SlidingModeController(const SlidingModeParams& params, const ControllerContext& context,
                        ReachingLaw reaching);

 private:
  static constexpr int Index(SlidingChannel c) { return static_cast<int>(c); }

  Command DoCompute(const ControlInput& input) override;
  void DoReset() override;
  std::unique_ptr<Controller> DoClone() const override;
  std::string_view DoName() const override { return SlidingControllerName(params_.reaching); }

  void RunOuterLoop(const ControlInput& input);

  SlidingModeParams params_;
  ControllerContext context_;
  laws::ReachingOptions reaching_;
  laws::TiltMappingLimits limits_;
  // §11.3: moves k and λ of channel c toward their adapted values before its law runs.
  void AdaptChannel(int c, double t, double d_hat, double error_bound, double dt);

  // The channel gains before adaptation (λ from the LQR design when surface_from_lqr) and the
  // gains the laws use: equal unless the §11.3 adaptation is on.
  std::array<SlidingChannelGains, kSlidingChannelCount> base_gains_;
  std::array<SlidingChannelGains, kSlidingChannelCount> gains_;
  // CalcReachingScales of gains_[c], kept in step with every change of the gains.
  std::array<laws::ReachingScales, kSlidingChannelCount> scales_;
  std::array<double, kSlidingChannelCount> b_;  // 1, 1, 1, then the attitude model's b

  // State (restored by Reset()).
  laws::AttitudeInnerLoop inner_;  // command filters, attitude channel model and errors
  std::array<laws::ChannelResult, kSlidingChannelCount> channels_{};
  laws::AttitudeSetpoint setpoint_;
  double exact_thrust_N_ = 0.0;  // U1 of the exact-inverse mapping (outer rate)
  bool has_setpoint_ = false;
  double position_error_m_ = 0.0;  // ‖p_d − p̂‖ of the last outer tick (adaptation guard)
};

class FuzzySlidingModeController final : public SlidingModeController {
 public:
  // Uses params with reaching = kFuzzy2D whatever params.reaching says.
  FuzzySlidingModeController(const SlidingModeParams& params, const ControllerContext& context)
      : SlidingModeController(params, context, ReachingLaw::kFuzzy2D) {}

 private:
  std::unique_ptr<Controller> DoClone() const override {
    return std::make_unique<FuzzySlidingModeController>(*this);
  }
};

class DlsdfSlidingModeController final : public SlidingModeController {
 public:
  // Uses params with reaching = kSignedDistance whatever params.reaching says.
  DlsdfSlidingModeController(const SlidingModeParams& params, const ControllerContext& context)
      : SlidingModeController(params, context, ReachingLaw::kSignedDistance) {}

 private:
  std::unique_ptr<Controller> DoClone() const override {
    return std::make_unique<DlsdfSlidingModeController>(*this);
  }
};

// The class that matches params.reaching (kFuzzy2D → FSMC, kSignedDistance → DLSDF, else the base).
std::unique_ptr<SlidingModeController> MakeSlidingModeController(const SlidingModeParams& params,
                                                                 const ControllerContext& context);

}  // namespace rotorlab
