#include "rotorlab/control/sliding_mode_params.h"

#include <fmt/format.h>

#include <utility>
#include <vector>

#include "rotorlab/control/shared_params.h"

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

void SlidingChannelGains::Declare(ParamDeclaration<SlidingChannelGains>& d) {
  using P = SlidingChannelGains;
  d.Field("lambda", &P::lambda)
      .Unit("1/s")
      .Range({0.0, 1e3, true, false})
      .Doc("λ, slope of the surface s = ė + λe");
  d.Field("rho", &P::rho).Unit("1/s").Closed(0.0, 1e4).Doc("ρ, proportional reaching rate");
  d.Field("k", &P::k)
      .Unit("m/s² (x, y, z), rad/s² (roll, pitch, yaw)")
      .Closed(0.0, 1e4)
      .Doc("k, switching gain (k_max): the reaching term is kΨ");
  d.Field("phi_s", &P::phi_s)
      .Unit("m/s resp. rad/s")
      .Range({0.0, 1e3, true, false})
      .Doc("φ_s, boundary-layer width in units of s");
  // β λ = β_r < 1 keeps the effective switching line of §7.3 stable.
  d.Field("beta_r", &P::beta_r)
      .Range({0.0, 1.0, false, true})
      .Doc(
          "β_r, weight of L_o (β = β_r/λ); β λ = β_r < 1 keeps the effective switching line "
          "stable");
}

ValidationIssues SlidingChannelGains::Validate() const {
  return CheckDeclared(*this);
}

void SlidingAdaptationParams::Declare(ParamDeclaration<SlidingAdaptationParams>& d) {
  using P = SlidingAdaptationParams;
  d.Field("enabled", &P::enabled).Doc("adaptation on");
  d.Field("kappa", &P::kappa).Closed(0.0, 1e3).Doc("κ");
  d.Field("k_min_position", &P::k_min_position)
      .Unit("m/s²")
      .Closed(0.0, 1e4)
      .Note("at most each of `x.k`, `y.k`, `z.k` when enabled")
      .Doc("k_min of x, y, z");
  d.Field("k_min_attitude", &P::k_min_attitude)
      .Unit("rad/s²")
      .Closed(0.0, 1e4)
      .Note("at most each of `roll.k`, `pitch.k`, `yaw.k` when enabled")
      .Doc("k_min of roll, pitch, yaw");
  d.Field("gamma_lambda", &P::gamma_lambda).Closed(0.0, 10.0).Doc("γ_λ");
  d.Field("d_ref_position_mps2", &P::d_ref_position_mps2)
      .Unit("m/s²")
      .Range({0.0, 1e4, true, false})
      .Doc("d_ref of x, y, z");
  d.Field("d_ref_attitude_radps2", &P::d_ref_attitude_radps2)
      .Unit("rad/s²")
      .Range({0.0, 1e6, true, false})
      .Doc("d_ref of roll, pitch, yaw");
  d.Field("freeze_error_m", &P::freeze_error_m)
      .Unit("m")
      .Range({0.0, 1e4, true, false})
      .Doc("guard: no adaptation while the position error exceeds it");
  d.Field("freeze_before_s", &P::freeze_before_s)
      .Unit("s")
      .Closed(0.0, 1e6)
      .Doc("guard: no adaptation before this time (t_settle)");
  d.Field("lambda_rate_limit", &P::lambda_rate_limit)
      .Unit("1/s")
      .Range({0.0, 1e3, true, false})
      .Doc("rate limit of λ in units of λ₀ per second");
}

ValidationIssues SlidingAdaptationParams::Validate() const {
  return CheckDeclared(*this);
}

void SlidingModeParams::Declare(ParamDeclaration<SlidingModeParams>& d) {
  using P = SlidingModeParams;
  // The reaching law is not a key: the controller name (smc, smc_sat, fsmc, dlsdf) fixes it.
  d.Field("x", &P::x).Doc("gains of the x channel (outer loop)");
  d.Field("y", &P::y).Doc("gains of the y channel (outer loop)");
  d.Field("z", &P::z).Doc("gains of the z channel (outer loop)");
  d.Field("roll", &P::roll).Doc("gains of the roll channel (inner loop)");
  d.Field("pitch", &P::pitch).Doc("gains of the pitch channel (inner loop)");
  d.Field("yaw", &P::yaw).Doc("gains of the yaw channel (inner loop)");
  d.Field("t_norm", &P::t_norm, fuzzy::kTNormNames)
      .Doc("FLC2 rule strength μ_i(ξ_o) μ_j(ξ_sn) or min(μ_i, μ_j) (`fsmc`)");
  d.Field("alpha", &P::alpha)
      .Range({0.0, 100.0, true, false})
      .Doc("α, slope of the switching line ξ_sn + α ξ_o = 0 (eq. 26; `dlsdf`)");
  DeclareTiltMapping(d);
  DeclareCommandFilter(d);
  d.Field("exact_inverse_mapping", &P::exact_inverse_mapping)
      .Doc(
          "`true`: the exact inverse θ_d = atan2(a_f, w), φ_d = atan(−a_l cos θ_d / w), "
          "U1 = m √(a_f² + a_l² + w²), horizontal accelerations tanh-saturated first "
          "(docs/model.md §6 "
          "alternative), instead of the tanh mapping");
  d.Field("surface_from_lqr", &P::surface_from_lqr)
      .Doc(
          "`true`: λ of every channel is λ = (b² q/4)^¼ from the weights below (docs/model.md §8), "
          "and "
          "the channels' `lambda` is ignored");
  d.Field("lqr_q_position", &P::lqr_q_position)
      .Range({0.0, 1e12, true, false})
      .CheckedWhen([](const P& p) { return p.surface_from_lqr; }, "with `surface_from_lqr: true`")
      .Doc("q_x, q_y, q_z (b = 1, R = 1)");
  d.Field("lqr_q_attitude", &P::lqr_q_attitude)
      .Range({0.0, 1e12, true, false})
      .CheckedWhen([](const P& p) { return p.surface_from_lqr; }, "with `surface_from_lqr: true`")
      .Doc("q11, q33, q55 (b = l/J_φ, l/J_θ, 1/J_ψ, R = 1)");
  d.Field("adaptation", &P::adaptation)
      .Doc("the observer-based gain and slope adaptation of docs/model.md §11.3 (off by default)");
}

ValidationIssues SlidingModeParams::Validate() const {
  ValidationIssues out = CheckDeclared(*this);
  // With the LQR design λ is computed from q, so the λ written in the channels is not used.
  if (surface_from_lqr) {
    std::erase_if(out, [](const ValidationIssue& i) { return i.key.ends_with(".lambda"); });
  }
  const std::pair<std::string_view, const SlidingChannelGains*> channels[] = {
      {"x", &x}, {"y", &y}, {"z", &z}, {"roll", &roll}, {"pitch", &pitch}, {"yaw", &yaw}};
  if (out.empty() && adaptation.enabled) {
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
