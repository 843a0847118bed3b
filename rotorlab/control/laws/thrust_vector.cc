#include "rotorlab/control/laws/thrust_vector.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace rotorlab::laws {

LimitedThrust LimitThrustVector(const Vec3& f, double max_tilt_rad, double f_min, double f_max) {
  LimitedThrust out;
  out.f = f;
  if (out.f.z() < f_min) {
    out.f.z() = f_min;
    out.vertical_at_min = true;
  } else if (out.f.z() > f_max) {
    out.f.z() = f_max;
    out.vertical_at_max = true;
  }
  const double horizontal = out.f.head<2>().norm();
  const double by_tilt = out.f.z() * std::tan(max_tilt_rad);
  const double by_magnitude =
      std::isinf(f_max) ? f_max : std::sqrt(std::max(0.0, f_max * f_max - out.f.z() * out.f.z()));
  const double max_horizontal = std::min(by_tilt, by_magnitude);
  if (horizontal > max_horizontal) out.f.head<2>() *= max_horizontal / horizontal;
  return out;
}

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
