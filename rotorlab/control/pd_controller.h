#pragma once
// CascadedPdController: a simple cascaded PD flight controller, the baseline that closes the loop
// before (and beside) the paper's sliding-mode controllers.
//
// Outer loop (outer rate), with e = reference - actual:
//   a_cmd = a_ref + Kp_pos e_p + Kd_pos e_v - d_hat_translational            [m/s^2]
//   f = a_cmd + g e3 with f_z >= 0.3 g and the horizontal part capped so that the tilt stays
//       below max_tilt_rad (laws::LimitThrustVector with f_max = inf)
//   R_des = [x_b y_b z_b], z_b = f/|f|, heading yaw_ref -> (phi_d, theta_d, psi_d)
//       (laws::AttitudeFromThrustDirection)
// Inner loop (inner rate):
//   U1 = m f . (R e3)   (thrust projected on the current thrust axis, never negative)
//   tau = J [ Kp_att (eta_d - eta) + Kd_att (w_d - w) - d_hat_rotational ] + w x (J w)
//       (laws::TorqueForAngularAcceleration),  w_d = (0, 0, yaw_rate_ref)
// Inputs: the StateEstimate (truth or estimate), the Reference. Output: Command (U1 [N],
// tau_B [N m]). Assumes |tilt| < 90 deg; it makes no claim of optimality, only of being a
// correct, tunable baseline.

#include "rotorlab/control/controller.h"
#include "rotorlab/control/pd_params.h"

namespace rotorlab {

class CascadedPdController final : public Controller {
 public:
  CascadedPdController(const PdParams& params, const ControllerContext& context);

  const Vec3& attitude_setpoint() const { return euler_des_; }

 private:
  Command DoCompute(const ControlInput& input) override;
  void DoReset() override;
  std::unique_ptr<Controller> DoClone() const override;
  std::string_view DoName() const override { return "pd"; }

  PdParams params_;
  ControllerContext context_;
  Vec3 force_per_mass_W_;  // f = a_cmd + g e3 from the last outer tick [m/s^2]
  Vec3 euler_des_;         // attitude setpoint from the last outer tick [rad]
  bool has_setpoint_ = false;
};

}  // namespace rotorlab
