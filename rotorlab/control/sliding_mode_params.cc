#include "rotorlab/control/sliding_mode_params.h"

#include <fmt/format.h>

#include <utility>
#include <vector>

namespace rotorlab {

std::string_view SlidingControllerName(ReachingLaw law) {
  switch (law) {
    case ReachingLaw::kSign:
      return "smc";
    case ReachingLaw::kSaturation:
      return "smc_sat";
    case ReachingLaw::kFuzzy2D:
      return "fsmc";
    case ReachingLaw::kSignedDistance:
      return "dlsdf";
  }
  return "smc";
}

ValidationIssues SlidingChannelGains::Validate() const {
  ValidationIssues out;
  CheckInterval(out, "lambda", lambda, {0.0, 1e3, true, false});
  CheckInterval(out, "rho", rho, {0.0, 1e4});
  CheckInterval(out, "k", k, {0.0, 1e4});
  CheckInterval(out, "phi_s", phi_s, {0.0, 1e3, true, false});
  // β λ = β_r < 1 keeps the effective switching line of §7.3 stable.
  CheckInterval(out, "beta_r", beta_r, {0.0, 1.0, false, true});
  return out;
}

ValidationIssues SlidingAdaptationParams::Validate() const {
  ValidationIssues out;
  CheckInterval(out, "kappa", kappa, {0.0, 1e3});
  CheckInterval(out, "k_min_position", k_min_position, {0.0, 1e4});
  CheckInterval(out, "k_min_attitude", k_min_attitude, {0.0, 1e4});
  CheckInterval(out, "gamma_lambda", gamma_lambda, {0.0, 10.0});
  CheckInterval(out, "d_ref_position_mps2", d_ref_position_mps2, {0.0, 1e4, true, false});
  CheckInterval(out, "d_ref_attitude_radps2", d_ref_attitude_radps2, {0.0, 1e6, true, false});
  CheckInterval(out, "freeze_error_m", freeze_error_m, {0.0, 1e4, true, false});
  CheckInterval(out, "freeze_before_s", freeze_before_s, {0.0, 1e6});
  CheckInterval(out, "lambda_rate_limit", lambda_rate_limit, {0.0, 1e3, true, false});
  return out;
}

ValidationIssues SlidingModeParams::Validate() const {
  ValidationIssues out;
  const std::pair<std::string_view, const SlidingChannelGains*> channels[] = {
      {"x", &x}, {"y", &y}, {"z", &z}, {"roll", &roll}, {"pitch", &pitch}, {"yaw", &yaw}};
  for (const auto& [key, gains] : channels) {
    // With the LQR design λ is computed from q, so the λ written here is not used.
    ValidationIssues inner = gains->Validate();
    if (surface_from_lqr) std::erase_if(inner, [](const auto& i) { return i.key == "lambda"; });
    AppendWithPrefix(out, key, inner);
  }
  CheckInterval(out, "alpha", alpha, {0.0, 100.0, true, false});
  CheckInterval(out, "max_tilt_rad", max_tilt_rad, {0.0, 1.3, true, false});
  CheckInterval(out, "min_vertical_accel_g", min_vertical_accel_g, {0.0, 1.0, true, false});
  CheckInterval(out, "min_cos_tilt", min_cos_tilt, {0.0, 1.0, true, false});
  CheckInterval(out, "command_filter_omega_radps", command_filter_omega_radps,
                {0.0, 1e4, true, false});
  CheckInterval(out, "command_filter_zeta", command_filter_zeta, {0.0, 10.0, true, false});
  AppendWithPrefix(out, "adaptation", adaptation.Validate());
  if (adaptation.enabled) {
    // k_min must not exceed k_max (the channel's k), or the clip would have no interval.
    for (const auto& [key, gains] : channels) {
      const bool position = key == "x" || key == "y" || key == "z";
      const double k_min = position ? adaptation.k_min_position : adaptation.k_min_attitude;
      if (gains->k < k_min) {
        out.push_back(
            {fmt::format("{}.k", key), FormatNumber(gains->k),
             fmt::format("must be at least adaptation.{} = {} when the adaptation is on",
                         position ? "k_min_position" : "k_min_attitude", FormatNumber(k_min))});
      }
    }
  }
  if (surface_from_lqr) {
    for (int i = 0; i < 3; ++i) {
      CheckInterval(out, fmt::format("lqr_q_position[{}]", i), lqr_q_position[i],
                    {0.0, 1e12, true, false});
      CheckInterval(out, fmt::format("lqr_q_attitude[{}]", i), lqr_q_attitude[i],
                    {0.0, 1e12, true, false});
    }
  }
  return out;
}

SlidingModeParams SmcDefaults() {
  SlidingModeParams p;
  p.reaching = ReachingLaw::kSign;
  return p;
}

SlidingModeParams SmcSatDefaults() {
  SlidingModeParams p;
  p.reaching = ReachingLaw::kSaturation;
  return p;
}

SlidingModeParams FsmcDefaults() {
  SlidingModeParams p;
  p.reaching = ReachingLaw::kFuzzy2D;
  return p;
}

SlidingModeParams DlsdfDefaults() {
  SlidingModeParams p;
  p.reaching = ReachingLaw::kSignedDistance;
  return p;
}

}  // namespace rotorlab
