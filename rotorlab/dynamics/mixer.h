#pragma once
// Rotor mixer (spec §0, §2.2, paper eq. 15), for any rotor layout (docs/conventions.md).
//
// A Command carries (U1, tau_B). The rotors give, with F_i = eta_i K_t Omega_i^2 and
// Q_i = eta_i K_d Omega_i^2, the allocation (U1, tau_B) = A F of QuadrotorParams::AllocationMatrix:
//   U1 = sum F_i,  tau_x = sum y_i F_i,  tau_y = -sum x_i F_i,  tau_z = sum s_i Q_i.
// For the paper's "+" layout that is U1 = sum F_i, tau = (l U2, l U3, U4) with U2 = F4 - F2,
// U3 = F3 - F1, U4 = -Q1 + Q2 - Q3 + Q4, whose closed-form inverse (spec §2.2) the mixer keeps.
// Mix() inverts the healthy (eta = 1) map, clips each rotor's thrust to [F_min, F_max]
// independently, and reports the achieved command.

#include "rotorlab/core/types.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {

struct MixerOutput {
  Vec4 rotor_speed_cmd = Vec4::Zero();  // Omega_cmd,i [rad/s] after clipping
  Vec4 rotor_thrust_N = Vec4::Zero();   // K_t Omega_cmd,i^2 after clipping
  Command achieved;                     // M * w_clipped, the command the rotors can deliver
  bool saturated = false;               // at least one rotor was clipped
};

class Mixer {
 public:
  explicit Mixer(const QuadrotorParams& params);

  // Command -> rotor speeds (healthy rotors assumed: the controller does not know eta).
  MixerOutput Mix(const Command& command) const;

  // Rotor speeds -> the command they produce, with effectiveness eta (1 = healthy).
  Command Forward(const Vec4& rotor_speed, const Vec4& effectiveness = Vec4::Ones()) const;

  // Squared speeds w_i for a command, before clipping (may be negative). Used by tests.
  Vec4 SquaredSpeeds(const Command& command) const;

 private:
  double kt_, kd_, arm_;
  double w_min_, w_max_;
  bool paper_geometry_;      // the closed forms of spec §2.2
  Mat43 r_B_;                // rotor positions (general geometry)
  Vec4 directions_;          // s_i
  Eigen::Matrix4d inverse_;  // A^-1: (U1, tau_B) -> rotor thrusts (general geometry)
};

}  // namespace rotorlab
