#include "rotorlab/trajectory/trajectory_params.h"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "rotorlab/trajectory/require_valid.h"

namespace rotorlab {
ValidationIssues HoverParams::Validate() const {
  ValidationIssues out;
  CheckEachFinite(out, "position_m", position_m);
  CheckFinite(out, "yaw_rad", yaw_rad);
  CheckFinite(out, "yaw_step_rad", yaw_step_rad);
  CheckNonNegative(out, "yaw_step_time_s", yaw_step_time_s);
  return out;
}

ValidationIssues HelixParams::Validate() const {
  ValidationIssues out;
  CheckEachFinite(out, "center_m", center_m);
  CheckPositive(out, "radius_m", radius_m);
  CheckPositive(out, "angular_rate_radps", angular_rate_radps);
  CheckFinite(out, "z0_m", z0_m);
  CheckFinite(out, "climb_rate_mps", climb_rate_mps);
  CheckFinite(out, "phase_rad", phase_rad);
  return out;
}

ValidationIssues CircleParams::Validate() const {
  ValidationIssues out;
  CheckEachFinite(out, "center_m", center_m);
  CheckPositive(out, "radius_m", radius_m);
  CheckPositive(out, "angular_rate_radps", angular_rate_radps);
  CheckFinite(out, "height_m", height_m);
  CheckFinite(out, "phase_rad", phase_rad);
  return out;
}

ValidationIssues DiamondParams::Validate() const {
  ValidationIssues out;
  CheckPositive(out, "half_diagonal_m", half_diagonal_m);
  CheckFinite(out, "height_m", height_m);
  CheckPositive(out, "edge_time_s", edge_time_s);
  return out;
}

ValidationIssues LemniscateParams::Validate() const {
  ValidationIssues out;
  CheckEachFinite(out, "center_m", center_m);
  CheckPositive(out, "amplitude_m", amplitude_m);
  CheckPositive(out, "angular_rate_radps", angular_rate_radps);
  CheckFinite(out, "height_m", height_m);
  return out;
}

namespace {

// One overload per kind and no catch-all: a new alternative without a name does not compile.
struct KindName {
  std::string_view operator()(const HelixParams&) const { return "helix"; }
  std::string_view operator()(const CircleParams&) const { return "circle"; }
  std::string_view operator()(const DiamondParams&) const { return "diamond"; }
  std::string_view operator()(const HoverParams&) const { return "hover"; }
  std::string_view operator()(const LemniscateParams&) const { return "lemniscate"; }
};

}  // namespace

std::string_view TrajectoryKindName(const TrajectoryParams& params) {
  return std::visit(KindName{}, params);
}

ValidationIssues ValidateTrajectory(const TrajectoryParams& params) {
  // Every alternative has Validate(); one without it fails to compile here.
  return std::visit([](const auto& p) { return p.Validate(); }, params);
}

void RequireValid(std::string_view kind, const ValidationIssues& issues) {
  if (issues.empty()) return;
  std::string message = fmt::format("{} trajectory: ", kind);
  for (std::size_t i = 0; i < issues.size(); ++i) {
    if (i > 0) message += "; ";
    message += FormatIssue(issues[i]);
  }
  throw std::invalid_argument(message);
}

}  // namespace rotorlab
