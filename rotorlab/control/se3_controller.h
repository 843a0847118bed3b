#pragma once
// GeometricSe3Controller ("se3"): Lee, Leok & McClamroch, "Geometric tracking control of a
// quadrotor UAV on SE(3)", CDC 2010, in this project's conventions. A baseline next to the paper's
// sliding-mode controllers; same Command (U1, τ_B) and mixer.
//
// Sign convention. Lee et al. use z down, so their plant is m ẍ = m g e3 − f R e3 and their thrust
// f = −(−k_x e_x − k_v e_v − m g e3 + m ẍ_d)·R e3. Here z is up (spec §0): m ẍ = f R e3 − m g e3,
// so the desired force is F = −k_x e_x − k_v e_v + m g e3 + m ẍ_d (e_x = x − x_d, e_v = v − v_d,
// Lee's actual − desired) and f = F·R e3. Both say "push along the force that would make the error
// dynamics m ë = −k_x e − k_v e_v".
//
// Per unit mass and with the observer estimate d̂ (zero without observer):
//   F/m  = ẍ_d + g e3 − d̂_trans + K_x (x_d − x) + K_v (v_d − v),  F_z ≥ min_vertical_accel_g · g
//   U1   = max(0, m F·R e3)
//   b_3d = F/|F|;  b_1d from the yaw reference: b_1 = (y_c × b_3d)/|y_c × b_3d|,
//          y_c = (−sin ψ_d, cos ψ_d, 0), b_2 = b_3d × b_1,  R_d = [b_1 b_2 b_3d].
//          (Lee project b_1d = (cos ψ_d, sin ψ_d, 0) instead; this choice makes the ZYX yaw of R_d
//          equal ψ_d exactly, which is the yaw the Reference and the logs use; the two differ by a
//          rotation about b_3d of second order in the tilt.)
//   e_R  = ½ (R_dᵀ R − Rᵀ R_d)^∨,   e_Ω = Ω − Rᵀ R_d Ω_d
//   M    = J[−K_R e_R − K_Ω e_Ω − d̂_rot] + Ω × JΩ − J(Ω̂ Rᵀ R_d Ω_d − Rᵀ R_d Ω̇_d)
// with K_x, K_v, K_R, K_Ω the diagonal gains of Se3Params (Lee's scalar gains divided by m or J).
//
// Ω_d = (R_dᵀ Ṙ_d)^∨ and Ω̇_d = (R_dᵀ R̈_d)^∨ (skew part) are computed analytically, not by finite
// differences: Ṙ_d and R̈_d follow from differentiating the normalisations of b_3d and b_1 by the
// chain rule (laws::DesiredAttitudeFromForce, laws/attitude_geometry.h), given ψ̇_d, ψ̈_d and
//   Ḟ/m = j_d + K_x (v_d − v) + K_v (a_d − â)
//   F̈/m = s_d + K_x (a_d − â) + K_v (j_d − ĵ)
// where j_d, s_d are the reference's jerk and snap and the vehicle's acceleration and jerk are the
// model's prediction (as in Lee et al.): â = (F·R e3) R e3/m − g e3 + d̂, ĵ = d/dt[(F·R e3) R e3]/m
// with d/dt(R e3) = R (Ω × e3); d̂ is taken as constant. While the F_z floor is active, Ḟ_z = F̈_z =
// 0 (the derivative of the clamped force). So, as far as the model predicts the vehicle, Ω_d is the
// derivative of the R_d that is commanded, which is what Lee's stability proof assumes (in closed
// loop with motor lag it matches the tick-to-tick rotation of R_d to about 1%). On the default
// helix this feed-forward lowers the steady-state error from 1.8 mm to 0.4 mm RMS. With
// desired_rate_feedforward = false, Ω_d = Ω̇_d = 0.
//
// Single rate: the whole law runs on every inner tick and ControlInput::outer_tick is ignored (the
// position law is cheap and the estimator already holds p̂, v̂ between its updates).
// At hover with a hover reference F/m = g e3 exactly, so U1 = m g, R_d = I, Ω_d = 0 and M = 0.
// Assumes |tilt| < 90° of the vehicle (the ZYX Euler input). Compute() allocates nothing.
// The pure pieces (R_d and its rates, e_R, the rigid-body torque) are in laws/attitude_geometry.h.

#include <memory>
#include <string_view>

#include "rotorlab/control/controller.h"
#include "rotorlab/control/laws/attitude_geometry.h"
#include "rotorlab/control/se3_params.h"

namespace rotorlab {

class GeometricSe3Controller final : public Controller {
 public:
  GeometricSe3Controller(const Se3Params& params, const ControllerContext& context);

  const Se3Params& params() const { return params_; }
  // Values of the last Compute().
  const Vec3& desired_force_per_mass() const { return force_; }  // F/m [m/s²]
  const laws::DesiredAttitude& desired_attitude() const { return desired_; }
  const Vec3& attitude_error() const { return e_R_; }
  const Vec3& rate_error() const { return e_W_; }

 private:
  Command DoCompute(const ControlInput& input) override;
  void DoReset() override;
  std::unique_ptr<Controller> DoClone() const override;
  std::string_view DoName() const override { return "se3"; }

  Se3Params params_;
  ControllerContext context_;
  // Diagnostics of the last call (restored by Reset(); the law itself keeps no state).
  Vec3 force_;
  laws::DesiredAttitude desired_;
  Vec3 e_R_, e_W_;
};

}  // namespace rotorlab
