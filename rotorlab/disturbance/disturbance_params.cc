#include "rotorlab/disturbance/disturbance_params.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

namespace rotorlab {
namespace {

// `value` finite and strictly after `after` (named `after_key` in the message).
void CheckAfter(ValidationIssues& out, std::string_view key, double value,
                std::string_view after_key, double after) {
  if (!CheckFinite(out, key, value)) return;
  if (value > after) return;
  out.push_back({std::string(key), FormatNumber(value),
                 fmt::format("must be > {} ({})", after_key, FormatNumber(after))});
}

}  // namespace

void PaperRandomParams::Declare(ParamDeclaration<PaperRandomParams>& d) {
  using P = PaperRandomParams;
  d.Field("start_s", &P::start_s).Unit("s").NonNegative().Doc("t_d");
  d.Field("mean_mps2", &P::mean_mps2).Unit("m/s²").Doc("μ (world frame)");
  d.Field("sigma_mps2", &P::sigma_mps2).Unit("m/s²").NonNegative().Doc("σ of n_c");
  d.Field("hold_s", &P::hold_s).Unit("s").Positive().Doc("hold of each draw");
  d.Field("filter_tau_s", &P::filter_tau_s)
      .Unit("s")
      .NonNegative()
      .Doc("low-pass time constant (0 = no filter)");
  d.Field("yaw_mean_radps2", &P::yaw_mean_radps2).Unit("rad/s²").Doc("μ_ψ");
  d.Field("yaw_sigma_radps2", &P::yaw_sigma_radps2).Unit("rad/s²").NonNegative().Doc("σ of n_ψ");
}

ValidationIssues PaperRandomParams::Validate() const {
  return CheckDeclared(*this);
}

PaperRandomParams PaperRandomStrong() {
  PaperRandomParams p;
  p.mean_mps2 = Vec3(1.5, -1.5, -2.0);
  p.sigma_mps2 = 1.0;
  return p;
}

PaperRandomParams PaperRandomYaw() {
  PaperRandomParams p;
  p.yaw_mean_radps2 = 0.2;
  return p;
}

void WindParams::Declare(ParamDeclaration<WindParams>& d) {
  using P = WindParams;
  d.Field("start_s", &P::start_s).Unit("s").NonNegative().Doc("onset of the mean wind");
  d.Field("mean_wind_mps", &P::mean_wind_mps).Unit("m/s").Doc("mean wind, world frame");
  d.Field("drag_coeff_Nspm", &P::drag_coeff_Nspm).Unit("N s/m").NonNegative().Doc("C_w");
  d.Field("gust_amplitude_mps", &P::gust_amplitude_mps).Unit("m/s").Doc("A (0 = no gust)");
  d.Field("gust_direction", &P::gust_direction)
      .Note("not zero when A ≠ 0")
      .Doc("gust direction, normalised on use");
  d.Field("gust_start_s", &P::gust_start_s).Unit("s").NonNegative().Doc("t_g");
  d.Field("gust_duration_s", &P::gust_duration_s).Unit("s").Positive().Doc("T_g");
  d.Field("turbulence", &P::turbulence, kTurbulenceModelNames).Doc("turbulence model");
  d.Field("turbulence_w20_mps", &P::turbulence_w20_mps)
      .Unit("m/s")
      .NonNegative()
      .Doc("wind speed at 6 m (20 ft) for Dryden; 7.7 m/s = 15 kt, \"light\"");
}

ValidationIssues WindParams::Validate() const {
  ValidationIssues out = CheckDeclared(*this);
  if (out.empty() && gust_amplitude_mps != 0.0 && gust_direction.norm() == 0.0) {
    out.push_back({"gust_direction", "0, 0, 0", "must be non-zero when gust_amplitude_mps != 0"});
  }
  return out;
}

void StepForceParams::Declare(ParamDeclaration<StepForceParams>& d) {
  using P = StepForceParams;
  d.Field("start_s", &P::start_s).Unit("s").NonNegative().Doc("onset");
  d.Field("end_s", &P::end_s).Unit("s").Note("> `start_s`; null: until the end").Doc("end");
  d.Field("force_N", &P::force_N).Unit("N").Doc("force, world frame");
  d.Field("torque_Nm", &P::torque_Nm).Unit("N m").Doc("torque, body frame");
}

ValidationIssues StepForceParams::Validate() const {
  ValidationIssues out = CheckDeclared(*this);
  if (out.empty() && end_s) CheckAfter(out, "end_s", *end_s, "start_s", start_s);
  return out;
}

void PayloadParams::Declare(ParamDeclaration<PayloadParams>& d) {
  using P = PayloadParams;
  d.Field("added_mass_kg", &P::added_mass_kg).Unit("kg").Closed(0.0, 100.0).Doc("Δm");
  d.Field("start_s", &P::start_s).Unit("s").NonNegative().Doc("pick-up time");
  d.Field("release_s", &P::release_s)
      .Unit("s")
      .Note("> `start_s`; null: never")
      .Doc("release time");
}

ValidationIssues PayloadParams::Validate() const {
  ValidationIssues out = CheckDeclared(*this);
  if (out.empty() && release_s) CheckAfter(out, "release_s", *release_s, "start_s", start_s);
  return out;
}

void RotorLossParams::Declare(ParamDeclaration<RotorLossParams>& d) {
  using P = RotorLossParams;
  d.Field("rotor", &P::rotor)
      .Closed(1, 4)
      .Doc(
          "rotor index (in the \"+\" layout 1 = +x_B, 2 = −y_B, 3 = −x_B, 4 = +y_B; [rotor "
          "layouts](conventions.md#rotor-layouts))");
  d.Field("effectiveness", &P::effectiveness).Range({0.0, 1.0, true, false}).Doc("η");
  d.Field("start_s", &P::start_s).Unit("s").NonNegative().Doc("onset");
}

ValidationIssues RotorLossParams::Validate() const {
  return CheckDeclared(*this);
}

void ParameterMismatchParams::Declare(ParamDeclaration<ParameterMismatchParams>& d) {
  using P = ParameterMismatchParams;
  // The controller's value nominal * (1 + rel) must stay positive.
  constexpr Interval kRelative{-1.0, 1.0, true, true};
  d.Field("mass_rel", &P::mass_rel).Range(kRelative).Doc("δ of m");
  d.Field("inertia_rel", &P::inertia_rel).Range(kRelative).Doc("δ of J");
  d.Field("thrust_coeff_rel", &P::thrust_coeff_rel).Range(kRelative).Doc("δ of K_t");
  d.Field("drag_coeff_rel", &P::drag_coeff_rel).Range(kRelative).Doc("δ of K_d");
  d.Field("random_range", &P::random_range)
      .Closed(0.0, 0.9)
      .Doc("draw every δ at random from [−random_range, random_range] instead");
}

ValidationIssues ParameterMismatchParams::Validate() const {
  return CheckDeclared(*this);
}

void GpsOutageParams::Declare(ParamDeclaration<GpsOutageParams>& d) {
  using P = GpsOutageParams;
  d.Field("start_s", &P::start_s).Unit("s").NonNegative().Doc("start of the outage");
  d.Field("duration_s", &P::duration_s)
      .Unit("s")
      .Positive()
      .Doc("no GPS fixes during [start_s, start_s + duration_s)");
}

ValidationIssues GpsOutageParams::Validate() const {
  return CheckDeclared(*this);
}

void AccelBiasStepParams::Declare(ParamDeclaration<AccelBiasStepParams>& d) {
  using P = AccelBiasStepParams;
  d.Field("start_s", &P::start_s).Unit("s").NonNegative().Doc("onset");
  d.Field("bias_mps2", &P::bias_mps2)
      .Unit("m/s²")
      .Doc("accelerometer bias added from `start_s`, body frame");
}

ValidationIssues AccelBiasStepParams::Validate() const {
  return CheckDeclared(*this);
}

}  // namespace rotorlab
