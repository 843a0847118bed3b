#include "rotorlab/trajectory/helix_trajectory.h"

#include <cmath>

#include "rotorlab/trajectory/require_valid.h"

namespace rotorlab {

HelixTrajectory::HelixTrajectory(const HelixParams& params) : params_(params) {
  RequireValid("helix", params_.Validate());
  const double r = params_.radius_m;
  const double w = params_.angular_rate_radps;
  rw1_ = r * w;
  rw2_ = rw1_ * w;
  rw3_ = rw2_ * w;
  rw4_ = rw3_ * w;
}

Reference HelixTrajectory::DoSample(double t) const {
  const double theta = params_.angular_rate_radps * t + params_.phase_rad;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  const Vec3& center = params_.center_m;
  Reference ref;
  ref.p_W = Vec3(center.x() + params_.radius_m * c, center.y() + params_.radius_m * s,
                 center.z() + params_.z0_m + params_.climb_rate_mps * t);
  ref.v_W = Vec3(-rw1_ * s, rw1_ * c, params_.climb_rate_mps);
  ref.a_W = Vec3(-rw2_ * c, -rw2_ * s, 0.0);
  ref.j_W = Vec3(rw3_ * s, -rw3_ * c, 0.0);
  ref.s_W = Vec3(rw4_ * c, rw4_ * s, 0.0);
  if (params_.heading_follows_path) {
    ref.yaw = theta + 0.5 * kPi;
    ref.yaw_rate = params_.angular_rate_radps;
  }
  return ref;
}

std::unique_ptr<Trajectory> HelixTrajectory::DoClone() const {
  return std::make_unique<HelixTrajectory>(*this);
}

}  // namespace rotorlab
