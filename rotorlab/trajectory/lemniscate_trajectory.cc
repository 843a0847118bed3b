#include "rotorlab/trajectory/lemniscate_trajectory.h"

#include <cmath>

#include "rotorlab/trajectory/require_valid.h"

namespace rotorlab {

LemniscateTrajectory::LemniscateTrajectory(const LemniscateParams& params) : params_(params) {
  RequireValid("lemniscate", params_.Validate());
  const double w = params_.angular_rate_radps;
  aw1_ = params_.amplitude_m * w;
  aw2_ = aw1_ * w;
  aw3_ = aw2_ * w;
  aw4_ = aw3_ * w;
}

Reference LemniscateTrajectory::DoSample(double t) const {
  const double theta = params_.angular_rate_radps * t;
  const double s1 = std::sin(theta);
  const double c1 = std::cos(theta);
  // Double-angle identities: no second sin/cos call.
  const double s2 = 2.0 * s1 * c1;
  const double c2 = c1 * c1 - s1 * s1;
  const double a = params_.amplitude_m;
  const Vec3& center = params_.center_m;
  Reference ref;
  ref.p_W = Vec3(center.x() + a * s1, center.y() + 0.5 * a * s2, center.z() + params_.height_m);
  ref.v_W = Vec3(aw1_ * c1, aw1_ * c2, 0.0);
  ref.a_W = Vec3(-aw2_ * s1, -2.0 * aw2_ * s2, 0.0);
  ref.j_W = Vec3(-aw3_ * c1, -4.0 * aw3_ * c2, 0.0);
  ref.s_W = Vec3(aw4_ * s1, 8.0 * aw4_ * s2, 0.0);
  return ref;
}

std::unique_ptr<Trajectory> LemniscateTrajectory::DoClone() const {
  return std::make_unique<LemniscateTrajectory>(*this);
}

}  // namespace rotorlab
