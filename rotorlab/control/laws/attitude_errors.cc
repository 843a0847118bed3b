#include "rotorlab/control/laws/attitude_errors.h"

#include <cmath>

#include "rotorlab/core/rotation.h"

namespace rotorlab::laws {

Vec3 AttitudeInputGains(const QuadrotorParams& model) {
  const Vec3& J = model.inertia_kgm2;
  return {model.arm_length_m / J.x(), model.arm_length_m / J.y(), 1.0 / J.z()};
}

AttitudeChannelModel CalcAttitudeChannelModel(const QuadrotorParams& model) {
  AttitudeChannelModel m;
  m.b = AttitudeInputGains(model);
  m.coupling = CalcEulerCouplingCoefficients(model.inertia_kgm2);
  m.arm_length_m = model.arm_length_m;
  return m;
}

AttitudeTrig CalcAttitudeTrig(const Vec3& euler) {
  AttitudeTrig t;
  t.cf = std::cos(euler.x());
  t.sf = std::sin(euler.x());
  t.ct = std::cos(euler.y());
  t.tt = std::tan(euler.y());
  return t;
}

AttitudeChannelErrors CalcAttitudeChannelErrors(const Vec3& euler, const Vec3& w_B,
                                                const FilteredCommand& roll,
                                                const FilteredCommand& pitch, const Reference& ref,
                                                const Vec3& coupling) {
  return CalcAttitudeChannelErrors(euler, CalcAttitudeTrig(euler), w_B, roll, pitch, ref, coupling);
}

AttitudeChannelErrors CalcAttitudeChannelErrors(const Vec3& euler, const AttitudeTrig& trig,
                                                const Vec3& w_B, const FilteredCommand& roll,
                                                const FilteredCommand& pitch, const Reference& ref,
                                                const Vec3& coupling) {
  // EulerRateMatrix (core/rotation.h) from the shared trigonometry.
  const double cf = trig.cf, sf = trig.sf, ct = trig.ct, tt = trig.tt;
  Mat3 W;
  // clang-format off
  W << 1.0, sf * tt, cf * tt,
       0.0, cf, -sf,
       0.0, sf / ct, cf / ct;
  // clang-format on
  const Vec3 eta_dot = W * w_B;
  AttitudeChannelErrors out;
  out.f = CalcEulerCoupling(coupling, eta_dot);
  const Vec3 r(roll.x, pitch.x, ref.yaw);
  const Vec3 r_dot(roll.x_dot, pitch.x_dot, ref.yaw_rate);
  out.r_ddot = Vec3(roll.x_ddot, pitch.x_ddot, ref.yaw_acc);
  out.e = r - euler;
  out.e.z() = WrapAngle(out.e.z());
  out.e_dot = r_dot - eta_dot;
  return out;
}

void AttitudeInnerLoop::Reset() {
  roll_filter_.Reset();
  pitch_filter_.Reset();
  roll_cmd_ = pitch_cmd_ = FilteredCommand{};
}

}  // namespace rotorlab::laws
