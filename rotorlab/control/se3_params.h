#pragma once
// Parameters of GeometricSe3Controller ("se3"), Lee, Leok & McClamroch (2010) geometric tracking on
// SE(3) (equations in se3_controller.h). The gains are Lee's k_x, k_v per unit mass and k_R, k_Ω
// per unit inertia (diagonal, per axis), so that k_x = m · position_gain and
// k_R,i = J_i · attitude_gain_i; they carry over between airframes. The defaults give the same
// linearised poles as the cascaded PD baseline (position ω_n 1.6 rad/s in x, y and 2 rad/s in z,
// critically damped; attitude ω_n 14 rad/s with ζ 0.9 in roll/pitch, 6 rad/s with ζ 1 in yaw).

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

struct Se3Params {
  Vec3 position_gain{2.56, 2.56, 4.0};     // k_x/m [1/s²]
  Vec3 velocity_gain{3.2, 3.2, 4.0};       // k_v/m [1/s]
  Vec3 attitude_gain{196.0, 196.0, 36.0};  // k_R/J [1/s²]
  Vec3 rate_gain{25.2, 25.2, 12.0};        // k_Ω/J [1/s]
  // Floor of the vertical component of the desired force, as a fraction of m g: keeps b_3d in the
  // upper half-space (Lee's controller has no other limit; a larger tilt is not capped).
  double min_vertical_accel_g = 0.3;
  // Ω_d, Ω̇_d from the analytic derivatives of R_d; false: Ω_d = Ω̇_d = 0.
  bool desired_rate_feedforward = true;

  // Every invalid field, keyed by field name ("attitude_gain[1]").
  static void Declare(ParamDeclaration<Se3Params>& d);
  ValidationIssues Validate() const;
};

}  // namespace rotorlab
