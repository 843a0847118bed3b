#include "rotorlab/control/laws/tanh_mapping.h"

#include <algorithm>
#include <cmath>

namespace rotorlab::laws {
namespace {

struct HeadingFrame {
  double w;    // vertical specific force
  double a_f;  // forward
  double a_l;  // left
};

HeadingFrame ToHeadingFrame(const Vec3& u, double yaw, double gravity,
                            const TiltMappingLimits& limits) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {std::max(u.z() + gravity, limits.min_vertical_accel_g * gravity), u.x() * c + u.y() * s,
          -u.x() * s + u.y() * c};
}

}  // namespace

AttitudeSetpoint MapTanh(const Vec3& u, double yaw, double gravity,
                         const TiltMappingLimits& limits) {
  const HeadingFrame h = ToHeadingFrame(u, yaw, gravity, limits);
  const double t = limits.max_tilt_rad;
  return {t * std::tanh(-h.a_l / (t * h.w)), t * std::tanh(h.a_f / (t * h.w)), h.w};
}

double TiltCompensatedThrust(double mass, double vertical_accel, double phi_hat, double theta_hat,
                             double min_cos_tilt) {
  return TiltCompensatedThrustFromCos(mass, vertical_accel, std::cos(phi_hat), std::cos(theta_hat),
                                      min_cos_tilt);
}

double TiltCompensatedThrustFromCos(double mass, double vertical_accel, double cos_phi_hat,
                                    double cos_theta_hat, double min_cos_tilt) {
  return mass * vertical_accel / std::max(cos_phi_hat * cos_theta_hat, min_cos_tilt);
}

ThrustAndAttitude MapTanhWithThrust(const Vec3& u, double yaw, double phi_hat, double theta_hat,
                                    double mass, double gravity, const TiltMappingLimits& limits) {
  const AttitudeSetpoint sp = MapTanh(u, yaw, gravity, limits);
  return {TiltCompensatedThrust(mass, sp.vertical_accel, phi_hat, theta_hat, limits.min_cos_tilt),
          sp.phi_d, sp.theta_d};
}

ThrustAndAttitude MapExactInverse(const Vec3& u, double yaw, double mass, double gravity,
                                  const TiltMappingLimits& limits) {
  const HeadingFrame h = ToHeadingFrame(u, yaw, gravity, limits);
  // Saturating each heading-frame component to w tan(θ_max) bounds θ_d by θ_max, and φ_d by
  // atan(tan(θ_max) cos θ_d) ≤ θ_max.
  const double a_max = h.w * std::tan(limits.max_tilt_rad);
  const double a_f = a_max * std::tanh(h.a_f / a_max);
  const double a_l = a_max * std::tanh(h.a_l / a_max);
  ThrustAndAttitude out;
  out.theta_d = std::atan2(a_f, h.w);
  out.phi_d = std::atan(-a_l * std::cos(out.theta_d) / h.w);
  out.thrust_N = mass * std::sqrt(a_f * a_f + a_l * a_l + h.w * h.w);
  return out;
}

}  // namespace rotorlab::laws
