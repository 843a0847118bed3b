#pragma once
// Figure-8, lemniscate of Gerono (architecture "lemniscate"; not in the paper). With theta = w t:
//   p = c + (a sin theta, (a/2) sin 2theta, h)                                  [m]
//   v = (a w cos theta,      a w cos 2theta,        0)
//   a = (-a w^2 sin theta,  -2 a w^2 sin 2theta,    0)
//   j = (-a w^3 cos theta,  -4 a w^3 cos 2theta,    0)
//   s = ( a w^4 sin theta,   8 a w^4 sin 2theta,    0)
// Relative to c the path satisfies x^4 = a^2 (x^2 - y^2); one figure-8 per 2 pi / w. It starts at
// the crossing point c + (0, 0, h). Yaw is 0. L_ref = a (spec §14 M4, extended).

#include <memory>
#include <string_view>

#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab/trajectory/trajectory_params.h"

namespace rotorlab {

class LemniscateTrajectory final : public Trajectory {
 public:
  // Throws std::invalid_argument if params.Validate() reports a problem.
  explicit LemniscateTrajectory(const LemniscateParams& params);

  const LemniscateParams& params() const { return params_; }

 private:
  Reference DoSample(double t) const override;
  std::string_view DoName() const override { return "lemniscate"; }
  double DoReferenceLength() const override { return params_.amplitude_m; }
  std::unique_ptr<Trajectory> DoClone() const override;

  LemniscateParams params_;
  double aw1_, aw2_, aw3_, aw4_;  // a w^n
};

}  // namespace rotorlab
