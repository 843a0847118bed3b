#pragma once
// Rotor mixer for the "+" layout (spec §0, §2.2, paper eq. 15).
//
//   U1 = sum F_i, U2 = F4 - F2, U3 = F3 - F1, U4 = -Q1 + Q2 - Q3 + Q4,
//   F_i = eta_i K_t Omega_i^2, Q_i = eta_i K_d Omega_i^2.
// A Command carries (U1, tau_B) with tau_B = (l U2, l U3, U4). Mix() inverts the healthy (eta = 1)
// map, clips each rotor's thrust to [F_min, F_max] independently, and reports the achieved command.

#include "rotorlab/core/types.h"
#include "rotorlab/dynamics/quadrotor_params.h"

namespace rotorlab {

struct MixerOutput {
  Vec4 rotor_speed_cmd = Vec4::Zero();   // Omega_cmd,i [rad/s] after clipping
  Vec4 rotor_thrust_N = Vec4::Zero();    // K_t Omega_cmd,i^2 after clipping
  Command achieved;                      // M * w_clipped, the command the rotors can deliver
  bool saturated = false;                // at least one rotor was clipped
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
};

}  // namespace rotorlab
