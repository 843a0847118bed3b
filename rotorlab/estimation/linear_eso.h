#pragma once
// Linear extended-state observer of one channel (spec §10.1, the paper's eqs. 28–31 with Gao's
// bandwidth parameterisation). Channel model ÿ = f + u^mod + d with d an extended state; z = (z1,
// z2, z3) estimates (y, ẏ, d):
//   e_o = y − z1
//   ż1 = z2 + β1 e_o
//   ż2 = z3 + f + u^mod + β2 e_o
//   ż3 = β3 e_o                          d̂ = z3,  ḋ̂ = β3 e_o (the §11.3 adaptation signal)
//   (β1, β2, β3) = (3ω_o, 3ω_o², ω_o³)  ⇒  the error matrix H = A_e − L C has det(sI − H) = (s +
//   ω_o)³.
// Units follow the channel: y in m and d in m/s² for x, y, z; y in rad and d in rad/s² for φ, θ, ψ.
//
// Discretisation over one step h, with y, f and u^mod held over the step:
//   kEuler  z+ = z + h ż(z)  (all right-hand sides from the old z); needs ω_o·h ≤ 0.1
//   kZoh    z+ = Φ z + Γ (y, f + u^mod)ᵀ,  Φ = e^{Hh},  Γ = ∫₀ʰ e^{Hs} ds [L, e2], exact for held
//   inputs
// For an angle channel (yaw), wrap_angle makes e_o = WrapAngle(y − z1), so z1 follows the angle
// across ±π without a jump; z1 itself is then an unwrapped angle.
//
// Update() allocates nothing: Φ and Γ are fixed-size and recomputed only when h changes.

#include <Eigen/Core>

#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"
#include "rotorlab/estimation/estimation_params.h"

namespace rotorlab {

struct LinearEsoParams {
  double bandwidth_radps = 4.0;  // ω_o
  double dt_s = 0.01;            // the step Update() will be called with (checked against ω_o)
  EsoDiscretisation discretisation = EsoDiscretisation::kEuler;
  bool wrap_angle = false;
  // bandwidth > 0, dt > 0 and, for Euler, ω_o·dt ≤ kMaxEulerBandwidthStep.
  ValidationIssues Validate() const;
};

class LinearEso {
 public:
  // Throws std::invalid_argument if params.Validate() reports a problem. State z = 0.
  explicit LinearEso(const LinearEsoParams& params);

  // z = (y0, 0, 0) (spec §10.1 initialisation).
  void Reset(double y0);
  // Any state, e.g. to warm-start or to probe the discrete map in tests.
  void SetState(const Eigen::Vector3d& z);

  // One step of length h with measurement y, known dynamics f and applied input u_mod.
  void Update(double y, double f, double u_mod, double h);

  double z1() const { return z_(0); }
  double z2() const { return z_(1); }
  double d_hat() const { return z_(2); }
  // β3 e_o of the last update (0 before the first).
  double d_hat_rate() const { return d_hat_rate_; }
  const Eigen::Vector3d& state() const { return z_; }
  const Eigen::Vector3d& gains() const { return beta_; }
  const LinearEsoParams& params() const { return params_; }

  // (β1, β2, β3) = (3ω, 3ω², ω³).
  static Eigen::Vector3d Gains(double omega_o);
  // H = A_e − L C = [[−3ω, 1, 0], [−3ω², 0, 1], [−ω³, 0, 0]].
  static Eigen::Matrix3d ErrorMatrix(double omega_o);

 private:
  void UpdateZohMatrices(double h);

  LinearEsoParams params_;
  Eigen::Vector3d beta_;
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();
  double d_hat_rate_ = 0.0;
  // ZOH only: z+ = phi_ z + gamma_ (y, f + u).
  double zoh_h_ = 0.0;
  Eigen::Matrix3d phi_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 3, 2> gamma_ = Eigen::Matrix<double, 3, 2>::Zero();
};

}  // namespace rotorlab
