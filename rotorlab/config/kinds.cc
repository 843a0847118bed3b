#include "rotorlab/config/kinds.h"

#include "rotorlab/config/registry.h"

namespace rotorlab {
namespace config_internal {

const std::vector<TrajectoryKind>& TrajectoryKindTable() {
  static const std::vector<TrajectoryKind> kTable = {
      {"helix",
       "p = c + (r cos(w t + phase), r sin(w t + phase), z0 + v_z t) (docs/model.md §4.1, default)",
       []() -> TrajectoryParams { return HelixParams{}; }},
      {"circle", "the helix with v_z = 0 at height h (docs/model.md §4.2)",
       []() -> TrajectoryParams { return CircleParams{}; }},
      {"diamond",
       "four vertices joined by septic smooth-steps, stopping at each (docs/model.md §4.3)",
       []() -> TrajectoryParams { return DiamondParams{}; }},
      {"hover",
       "constant position (a step from the initial condition), optional yaw step (docs/model.md "
       "§4.4)",
       []() -> TrajectoryParams { return HoverParams{}; }},
      {"step", "alias of hover", []() -> TrajectoryParams { return HoverParams{}; }, true},
      {"lemniscate", "figure-8 of Gerono: c + (a sin(w t), (a/2) sin(2 w t), h)",
       []() -> TrajectoryParams { return LemniscateParams{}; }},
  };
  return kTable;
}

const std::vector<DisturbanceKind>& DisturbanceKindTable() {
  static const std::vector<DisturbanceKind> kTable = {
      {"paper_random", "D1: mean + held, low-passed Gaussian acceleration on x, y, z from start_s",
       []() -> DisturbanceParams { return PaperRandomParams{}; }},
      {"paper_random_strong", "D1-strong: paper_random with mu = (1.5, -1.5, -2), sigma = 1",
       []() -> DisturbanceParams { return PaperRandomStrong(); }},
      {"paper_random_yaw", "D1-yaw: paper_random plus a yaw torque, mu_psi = 0.2 rad/s^2",
       []() -> DisturbanceParams { return PaperRandomYaw(); }},
      {"wind", "D2: drag force from mean wind, a 1-cosine gust and optional Dryden turbulence",
       []() -> DisturbanceParams { return WindParams{}; }},
      {"step_force", "deterministic world force / body torque step over [start_s, end_s)",
       []() -> DisturbanceParams { return StepForceParams{}; }},
      {"payload", "D3: added mass from start_s, optional release",
       []() -> DisturbanceParams { return PayloadParams{}; }},
      {"rotor_loss", "D4: effectiveness eta of one rotor (1..4) from start_s",
       []() -> DisturbanceParams { return RotorLossParams{}; }},
      {"parameter_mismatch", "D5: the controller's model = nominal x (1 + delta)",
       []() -> DisturbanceParams { return ParameterMismatchParams{}; }},
      {"gps_outage", "D6: no GPS fixes during [start_s, start_s + duration_s)",
       []() -> DisturbanceParams { return GpsOutageParams{}; }},
      {"accel_bias_step", "D6: accelerometer bias step (body frame) from start_s",
       []() -> DisturbanceParams { return AccelBiasStepParams{}; }},
  };
  return kTable;
}

const TrajectoryKind* FindTrajectoryKind(std::string_view name) {
  for (const auto& kind : TrajectoryKindTable()) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

const DisturbanceKind* FindDisturbanceKind(std::string_view name) {
  for (const auto& kind : DisturbanceKindTable()) {
    if (kind.name == name) return &kind;
  }
  return nullptr;
}

std::string_view TrajectoryTypeName(const TrajectoryParams& params) {
  for (const auto& kind : TrajectoryKindTable()) {
    if (kind.make().index() == params.index()) return kind.name;
  }
  return "?";  // unreachable while every alternative has a table entry (tested)
}

std::string_view DisturbanceTypeName(const DisturbanceParams& params) {
  for (const auto& kind : DisturbanceKindTable()) {
    if (kind.make().index() == params.index()) return kind.name;
  }
  return "?";
}

namespace {
template <class Table>
std::string JoinNames(const Table& table) {
  std::string out;
  for (const auto& kind : table) {
    if constexpr (requires { kind.alias; }) {
      if (kind.alias) continue;
    }
    if (!out.empty()) out += ", ";
    out += kind.name;
  }
  return out;
}
}  // namespace

std::string TrajectoryTypeList() {
  return JoinNames(TrajectoryKindTable()) + " (alias: step)";
}
std::string DisturbanceTypeList() {
  return JoinNames(DisturbanceKindTable());
}

}  // namespace config_internal

namespace {
template <class Table>
std::vector<NamedKind> ListedKinds(const Table& table) {
  std::vector<NamedKind> out;
  for (const auto& kind : table) {
    if constexpr (requires { kind.alias; }) {
      if (kind.alias) continue;
    }
    out.push_back({kind.name, kind.description});
  }
  return out;
}
}  // namespace

const std::vector<NamedKind>& TrajectoryKinds() {
  static const std::vector<NamedKind> kKinds = ListedKinds(config_internal::TrajectoryKindTable());
  return kKinds;
}

const std::vector<NamedKind>& DisturbanceKinds() {
  static const std::vector<NamedKind> kKinds = ListedKinds(config_internal::DisturbanceKindTable());
  return kKinds;
}

}  // namespace rotorlab
