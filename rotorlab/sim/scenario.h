#pragma once
// A complete, typed description of one run: airframe, plant options, loop rates, initial condition,
// trajectory, disturbances, controller and seed. The config layer fills it from YAML
// (docs/scenario-format.md); Simulate() consumes it.

#include <cstdint>
#include <string>
#include <vector>

#include "rotorlab/control/controller_params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"
#include "rotorlab/disturbance/disturbance_params.h"
#include "rotorlab/dynamics/plant.h"
#include "rotorlab/dynamics/quadrotor_params.h"
#include "rotorlab/trajectory/trajectory_params.h"

namespace rotorlab {

// Loop rates (spec §5). Every rate must divide physics_hz exactly; the outer rate must divide the
// inner rate, and the GPS rate the outer rate, so that the order of operations is well defined.
struct RateParams {
  double physics_hz = 1000.0;
  double inner_hz = 500.0;
  double outer_hz = 100.0;
  double gps_hz = 10.0;
  double log_hz = 1000.0;
  ValidationIssues Validate() const;

  // Ticks of the physics step per task (valid only after Validate() passed).
  int inner_every() const;
  int outer_every() const;
  int gps_every() const;
  int log_every() const;
};

struct InitialConditionParams {
  bool start_on_path = false;            // p(0) = p_d(0), v(0) = v_d(0), yaw(0) = yaw_d(0)
  Vec3 position_m = Vec3::Zero();        // used when start_on_path is false
  Vec3 velocity_mps = Vec3::Zero();
  Vec3 euler_rad = Vec3::Zero();
  ValidationIssues Validate() const;
};

struct ScenarioParams {
  std::string name = "default";
  std::string description;
  std::uint64_t seed = 1;
  double horizon_s = 100.0;
  QuadrotorParams airframe = PaperAirframe();
  PlantOptions plant;
  RateParams rates;
  InitialConditionParams initial;
  TrajectoryParams trajectory = HelixParams{};
  std::vector<DisturbanceParams> disturbances;
  ControllerParams controller = PdParams{};

  // Every problem in every section, with keys prefixed by section ("airframe.mass_kg",
  // "trajectory.radius_m", "disturbances[1].start_s", "controller.position_kp[0]").
  ValidationIssues Validate() const;
};

}  // namespace rotorlab
