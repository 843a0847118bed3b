#pragma once
// The inner-loop channel errors shared by the cascades that follow the paper's §5–§7 structure
// (the sliding-mode family and the super-twisting baseline): filtered roll/pitch commands and the
// trajectory's yaw as references, Euler rates from body rates (eta' = W(eta) w), the known coupling
// f_c = (a1 theta' psi', a2 phi' psi', a3 phi' theta') of the design model (spec §2.4, §7.1), and
// e = r - y with the yaw error wrapped to (-pi, pi].

#include "rotorlab/control/laws/command_filter.h"
#include "rotorlab/core/types.h"

namespace rotorlab::laws {

struct AttitudeChannelErrors {
  Vec3 e = Vec3::Zero();       // (phi, theta, psi) reference - measured [rad]
  Vec3 e_dot = Vec3::Zero();   // [rad/s]
  Vec3 r_ddot = Vec3::Zero();  // reference accelerations [rad/s^2]
  Vec3 f = Vec3::Zero();       // known coupling f_c [rad/s^2]
};

// cos and sin of the measured roll, cos and tan of the measured pitch: what W(eta) needs, shared
// with the tilt-compensated thrust of the same tick (trigonometry is most of an inner tick's cost).
// (Field order as in core/rotation.h's EulerTrig, for the same reason.)
struct AttitudeTrig {
  double cf, ct;  // cos of phi, theta
  double sf, tt;  // sin of phi, tan of theta
};
AttitudeTrig CalcAttitudeTrig(const Vec3& euler);

// coupling = (a1, a2, a3) = ((J_theta - J_psi)/J_phi, (J_psi - J_phi)/J_theta, (J_phi -
// J_theta)/J_psi).
AttitudeChannelErrors CalcAttitudeChannelErrors(const Vec3& euler, const Vec3& w_B,
                                                const FilteredCommand& roll,
                                                const FilteredCommand& pitch, const Reference& ref,
                                                const Vec3& coupling);
// The same with trig = CalcAttitudeTrig(euler).
AttitudeChannelErrors CalcAttitudeChannelErrors(const Vec3& euler, const AttitudeTrig& trig,
                                                const Vec3& w_B, const FilteredCommand& roll,
                                                const FilteredCommand& pitch, const Reference& ref,
                                                const Vec3& coupling);

}  // namespace rotorlab::laws
