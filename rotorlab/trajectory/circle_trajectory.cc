#include "rotorlab/trajectory/circle_trajectory.h"

#include "rotorlab/trajectory/require_valid.h"

namespace rotorlab {
namespace {

// Validates first, so a bad circle is reported with the circle's own keys (height_m, not z0_m).
HelixParams ToHelix(const CircleParams& circle) {
  RequireValid("circle", circle.Validate());
  HelixParams helix;
  helix.center_m = circle.center_m;
  helix.radius_m = circle.radius_m;
  helix.angular_rate_radps = circle.angular_rate_radps;
  helix.z0_m = circle.height_m;
  helix.climb_rate_mps = 0.0;
  helix.phase_rad = circle.phase_rad;
  helix.heading_follows_path = circle.heading_follows_path;
  return helix;
}

}  // namespace

CircleTrajectory::CircleTrajectory(const CircleParams& params)
    : params_(params), helix_(ToHelix(params)) {}

std::unique_ptr<Trajectory> CircleTrajectory::DoClone() const {
  return std::make_unique<CircleTrajectory>(*this);
}

}  // namespace rotorlab
