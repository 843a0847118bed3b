#pragma once
// Reference trajectories (spec §4). Each one is analytic: Sample(t) returns position and its
// derivatives up to snap, plus yaw and its first two derivatives. Adding a trajectory means a
// class deriving from Trajectory, a params struct with its declaration, and one RegisterTrajectory
// call (trajectory_registry.h; docs/extending-trajectory.md) — in a plugin or in the tree.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/core/types.h"
#include "rotorlab/dynamics/quadrotor_params.h"
#include "rotorlab/trajectory/trajectory_params.h"
#include "rotorlab/trajectory/trajectory_registry.h"

namespace rotorlab {

class Trajectory {
 public:
  virtual ~Trajectory() = default;

  // Valid for every t >= 0 (trajectories hold or repeat past their natural end).
  Reference Sample(double t) const { return DoSample(t); }
  std::string_view name() const { return DoName(); }
  // Characteristic size L_ref used for steady-state error in % (spec §14 M4): radius, half-diagonal
  // or step size [m].
  double reference_length_m() const { return DoReferenceLength(); }
  std::unique_ptr<Trajectory> Clone() const { return DoClone(); }

 private:
  virtual Reference DoSample(double t) const = 0;
  virtual std::string_view DoName() const = 0;
  virtual double DoReferenceLength() const = 0;
  virtual std::unique_ptr<Trajectory> DoClone() const = 0;
};

// The trajectory of a scenario's trajectory entry, built by its kind's factory.
std::unique_ptr<Trajectory> MakeTrajectory(const TrajectoryConfig& config);

// Feasibility against the airframe (sampled every `dt_s` over [0, horizon_s]): the thrust needed
// for perfect tracking, m*|a + g e3|, against 4*F_max (with a 10% control margin), and the tilt it
// needs against max_tilt_rad.
struct FeasibilityReport {
  double max_required_thrust_N = 0.0;
  double max_available_thrust_N = 0.0;
  double max_required_tilt_rad = 0.0;
  double max_allowed_tilt_rad = 0.0;
  double max_speed_mps = 0.0;
  std::vector<std::string> warnings;  // empty when feasible
  bool feasible() const { return warnings.empty(); }
};
FeasibilityReport CheckFeasibility(const Trajectory& trajectory, const QuadrotorParams& airframe,
                                   double horizon_s, double max_tilt_rad = 0.5235987755982988,
                                   double dt_s = 0.01);

}  // namespace rotorlab
