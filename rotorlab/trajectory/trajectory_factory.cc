// MakeTrajectory (trajectory.h): one overload per TrajectoryParams alternative. There is no generic
// or default branch, so adding an alternative without a case here is a compile error.

#include <memory>
#include <variant>

#include "rotorlab/trajectory/circle_trajectory.h"
#include "rotorlab/trajectory/diamond_trajectory.h"
#include "rotorlab/trajectory/helix_trajectory.h"
#include "rotorlab/trajectory/hover_trajectory.h"
#include "rotorlab/trajectory/lemniscate_trajectory.h"
#include "rotorlab/trajectory/trajectory.h"

namespace rotorlab {
namespace {

struct Make {
  std::unique_ptr<Trajectory> operator()(const HelixParams& p) const {
    return std::make_unique<HelixTrajectory>(p);
  }
  std::unique_ptr<Trajectory> operator()(const CircleParams& p) const {
    return std::make_unique<CircleTrajectory>(p);
  }
  std::unique_ptr<Trajectory> operator()(const DiamondParams& p) const {
    return std::make_unique<DiamondTrajectory>(p);
  }
  std::unique_ptr<Trajectory> operator()(const HoverParams& p) const {
    return std::make_unique<HoverTrajectory>(p);
  }
  std::unique_ptr<Trajectory> operator()(const LemniscateParams& p) const {
    return std::make_unique<LemniscateTrajectory>(p);
  }
};

}  // namespace

std::unique_ptr<Trajectory> MakeTrajectory(const TrajectoryParams& params) {
  return std::visit(Make{}, params);
}

}  // namespace rotorlab
