#include "rotorlab/trajectory/hover_trajectory.h"

#include "rotorlab/trajectory/require_valid.h"

namespace rotorlab {

HoverTrajectory::HoverTrajectory(const HoverParams& params) : params_(params) {
  RequireValid("hover", params_.Validate());
}

Reference HoverTrajectory::DoSample(double t) const {
  Reference ref;
  ref.p_W = params_.position_m;
  ref.yaw = params_.yaw_rad + (t >= params_.yaw_step_time_s ? params_.yaw_step_rad : 0.0);
  return ref;
}

std::unique_ptr<Trajectory> HoverTrajectory::DoClone() const {
  return std::make_unique<HoverTrajectory>(*this);
}

}  // namespace rotorlab
