#include "rotorlab/control/laws/thrust_vector.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace rotorlab::laws {

Vec3 AttitudeFromThrustDirection(const Vec3& f_W, double yaw) {
  // For ZYX angles the first column of R is (c_psi c_theta, s_psi c_theta, -s_theta), so x_b must
  // be orthogonal to y_c = (-s_psi, c_psi, 0) for the Euler yaw to equal `yaw` exactly.
  const Vec3 z_b = f_W.normalized();
  const Vec3 y_c(-std::sin(yaw), std::cos(yaw), 0.0);
  // z_b is never horizontal here (the callers' tilt caps keep it within 90 deg), so the norm is >
  // 0.
  const Vec3 x_b = y_c.cross(z_b).normalized();
  const Vec3 y_b = z_b.cross(x_b);
  const double phi = std::atan2(y_b.z(), z_b.z());
  const double theta = std::asin(std::clamp(-x_b.z(), -1.0, 1.0));
  const double psi = std::atan2(x_b.y(), x_b.x());
  return {phi, theta, psi};
}

}  // namespace rotorlab::laws
