#include "rotorlab/disturbance/disturbance_params.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

namespace rotorlab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// `value` finite and strictly after `after` (named `after_key` in the message).
void CheckAfter(ValidationIssues& out, std::string_view key, double value,
                std::string_view after_key, double after) {
  if (!CheckFinite(out, key, value)) return;
  if (value > after) return;
  out.push_back({std::string(key), FormatNumber(value),
                 fmt::format("must be > {} ({})", after_key, FormatNumber(after))});
}

// Relative parameter error: the controller's value nominal * (1 + rel) must stay positive.
void CheckRelative(ValidationIssues& out, std::string_view key, double value) {
  CheckInterval(out, key, value, {-1.0, 1.0, true, true});
}

// Overloads named by std::visit below: a kind without one is a compile error.
std::string_view KindNameOf(const PaperRandomParams&) {
  return "paper_random";
}
std::string_view KindNameOf(const WindParams&) {
  return "wind";
}
std::string_view KindNameOf(const StepForceParams&) {
  return "step_force";
}
std::string_view KindNameOf(const PayloadParams&) {
  return "payload";
}
std::string_view KindNameOf(const RotorLossParams&) {
  return "rotor_loss";
}
std::string_view KindNameOf(const ParameterMismatchParams&) {
  return "parameter_mismatch";
}
std::string_view KindNameOf(const GpsOutageParams&) {
  return "gps_outage";
}
std::string_view KindNameOf(const AccelBiasStepParams&) {
  return "accel_bias_step";
}

}  // namespace

ValidationIssues PaperRandomParams::Validate() const {
  ValidationIssues out;
  CheckNonNegative(out, "start_s", start_s);
  CheckEachFinite(out, "mean_mps2", mean_mps2);
  CheckNonNegative(out, "sigma_mps2", sigma_mps2);
  CheckPositive(out, "hold_s", hold_s);
  CheckNonNegative(out, "filter_tau_s", filter_tau_s);
  CheckFinite(out, "yaw_mean_radps2", yaw_mean_radps2);
  CheckNonNegative(out, "yaw_sigma_radps2", yaw_sigma_radps2);
  return out;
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

ValidationIssues WindParams::Validate() const {
  ValidationIssues out;
  CheckNonNegative(out, "start_s", start_s);
  CheckEachFinite(out, "mean_wind_mps", mean_wind_mps);
  CheckEachNonNegative(out, "drag_coeff_Nspm", drag_coeff_Nspm);
  CheckFinite(out, "gust_amplitude_mps", gust_amplitude_mps);
  const size_t before = out.size();
  CheckEachFinite(out, "gust_direction", gust_direction);
  if (out.size() == before && gust_amplitude_mps != 0.0 && gust_direction.norm() == 0.0) {
    out.push_back({"gust_direction", "0, 0, 0", "must be non-zero when gust_amplitude_mps != 0"});
  }
  CheckNonNegative(out, "gust_start_s", gust_start_s);
  CheckPositive(out, "gust_duration_s", gust_duration_s);
  CheckNonNegative(out, "turbulence_w20_mps", turbulence_w20_mps);
  if (turbulence != TurbulenceModel::kNone && turbulence != TurbulenceModel::kDryden) {
    out.push_back(
        {"turbulence", std::to_string(static_cast<int>(turbulence)), "must be none or dryden"});
  }
  return out;
}

ValidationIssues StepForceParams::Validate() const {
  ValidationIssues out;
  const bool start_ok = CheckNonNegative(out, "start_s", start_s);
  if (end_s) {
    if (start_ok) {
      CheckAfter(out, "end_s", *end_s, "start_s", start_s);
    } else {
      CheckFinite(out, "end_s", *end_s);
    }
  }
  CheckEachFinite(out, "force_N", force_N);
  CheckEachFinite(out, "torque_Nm", torque_Nm);
  return out;
}

ValidationIssues PayloadParams::Validate() const {
  ValidationIssues out;
  CheckInterval(out, "added_mass_kg", added_mass_kg, {0.0, 100.0, false, false});
  const bool start_ok = CheckNonNegative(out, "start_s", start_s);
  if (release_s) {
    if (start_ok) {
      CheckAfter(out, "release_s", *release_s, "start_s", start_s);
    } else {
      CheckFinite(out, "release_s", *release_s);
    }
  }
  return out;
}

ValidationIssues RotorLossParams::Validate() const {
  ValidationIssues out;
  if (rotor < 1 || rotor > 4) {
    out.push_back({"rotor", std::to_string(rotor), "must be one of 1, 2, 3, 4"});
  }
  CheckInterval(out, "effectiveness", effectiveness, {0.0, 1.0, true, false});
  CheckNonNegative(out, "start_s", start_s);
  return out;
}

ValidationIssues ParameterMismatchParams::Validate() const {
  ValidationIssues out;
  CheckRelative(out, "mass_rel", mass_rel);
  CheckRelative(out, "inertia_rel", inertia_rel);
  CheckRelative(out, "thrust_coeff_rel", thrust_coeff_rel);
  CheckRelative(out, "drag_coeff_rel", drag_coeff_rel);
  CheckInterval(out, "random_range", random_range, {0.0, 0.9, false, false});
  return out;
}

ValidationIssues GpsOutageParams::Validate() const {
  ValidationIssues out;
  CheckNonNegative(out, "start_s", start_s);
  CheckInterval(out, "duration_s", duration_s, {0.0, kInf, true, true});
  return out;
}

ValidationIssues AccelBiasStepParams::Validate() const {
  ValidationIssues out;
  CheckNonNegative(out, "start_s", start_s);
  CheckEachFinite(out, "bias_mps2", bias_mps2);
  return out;
}

std::string_view DisturbanceKindName(const DisturbanceParams& params) {
  return std::visit([](const auto& p) { return KindNameOf(p); }, params);
}

ValidationIssues ValidateDisturbance(const DisturbanceParams& params) {
  return std::visit([](const auto& p) { return p.Validate(); }, params);
}

}  // namespace rotorlab
