#pragma once
// Parameters of CascadedPdController ("pd"), the simplest baseline.

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

// Cascaded PD on whatever state it is given (a legitimate, simple baseline):
//   outer: a_cmd = a_ref + Kp_pos (p_ref - p) + Kd_pos (v_ref - v)
//          -> U1 = m |a_cmd + g e3| and the tilt that points z_B along it (capped at max_tilt_rad)
//   inner: tau = J [ Kp_att (eta_des - eta) - Kd_att w ], yaw error wrapped, plus yaw feed-forward.
struct PdParams {
  Vec3 position_kp{2.56, 2.56, 4.0};      // 1/s^2   (omega_n 1.6 rad/s in x, y; 2 rad/s in z)
  Vec3 position_kd{3.2, 3.2, 4.0};        // 1/s     (critically damped)
  Vec3 attitude_kp{196.0, 196.0, 36.0};   // 1/s^2   (omega_n 14 rad/s roll/pitch, 6 rad/s yaw)
  Vec3 attitude_kd{25.2, 25.2, 12.0};     // 1/s     (zeta 0.9, 1.0)
  double max_tilt_rad = 0.5235987755982988;  // 30 deg
  static void Declare(ParamDeclaration<PdParams>& d);
  ValidationIssues Validate() const;
};

}  // namespace rotorlab
