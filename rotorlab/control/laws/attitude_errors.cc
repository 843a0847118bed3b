#include "rotorlab/control/laws/attitude_errors.h"

#include "rotorlab/core/rotation.h"

namespace rotorlab::laws {

AttitudeChannelErrors CalcAttitudeChannelErrors(const Vec3& euler, const Vec3& w_B,
                                                const FilteredCommand& roll,
                                                const FilteredCommand& pitch,
                                                const Reference& ref, const Vec3& coupling) {
  const Vec3 eta_dot = EulerRateMatrix(euler) * w_B;
  AttitudeChannelErrors out;
  out.f = Vec3(coupling.x() * eta_dot.y() * eta_dot.z(), coupling.y() * eta_dot.x() * eta_dot.z(),
               coupling.z() * eta_dot.x() * eta_dot.y());
  const Vec3 r(roll.x, pitch.x, ref.yaw);
  const Vec3 r_dot(roll.x_dot, pitch.x_dot, ref.yaw_rate);
  out.r_ddot = Vec3(roll.x_ddot, pitch.x_ddot, ref.yaw_acc);
  out.e = r - euler;
  out.e.z() = WrapAngle(out.e.z());
  out.e_dot = r_dot - eta_dot;
  return out;
}

}  // namespace rotorlab::laws
