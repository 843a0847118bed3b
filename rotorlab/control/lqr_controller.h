#pragma once
// LqrController ("lqr"): an LQR tracking controller on the linearised channels (spec §8, eq. 47
// sign-corrected: u = -R^-1 B^T P x), cascaded like CascadedPdController. The gains come from the
// CARE (SolveContinuousRiccati) once, at construction.
//
// Outer loop (outer rate), per position axis c, error x = (e, e_dot) = (p_ref - p, v_ref - v):
//   e_ddot = a_ref - u  =>  u_c = a_ref,c + K_pos,c x - d_hat_translational,c            [m/s^2]
//   K_pos,c from the 2x2 CARE with A2 = [[0, 1], [0, 0]], B2 = [0; 1],
//   Q = diag(position_q[c], position_qd[c]), R = position_r[c].
//   (phi_d, theta_d, w) = the tanh mapping of spec §6 (laws::MapTanh, measured yaw);
//   psi_d = yaw_ref.
// Inner loop (inner rate), with the design model of eqs. 18-20 (E9, E10):
//   X = (phi, phi_dot, theta, theta_dot, psi, psi_dot), Euler rates eta_dot = W(eta) w_B,
//   X_ref = (phi_d, 0, theta_d, 0, psi_d, yaw_rate_ref), yaw error wrapped to (-pi, pi],
//   U_att = -K_att (X - X_ref) + (alpha_ff - d_hat_rotational) / b,
//   alpha_ff = (0, 0, yaw_acc_ref), b = (l/J_phi, l/J_theta, 1/J_psi),
//   K_att from the 6x6 CARE (DesignAttitudeLqr);
//   U1 = m w / max(cos phi cos theta, c_min)  (laws::TiltCompensatedThrust, measured angles);
//   tau_B = (l U2, l U3, U4) + w_B x (J w_B).
// The w x (J w) term cancels the known coupling f_c of §7.1, so the channels are the double
// integrators the LQR was designed for. Assumes |tilt| < 90 deg. Compute() allocates nothing: all
// gains are fixed-size.

#include <Eigen/Core>

#include "rotorlab/control/controller.h"
#include "rotorlab/control/laws/lqr_design.h"
#include "rotorlab/control/laws/tanh_mapping.h"
#include "rotorlab/control/lqr_params.h"

namespace rotorlab {

using PositionGainMatrix = Eigen::Matrix<double, 3, 2>;  // row c = [k_e, k_e_dot] of axis c

class LqrController final : public Controller {
 public:
  // Solves the CAREs. Throws std::invalid_argument if the weights are invalid (call
  // params.Validate() first; valid parameters always give a solvable problem).
  LqrController(const LqrParams& params, const ControllerContext& context);

  const PositionGainMatrix& position_gain() const { return position_gain_; }
  const laws::AttitudeGainMatrix& attitude_gain() const { return attitude_gain_; }
  // (phi_d, theta_d, psi_d) [rad] in use by the inner loop.
  const Vec3& attitude_setpoint() const { return euler_des_; }

 private:
  Command DoCompute(const ControlInput& input) override;
  void DoReset() override;
  std::unique_ptr<Controller> DoClone() const override;
  std::string_view DoName() const override { return "lqr"; }

  LqrParams params_;
  ControllerContext context_;
  PositionGainMatrix position_gain_;
  laws::AttitudeGainMatrix attitude_gain_;
  laws::TiltMappingLimits limits_;
  Vec3 input_gain_;        // b = (l/J_phi, l/J_theta, 1/J_psi) of the controller's model
  double vertical_accel_;  // w from the last outer tick [m/s^2]
  Vec3 euler_des_;         // (phi_d, theta_d) from the last outer tick, psi_d [rad]
  bool has_setpoint_ = false;
};

}  // namespace rotorlab
