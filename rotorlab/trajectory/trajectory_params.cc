#include "rotorlab/trajectory/trajectory_params.h"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "rotorlab/trajectory/require_valid.h"

namespace rotorlab {
void HoverParams::Declare(ParamDeclaration<HoverParams>& d) {
  using P = HoverParams;
  d.Field("position_m", &P::position_m).Unit("m").Doc("p_d");
  d.Field("yaw_rad", &P::yaw_rad).Unit("rad").Doc("ψ_d before the yaw step");
  d.Field("yaw_step_rad", &P::yaw_step_rad)
      .Unit("rad")
      .Doc("added to ψ_d at `yaw_step_time_s` (0 = no step)");
  d.Field("yaw_step_time_s", &P::yaw_step_time_s)
      .Unit("s")
      .NonNegative()
      .Doc("time of the yaw step");
}

ValidationIssues HoverParams::Validate() const {
  return CheckDeclared(*this);
}

void HelixParams::Declare(ParamDeclaration<HelixParams>& d) {
  using P = HelixParams;
  d.Field("center_m", &P::center_m).Unit("m").Doc("c, offset of the axis (its z is added to z0)");
  d.Field("radius_m", &P::radius_m).Unit("m").Positive().Doc("r");
  d.Field("angular_rate_radps", &P::angular_rate_radps)
      .Unit("rad/s")
      .Positive()
      .Doc("ω (2π/25: 25 s per turn)");
  d.Field("z0_m", &P::z0_m).Unit("m").Doc("height at t = 0");
  d.Field("climb_rate_mps", &P::climb_rate_mps).Unit("m/s").Doc("v_z");
  d.Field("phase_rad", &P::phase_rad).Unit("rad").Doc("φ0");
  d.Field("heading_follows_path", &P::heading_follows_path)
      .Doc("`true`: ψ_d = ωt + φ0 + π/2 (nose along the path)");
}

ValidationIssues HelixParams::Validate() const {
  return CheckDeclared(*this);
}

void CircleParams::Declare(ParamDeclaration<CircleParams>& d) {
  using P = CircleParams;
  d.Field("center_m", &P::center_m).Unit("m").Doc("c");
  d.Field("radius_m", &P::radius_m).Unit("m").Positive().Doc("r");
  d.Field("angular_rate_radps", &P::angular_rate_radps).Unit("rad/s").Positive().Doc("ω");
  d.Field("height_m", &P::height_m).Unit("m").Doc("h");
  d.Field("phase_rad", &P::phase_rad).Unit("rad").Doc("φ0");
  d.Field("heading_follows_path", &P::heading_follows_path).Doc("as for the helix");
}

ValidationIssues CircleParams::Validate() const {
  return CheckDeclared(*this);
}

void DiamondParams::Declare(ParamDeclaration<DiamondParams>& d) {
  using P = DiamondParams;
  d.Field("half_diagonal_m", &P::half_diagonal_m).Unit("m").Positive().Doc("R");
  d.Field("height_m", &P::height_m).Unit("m").Doc("h");
  d.Field("edge_time_s", &P::edge_time_s)
      .Unit("s")
      .Positive()
      .Doc("T_e, time per edge (4 T_e per lap)");
}

ValidationIssues DiamondParams::Validate() const {
  return CheckDeclared(*this);
}

void LemniscateParams::Declare(ParamDeclaration<LemniscateParams>& d) {
  using P = LemniscateParams;
  d.Field("center_m", &P::center_m).Unit("m").Doc("c");
  d.Field("amplitude_m", &P::amplitude_m).Unit("m").Positive().Doc("a");
  d.Field("angular_rate_radps", &P::angular_rate_radps).Unit("rad/s").Positive().Doc("ω");
  d.Field("height_m", &P::height_m).Unit("m").Doc("h");
}

ValidationIssues LemniscateParams::Validate() const {
  return CheckDeclared(*this);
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
