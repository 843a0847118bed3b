#pragma once
// Parameters of the dual-loop sliding-mode cascade (spec §5–§8): one SlidingChannelGains per
// channel x, y, z (outer loop, virtual accelerations) and roll, pitch, yaw (inner loop, U2, U3,
// U4), the reaching law that distinguishes the families (§7.1 table), the fuzzy options (§7.3,
// §7.4), the tanh mapping limits (§6), the command filter (§6) and the optional LQR surface design
// (§8).
//
// The three families share the law u = (1/b)[r̈ − f + λė + ρs + kΨ − d̂] and the §7.5 gains; they
// differ only in Ψ:
//   kSign            SMC        Ψ = sign(s), sign(0) = 0
//   kSaturation      SMC-sat    Ψ = sat(s/φ_s)
//   kFuzzy2D         FSMC       Ψ = FLC2(ξ_sn, ξ_o)/0.6
//   kSignedDistance  DLSDF-SMC  Ψ = FLC1(G)/0.6,  G = (ξ_sn + α ξ_o)/√(1+α²)

#include <string_view>

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"
#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"

namespace rotorlab {

enum class ReachingLaw { kSign, kSaturation, kFuzzy2D, kSignedDistance };

// The registry name of the controller family that uses `law`: smc, smc_sat, fsmc, dlsdf.
std::string_view SlidingControllerName(ReachingLaw law);

// Gains of one channel (spec §7.1, §7.2, §7.5). Units follow the channel: for x, y, z the error is
// in m, so k is m/s² and φ_s m/s; for roll, pitch, yaw the error is in rad, k rad/s², φ_s rad/s.
struct SlidingChannelGains {
  double lambda = 1.0;  // λ [1/s]: surface slope, s = ė + λe
  double rho = 1.0;     // ρ [1/s]: proportional reaching rate
  double k = 0.5;       // k: switching gain (k_max of §11.3), Ψ ∈ [−1, 1]
  double phi_s = 0.3;   // φ_s: boundary-layer width in s units (sat and fuzzy normalisation)
  double beta_r = 0.2;  // β_r: dimensionless weight of L_o; β = β_r/λ, needs β λ = β_r < 1
  static void Declare(ParamDeclaration<SlidingChannelGains>& d);
  ValidationIssues Validate() const;
};

// Observer-based adaptation of the switching gain and the sliding slope (spec §11.3), off by
// default. On every evaluation of channel c with step dt (outer channels on outer ticks):
//   k_c = clip(k_min + κ δ̂_c, k_min, k_c,max)        δ̂_c = ControlInput::dhat_error_bound
//   λ_c → λ_c,0 [1 + γ_λ min(|d̂_c| / d_ref, 1)]       moved at most lambda_rate_limit·λ_c,0·dt
// (q_c = 4 λ_c⁴ / b_c² is the equivalent LQR weight, §8). k_c,max and λ_c,0 are the channel's
// gains (λ from the LQR design when surface_from_lqr). The recommended guards [U] hold the gains
// where they are while t < freeze_before_s or ‖p_d − p̂‖ > freeze_error_m. Needs an observer: the
// scenario rejects adaptation when none runs.
struct SlidingAdaptationParams {
  bool enabled = false;
  double kappa = 1.0;                  // κ
  double k_min_position = 0.1;         // m/s², x, y, z
  double k_min_attitude = 0.5;         // rad/s², roll, pitch, yaw
  double gamma_lambda = 0.5;           // γ_λ
  double d_ref_position_mps2 = 1.0;    // d_ref of x, y, z
  double d_ref_attitude_radps2 = 5.0;  // d_ref of roll, pitch, yaw
  double freeze_error_m = 0.5;         // guard: frozen while ‖e_p‖ exceeds it
  double freeze_before_s = 10.0;       // guard: frozen before t_settle
  double lambda_rate_limit = 1.0;      // |λ̇_c| ≤ lambda_rate_limit · λ_c,0 per second
  static void Declare(ParamDeclaration<SlidingAdaptationParams>& d);
  ValidationIssues Validate() const;
};

struct SlidingModeParams {
  ReachingLaw reaching = ReachingLaw::kSignedDistance;
  SlidingChannelGains x{0.8, 1.0, 0.5, 0.3, 0.2};
  SlidingChannelGains y{0.8, 1.0, 0.5, 0.3, 0.2};
  SlidingChannelGains z{1.0, 1.5, 0.5, 0.3, 0.2};
  SlidingChannelGains roll{10.0, 10.0, 3.0, 0.3, 0.2};
  SlidingChannelGains pitch{10.0, 10.0, 3.0, 0.3, 0.2};
  SlidingChannelGains yaw{4.0, 6.0, 1.0, 0.3, 0.2};
  fuzzy::TNorm t_norm = fuzzy::TNorm::kProduct;  // FLC2 inference (FSMC)
  double alpha = 1.0;                            // slope of the SDF switching line (eq. 26)
  double max_tilt_rad = 0.5235987755982988;      // φ_max = θ_max = 30° of the tanh mapping
  double min_vertical_accel_g = 0.3;             // w_min = 0.3 g
  double min_cos_tilt = 0.5;                     // c_min of the U1 tilt compensation
  double command_filter_omega_radps = 20.0;      // ω_f
  double command_filter_zeta = 1.0;              // ζ_f
  bool exact_inverse_mapping = false;            // §6 alternative [U] instead of tanh
  // §8: λ of every channel from the LQR weight q, λ = (b² q/4)^{1/4}, replacing the λ above.
  bool surface_from_lqr = false;
  Vec3 lqr_q_position{1.6384, 1.6384, 4.0};    // q_x, q_y, q_z (b = 1): 4 lambda^4 exactly
  Vec3 lqr_q_attitude{2720.7, 2720.7, 14.75};  // q11, q33, q55 (b = l/J_φ, l/J_θ, 1/J_ψ)
  SlidingAdaptationParams adaptation;          // §11.3, off by default
  static void Declare(ParamDeclaration<SlidingModeParams>& d);
  ValidationIssues Validate() const;
};

// §7.5 gains with the family's reaching law.
SlidingModeParams SmcDefaults();     // sign
SlidingModeParams SmcSatDefaults();  // saturation
SlidingModeParams FsmcDefaults();    // FLC2 (7x7 table)
SlidingModeParams DlsdfDefaults();   // FLC1 on the signed distance

}  // namespace rotorlab
