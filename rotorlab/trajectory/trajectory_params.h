#pragma once
// Parameter sets of the trajectories (spec §4). One struct per kind, each declaring its fields
// (params.h); the kinds that use them are registered in trajectory_registry.cc.

#include <string_view>

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

// Constant position (a step from the initial condition), with an optional yaw step.
struct HoverParams {
  Vec3 position_m{1.0, 0.0, 1.0};
  double yaw_rad = 0.0;       // yaw before the yaw step
  double yaw_step_rad = 0.0;  // added to yaw at yaw_step_time_s (0 = no step)
  double yaw_step_time_s = 1.0;
  static void Declare(ParamDeclaration<HoverParams>& d);
  ValidationIssues Validate() const;
};

// p = c + (r cos(w t + phase), r sin(w t + phase), z0 + v_z t); yaw 0 or heading-follows-path.
struct HelixParams {
  Vec3 center_m{0.0, 0.0, 0.0};  // x, y of the axis; z is added to z0
  double radius_m = 2.0;
  double angular_rate_radps = 2.0 * kPi / 25.0;
  double z0_m = 1.0;
  double climb_rate_mps = 0.1;
  double phase_rad = 0.0;
  bool heading_follows_path = false;  // yaw = w t + phase + pi/2
  static void Declare(ParamDeclaration<HelixParams>& d);
  ValidationIssues Validate() const;
};

// The helix with climb rate 0 and altitude height_m.
struct CircleParams {
  Vec3 center_m{0.0, 0.0, 0.0};
  double radius_m = 2.0;
  double angular_rate_radps = 2.0 * kPi / 25.0;
  double height_m = 1.0;
  double phase_rad = 0.0;
  bool heading_follows_path = false;
  static void Declare(ParamDeclaration<CircleParams>& d);
  ValidationIssues Validate() const;
};

// Vertices (R,0,h), (0,R,h), (-R,0,h), (0,-R,h), each edge a septic smooth-step of edge_time_s.
struct DiamondParams {
  double half_diagonal_m = 2.0;  // R
  double height_m = 1.0;         // h
  double edge_time_s = 5.0;      // T_e
  static void Declare(ParamDeclaration<DiamondParams>& d);
  ValidationIssues Validate() const;
};

// Figure-8 (lemniscate of Gerono): p = c + (a sin(w t), (a/2) sin(2 w t), h).
struct LemniscateParams {
  Vec3 center_m{0.0, 0.0, 0.0};
  double amplitude_m = 2.0;  // a
  double angular_rate_radps = 2.0 * kPi / 25.0;
  double height_m = 1.0;
  static void Declare(ParamDeclaration<LemniscateParams>& d);
  ValidationIssues Validate() const;
};

}  // namespace rotorlab
