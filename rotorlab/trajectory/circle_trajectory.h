#pragma once
// Circle (spec §4.2): the helix of helix_trajectory.h with climb rate 0 at altitude
// c_z + height_m. Same derivatives, same heading_follows_path option; L_ref = r (spec §14 M4).

#include <memory>
#include <string_view>

#include "rotorlab/trajectory/helix_trajectory.h"
#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab/trajectory/trajectory_params.h"

namespace rotorlab {

class CircleTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument if params.Validate() reports a problem.
  explicit CircleTrajectory(const CircleParams& params);

  const CircleParams& params() const { return params_; }

 private:
  Reference DoSample(double t) const override { return helix_.Sample(t); }
  std::string_view DoName() const override { return "circle"; }
  double DoReferenceLength() const override { return params_.radius_m; }
  std::unique_ptr<Trajectory> DoClone() const override;

  CircleParams params_;
  HelixTrajectory helix_;  // held by value: no extra indirection per sample
};

}  // namespace rotorlab
