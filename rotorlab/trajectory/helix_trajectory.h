#pragma once
// Helix (spec §4.1), the default reference. With theta = w t + phase and c = center_m:
//   p = (c_x + r cos theta, c_y + r sin theta, c_z + z0 + v_z t)              [m]
//   v = (-r w sin, r w cos, v_z)        a = (-r w^2 cos, -r w^2 sin, 0)
//   j = ( r w^3 sin, -r w^3 cos, 0)     s = ( r w^4 cos,  r w^4 sin, 0)
// Horizontal speed r w, centripetal acceleration r w^2 (0.503 m/s and 0.126 m/s^2 by default).
// Yaw is 0, or with heading_follows_path yaw = theta + pi/2 (tangent to the path), yaw_rate = w,
// yaw_acc = 0. That yaw is not wrapped: it grows continuously, so its derivatives hold; whoever
// forms a yaw error wraps it. L_ref = r (spec §14 M4).

#include <memory>
#include <string_view>

#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab/trajectory/trajectory_params.h"

namespace rotorlab {

class HelixTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument if params.Validate() reports a problem.
  explicit HelixTrajectory(const HelixParams& params);

  const HelixParams& params() const { return params_; }

 private:
  Reference DoSample(double t) const override;
  std::string_view DoName() const override { return "helix"; }
  double DoReferenceLength() const override { return params_.radius_m; }
  std::unique_ptr<Trajectory> DoClone() const override;

  HelixParams params_;
  // r w^n for n = 1..4, so Sample() costs one sin/cos pair.
  double rw1_, rw2_, rw3_, rw4_;
};

}  // namespace rotorlab
