#include "rotorlab/control/laws/attitude_geometry.h"

#include <algorithm>
#include <cmath>

namespace rotorlab::laws {
namespace {

Eigen::Quaterniond Canonical(const Eigen::Quaterniond& q) {
  return q.w() < 0.0 ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
}

// u = a/|a| and its first two time derivatives, from those of a.
struct UnitVector {
  Vec3 u, u_dot, u_ddot;
};
UnitVector Normalise(const Vec3& a, const Vec3& a_dot, const Vec3& a_ddot) {
  const double n = a.norm();
  UnitVector out;
  out.u = a / n;
  const double n_dot = out.u.dot(a_dot);
  out.u_dot = (a_dot - out.u * n_dot) / n;
  const double n_ddot = out.u_dot.dot(a_dot) + out.u.dot(a_ddot);
  out.u_ddot = (a_ddot - out.u * n_ddot - 2.0 * n_dot * out.u_dot) / n;
  return out;
}

// (S − Sᵀ)^∨ / 2: the vee of the skew part.
Vec3 VeeOfSkewPart(const Mat3& S) {
  return 0.5 * Vec3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

}  // namespace

Vec3 AttitudeRateSetpoint(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_d,
                          const Vec3& gain, double yaw_weight) {
  const Vec3 z_W = q * Vec3::UnitZ();
  const Vec3 z_d_W = q_d * Vec3::UnitZ();
  // The attitude that has the desired thrust axis and is reached from q by a pure tilt.
  const Eigen::Quaterniond q_red = Eigen::Quaterniond::FromTwoVectors(z_W, z_d_W) * q;
  // What is left from there to q_d is a rotation about the (common) thrust axis: the yaw part.
  const Eigen::Quaterniond q_mix = Canonical(q_red.conjugate() * q_d);
  const double w = std::clamp(q_mix.w(), -1.0, 1.0);
  const double z = std::clamp(q_mix.z(), -1.0, 1.0);
  const Eigen::Quaterniond q_yaw(std::cos(yaw_weight * std::acos(w)), 0.0, 0.0,
                                 std::sin(yaw_weight * std::asin(z)));
  const Eigen::Quaterniond q_e = Canonical(q.conjugate() * (q_red * q_yaw));
  Vec3 k = gain;
  if (yaw_weight > 1e-4) k.z() /= yaw_weight;
  return k.cwiseProduct(2.0 * q_e.vec());
}

DesiredAttitude DesiredAttitudeFromForce(const Vec3& F, const Vec3& F_dot, const Vec3& F_ddot,
                                         double yaw, double yaw_rate, double yaw_acc) {
  const UnitVector b3 = Normalise(F, F_dot, F_ddot);
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Vec3 y_c(-s, c, 0.0);
  const Vec3 y_c_dot = Vec3(-c, -s, 0.0) * yaw_rate;
  const Vec3 y_c_ddot = Vec3(s, -c, 0.0) * (yaw_rate * yaw_rate) + Vec3(-c, -s, 0.0) * yaw_acc;
  const Vec3 n = y_c.cross(b3.u);
  const Vec3 n_dot = y_c_dot.cross(b3.u) + y_c.cross(b3.u_dot);
  const Vec3 n_ddot = y_c_ddot.cross(b3.u) + 2.0 * y_c_dot.cross(b3.u_dot) + y_c.cross(b3.u_ddot);
  const UnitVector b1 = Normalise(n, n_dot, n_ddot);
  const Vec3 b2 = b3.u.cross(b1.u);
  const Vec3 b2_dot = b3.u_dot.cross(b1.u) + b3.u.cross(b1.u_dot);
  const Vec3 b2_ddot =
      b3.u_ddot.cross(b1.u) + 2.0 * b3.u_dot.cross(b1.u_dot) + b3.u.cross(b1.u_ddot);

  DesiredAttitude out;
  out.R_d << b1.u, b2, b3.u;
  Mat3 R_dot, R_ddot;
  R_dot << b1.u_dot, b2_dot, b3.u_dot;
  R_ddot << b1.u_ddot, b2_ddot, b3.u_ddot;
  out.w_d = VeeOfSkewPart(out.R_d.transpose() * R_dot);
  // d/dt(R_dᵀ Ṙ_d) = Ṙ_dᵀ Ṙ_d + R_dᵀ R̈_d, and the first term is symmetric.
  out.w_dot_d = VeeOfSkewPart(out.R_d.transpose() * R_ddot);
  return out;
}

Vec3 AttitudeError(const Mat3& R, const Mat3& R_d) {
  return VeeOfSkewPart(R_d.transpose() * R);
}

}  // namespace rotorlab::laws
