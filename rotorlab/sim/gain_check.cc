#include "rotorlab/sim/gain_check.h"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/disturbance/disturbance_params.h"

namespace rotorlab {
namespace {

constexpr std::array<std::string_view, 6> kChannels = {"x", "y", "z", "roll", "pitch", "yaw"};

struct ChannelBound {
  double value = 0.0;
  std::string sources;
  void Add(double v, const std::string& why) {
    if (!(v > 0.0)) return;
    value += v;
    sources += (sources.empty() ? "" : "; ") + why;
  }
};

std::string Num(double v) {
  return fmt::format("{:.3g}", v);
}

}  // namespace

std::vector<GainShortfall> SwitchingGainShortfalls(const ScenarioParams& s) {
  const auto* sliding = s.controller.As<SlidingModeParams>();
  if (sliding == nullptr) return {};
  const QuadrotorParams& a = s.airframe;
  const double m = a.mass_kg, g = a.gravity_mps2;
  std::array<ChannelBound, 6> bound;
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    const std::string where = fmt::format("disturbances[{}] {}", i, s.disturbances[i].name());
    const DisturbanceConfig& d = s.disturbances[i];
    if (const auto* pp = d.As<PaperRandomParams>()) {
      const PaperRandomParams& p = *pp;
      for (int c = 0; c < 3; ++c) {
        const double mu = std::abs(p.mean_mps2[c]);
        bound[c].Add(mu + 3.0 * p.sigma_mps2, fmt::format("{}: |mu| + 3 sigma = {} + 3 x {}", where,
                                                          Num(mu), Num(p.sigma_mps2)));
      }
      const double mu = std::abs(p.yaw_mean_radps2);
      bound[5].Add(mu + 3.0 * p.yaw_sigma_radps2,
                   fmt::format("{}: |mu_psi| + 3 sigma_psi = {} + 3 x {}", where, Num(mu),
                               Num(p.yaw_sigma_radps2)));
    }
    if (const auto* pp = d.As<StepForceParams>()) {
      const StepForceParams& p = *pp;
      for (int c = 0; c < 3; ++c) {
        bound[c].Add(std::abs(p.force_N[c]) / m, fmt::format("{}: |F| / m = {} / {}", where,
                                                             Num(std::abs(p.force_N[c])), Num(m)));
        bound[3 + c].Add(std::abs(p.torque_Nm[c]) / a.inertia_kgm2[c],
                         fmt::format("{}: |tau| / J = {} / {}", where,
                                     Num(std::abs(p.torque_Nm[c])), Num(a.inertia_kgm2[c])));
      }
    }
    if (const auto* pp = d.As<PayloadParams>()) {
      const PayloadParams& p = *pp;
      bound[2].Add(g * p.added_mass_kg / (m + p.added_mass_kg),
                   fmt::format("{}: g dm / (m + dm) = {} x {} / {}", where, Num(g),
                               Num(p.added_mass_kg), Num(m + p.added_mass_kg)));
    }
    if (const auto* pp = d.As<WindParams>()) {
      const WindParams& p = *pp;
      const double norm = p.gust_direction.norm();
      for (int c = 0; c < 3; ++c) {
        const double n = norm > 0.0 ? std::abs(p.gust_direction[c]) / norm : 0.0;
        const double v = std::abs(p.mean_wind_mps[c]) + p.gust_amplitude_mps * n;
        bound[c].Add(p.drag_coeff_Nspm[c] * v / m,
                     fmt::format("{}: C_w (|v_w| + A |n|) / m = {} x {} / {}", where,
                                 Num(p.drag_coeff_Nspm[c]), Num(v), Num(m)));
      }
    }
    if (const auto* pp = d.As<RotorLossParams>();
        pp != nullptr && pp->effectiveness > 0.0 && pp->effectiveness < 1.0) {
      const RotorLossParams& p = *pp;
      const double eta = p.effectiveness;
      const double hover = (1.0 - eta) * m * g / (4.0 * eta);
      bound[2].Add(g * (1.0 / (4.0 * eta) - 0.25),
                   fmt::format("{}: g (1/(4 eta) - 1/4), eta = {}", where, Num(eta)));
      const int axis = p.rotor == 1 || p.rotor == 3 ? 4 : 3;  // pitch : roll
      bound[axis].Add(a.arm_length_m * hover / a.inertia_kgm2[axis - 3],
                      fmt::format("{}: l (1 - eta) m g / (4 eta J), eta = {}", where, Num(eta)));
      bound[5].Add(
          a.drag_coeff / a.thrust_coeff * hover / a.inertia_kgm2[2],
          fmt::format("{}: (K_d/K_t)(1 - eta) m g / (4 eta J_psi), eta = {}", where, Num(eta)));
    }
  }
  const std::array<const SlidingChannelGains*, 6> gains = {
      &sliding->x, &sliding->y, &sliding->z, &sliding->roll, &sliding->pitch, &sliding->yaw};
  const bool observer = ResolveEstimation(s).observer.kind != ObserverKind::kNone;
  std::vector<GainShortfall> out;
  for (std::size_t c = 0; c < 6; ++c) {
    if (!(bound[c].value > 0.0) || !(gains[c]->k < bound[c].value)) continue;
    GainShortfall f;
    f.channel = std::string(kChannels[c]);
    f.gain_key = fmt::format("controller.{}.k", kChannels[c]);
    f.gain = gains[c]->k;
    f.bound = bound[c].value;
    f.unit = c < 3 ? "m/s^2" : "rad/s^2";
    f.sources = bound[c].sources;
    f.observer = observer;
    out.push_back(std::move(f));
  }
  return out;
}

std::string FormatShortfall(const GainShortfall& f) {
  return fmt::format(
      "{} = {} {} is below the {}-channel disturbance bound {} {} ({}); {}", f.gain_key,
      Num(f.gain), f.unit, f.channel, Num(f.bound), f.unit, f.sources,
      f.observer ? "its disturbance observer compensates d_hat, so k only has to cover |d - d_hat|"
                 : "no disturbance observer runs, so the reaching term cannot hold the surface "
                   "against it");
}

}  // namespace rotorlab
