#pragma once
// Parameters of SuperTwistingController ("stsmc"): Levant's super-twisting algorithm per channel on
// the paper's cascade (equations in super_twisting_controller.h). Each channel is set by its
// surface slope λ and a Lipschitz bound L of the lumped uncertainty's rate, |Δ̇| ≤ L; the twisting
// gains are the classical choice (Levant 1998, Moreno & Osorio 2012)
//   k1 = 1.5 √L,   k2 = 1.1 L,
// which makes s = ṡ = 0 reached in finite time for any |Δ̇| ≤ L. Units of L: m/s³ for x, y, z (the
// channel's s is in m/s, its input in m/s²) and rad/s³ for roll, pitch, yaw.
// λ is the paper's §7.5 slope of each channel; the mapping and command-filter defaults are §6's,
// so that the only difference from the paper's SMC is the reaching law.
// Choice of L. Position: L = 1 m/s³, about the typical (1σ) rate of the paper's D1 random
// disturbance (σ/τ ≈ 1.3 m/s³; its mean step through the 0.3-s filter peaks at 2 m/s³). A larger L
// covers the peaks but the discrete-time STA at the 100-Hz outer rate then chatters more (measured
// on the default helix, truth states, 60 s: L = 0.5/1/2 m/s³ gave steady-state RMS errors of
// 1.0/1.9/3.5 mm without disturbance and 17/9.6/6.4 mm with D1 and no observer). Attitude: the
// residual there is mostly the unmodelled 20-ms motor lag; L = 20 rad/s³ (roll, pitch) and
// 5 rad/s³ (yaw) (L = 5…50 in roll/pitch moved the helix error by less than 0.2 mm).

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

struct SuperTwistingParams {
  Vec3 position_lambda{0.8, 0.8, 1.0};       // λ_x, λ_y, λ_z [1/s]
  Vec3 position_lipschitz{1.0, 1.0, 1.0};    // L_x, L_y, L_z [m/s³]
  Vec3 attitude_lambda{10.0, 10.0, 4.0};     // λ_φ, λ_θ, λ_ψ [1/s]
  Vec3 attitude_lipschitz{20.0, 20.0, 5.0};  // L_φ, L_θ, L_ψ [rad/s³]
  double max_tilt_rad = 0.5235987755982988;  // φ_max = θ_max of the tanh mapping (§6)
  double min_vertical_accel_g = 0.3;         // w_min / g
  double min_cos_tilt = 0.5;                 // c_min of the U1 tilt compensation
  double command_filter_omega_radps = 20.0;  // ω_f
  double command_filter_zeta = 1.0;          // ζ_f

  // Every invalid field, keyed by field name ("attitude_lipschitz[2]").
  static void Declare(ParamDeclaration<SuperTwistingParams>& d);
  ValidationIssues Validate() const;
};

}  // namespace rotorlab
