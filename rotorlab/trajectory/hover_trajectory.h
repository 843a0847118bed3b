#pragma once
// Hover / step (spec §4.4): constant position p = position_m (a step from the initial condition at
// the origin, spec §4 "Initial condition"); v = a = j = s = 0. Yaw is yaw_rad before
// yaw_step_time_s and yaw_rad + yaw_step_rad from then on (t >= yaw_step_time_s): an ideal step,
// so yaw_rate = yaw_acc = 0 everywhere (the impulse at the step is not represented).
// L_ref = |position_m|, the step size from the origin (spec §14 M4); 0 for a hover at the origin.

#include <memory>
#include <string_view>

#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab/trajectory/trajectory_params.h"

namespace rotorlab {

class HoverTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument if params.Validate() reports a problem.
  explicit HoverTrajectory(const HoverParams& params);

  const HoverParams& params() const { return params_; }

 private:
  Reference DoSample(double t) const override;
  std::string_view DoName() const override { return "hover"; }
  double DoReferenceLength() const override { return params_.position_m.norm(); }
  std::unique_ptr<Trajectory> DoClone() const override;

  HoverParams params_;
};

}  // namespace rotorlab
