#pragma once
// Internal to the config module: the one table of trajectory and disturbance type names, each with
// the params it starts from. Several names may share a params struct with different defaults
// (paper_random / paper_random_strong / paper_random_yaw); the first name of a struct is the one
// DumpScenarioYaml writes, which is exact because the dump lists every field.

#include <string>
#include <string_view>
#include <vector>

#include "rotorlab/disturbance/disturbance_params.h"
#include "rotorlab/trajectory/trajectory_params.h"

namespace rotorlab::config_internal {

struct TrajectoryKind {
  std::string_view name;
  std::string_view description;
  TrajectoryParams (*make)();
  bool alias = false;  // accepted, not listed
};

struct DisturbanceKind {
  std::string_view name;
  std::string_view description;
  DisturbanceParams (*make)();
};

const std::vector<TrajectoryKind>& TrajectoryKindTable();
const std::vector<DisturbanceKind>& DisturbanceKindTable();

// nullptr when the name is unknown.
const TrajectoryKind* FindTrajectoryKind(std::string_view name);
const DisturbanceKind* FindDisturbanceKind(std::string_view name);

// The canonical name of the params' kind.
std::string_view TrajectoryTypeName(const TrajectoryParams& params);
std::string_view DisturbanceTypeName(const DisturbanceParams& params);

// "a, b, c" of the listed names, for error messages.
std::string TrajectoryTypeList();
std::string DisturbanceTypeList();

}  // namespace rotorlab::config_internal
