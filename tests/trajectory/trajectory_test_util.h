#pragma once
// Shared by the trajectory tests: a fast parameter set per kind (non-default values everywhere, so
// a wrong power of w or T_e shows up) and the default one.

#include <ostream>
#include <string>
#include <vector>

#include "rotorlab/trajectory/trajectory_params.h"
#include "rotorlab/trajectory/trajectory_registry.h"

namespace rotorlab::testing {

struct NamedParams {
  std::string label;
  TrajectoryConfig params;
};
// gtest prints a parameterised case by this (instead of the raw bytes).
inline void PrintTo(const NamedParams& p, std::ostream* os) {
  *os << p.label;
}

inline HelixParams FastHelix() {
  HelixParams p;
  p.center_m = Vec3(0.3, -1.2, 0.5);
  p.radius_m = 1.5;
  p.angular_rate_radps = 2.0;
  p.z0_m = -0.4;
  p.climb_rate_mps = -0.35;
  p.phase_rad = 0.7;
  p.heading_follows_path = true;
  return p;
}

inline CircleParams FastCircle() {
  CircleParams p;
  p.center_m = Vec3(1.0, 2.0, 3.0);
  p.radius_m = 0.8;
  p.angular_rate_radps = 3.1;
  p.height_m = 2.0;
  p.phase_rad = -1.1;
  p.heading_follows_path = true;
  return p;
}

inline DiamondParams FastDiamond() {
  DiamondParams p;
  p.half_diagonal_m = 1.7;
  p.height_m = 0.6;
  p.edge_time_s = 1.3;
  return p;
}

inline HoverParams HoverWithYawStep() {
  HoverParams p;
  p.position_m = Vec3(-0.5, 2.0, 1.5);
  p.yaw_rad = 0.2;
  p.yaw_step_rad = 0.5;
  p.yaw_step_time_s = 1.0;
  return p;
}

inline LemniscateParams FastLemniscate() {
  LemniscateParams p;
  p.center_m = Vec3(0.5, -0.5, 0.2);
  p.amplitude_m = 1.3;
  p.angular_rate_radps = 1.7;
  p.height_m = 1.5;
  return p;
}

// One default and one non-default set of every kind.
inline std::vector<NamedParams> AllKinds() {
  return {
      {"helix_default", HelixParams{}},           {"helix_fast", FastHelix()},
      {"circle_default", CircleParams{}},         {"circle_fast", FastCircle()},
      {"diamond_default", DiamondParams{}},       {"diamond_fast", FastDiamond()},
      {"hover_default", HoverParams{}},           {"hover_yaw_step", HoverWithYawStep()},
      {"lemniscate_default", LemniscateParams{}}, {"lemniscate_fast", FastLemniscate()},
  };
}

}  // namespace rotorlab::testing
