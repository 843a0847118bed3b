#include "rotorlab/estimation/estimation_params.h"

#include <fmt/format.h>

#include <string>

#include "rotorlab/estimation/throw_if_invalid.h"

namespace rotorlab {
namespace {

template <class E, std::size_t N>
std::string_view NameIn(const std::array<std::pair<std::string_view, E>, N>& table, E value) {
  for (const auto& [name, v] : table) {
    if (v == value) return name;
  }
  return "unknown";
}

template <class E, std::size_t N>
std::optional<E> ParseIn(const std::array<std::pair<std::string_view, E>, N>& table,
                         std::string_view name) {
  for (const auto& [n, v] : table) {
    if (n == name) return v;
  }
  return std::nullopt;
}

// omega * h <= kMaxEulerBandwidthStep, reported on the bandwidth key.
void CheckEulerStep(ValidationIssues& out, std::string_view key, double omega, double h,
                    std::string_view dt_name) {
  if (!(omega * h <= kMaxEulerBandwidthStep)) {
    out.push_back(
        {std::string(key), FormatNumber(omega),
         fmt::format("forward-Euler ESO needs omega*h <= {} but omega*{} = {} "
                     "(lower the bandwidth or use discretisation: zoh)",
                     FormatNumber(kMaxEulerBandwidthStep), dt_name, FormatNumber(omega * h))});
  }
}

}  // namespace

std::string_view AccelerationInputName(AccelerationInput value) {
  return NameIn(kAccelerationInputNames, value);
}
std::string_view ObserverKindName(ObserverKind value) {
  return NameIn(kObserverKindNames, value);
}
std::string_view EsoDiscretisationName(EsoDiscretisation value) {
  return NameIn(kEsoDiscretisationNames, value);
}
std::optional<AccelerationInput> ParseAccelerationInput(std::string_view name) {
  return ParseIn(kAccelerationInputNames, name);
}
std::optional<ObserverKind> ParseObserverKind(std::string_view name) {
  return ParseIn(kObserverKindNames, name);
}
std::optional<EsoDiscretisation> ParseEsoDiscretisation(std::string_view name) {
  return ParseIn(kEsoDiscretisationNames, name);
}

void PositionEstimatorParams::Declare(ParamDeclaration<PositionEstimatorParams>& d) {
  using P = PositionEstimatorParams;
  d.Field("input", &P::input, kAccelerationInputNames)
      .Doc("predict with R(η̂) f̃_B − g e3, or with the model (Û1/m) R(η̂) e3 − g e3 + d̂ (Fig. 10)");
  d.Field("accel_sigma_mps2", &P::accel_sigma_mps2)
      .Unit("m/s²")
      .Positive()
      .Doc("σ_a the filter assumes");
  d.Field("accel_noise_scale", &P::accel_noise_scale)
      .Positive()
      .Doc("q_a = (scale · σ_a)², the factor covering attitude-error leakage");
  d.Field("gps_sigma_m", &P::gps_sigma_m).Unit("m").Positive().Doc("σ_gps the filter assumes");
  d.Field("altimeter_sigma_m", &P::altimeter_sigma_m)
      .Unit("m")
      .Positive()
      .Doc("LiDAR σ the filter assumes");
  d.Field("initial_velocity_sigma_mps", &P::initial_velocity_sigma_mps)
      .Unit("m/s")
      .Positive()
      .Doc("√P22 at the first fix");
  d.Field("estimate_accel_bias", &P::estimate_accel_bias)
      .Doc("add a bias state per axis (world-frame acceleration bias)");
  d.Field("initial_accel_bias_sigma_mps2", &P::initial_accel_bias_sigma_mps2)
      .Unit("m/s²")
      .NonNegative()
      .Doc("√P33 at the first fix (bias state only)");
  d.Field("accel_bias_walk_mps2_per_sqrt_s", &P::accel_bias_walk_mps2_per_sqrt_s)
      .Unit("m/s²/√s")
      .NonNegative()
      .Doc("bias random walk the filter assumes (bias state only)");
}

ValidationIssues PositionEstimatorParams::Validate() const {
  return CheckDeclared(*this);
}

void ObserverParams::Declare(ParamDeclaration<ObserverParams>& d) {
  d.Field("kind", &ObserverParams::kind, kObserverKindNames)
      .Doc(
          "`eso`: linear ESO on all six channels (variant A); `acceleration`: variant B on x, y, "
          "z and the ESO on φ, θ, ψ");
  DeclareObserverSettings(d, [](ObserverParams& p) -> ObserverParams& { return p; });
}

ValidationIssues ObserverParams::Validate() const {
  return CheckDeclared(*this);
}

ValidationIssues ValidateObserverRates(const ObserverParams& params, double outer_dt_s,
                                       double inner_dt_s) {
  ValidationIssues out;
  const bool outer_ok = CheckPositive(out, "outer_dt_s", outer_dt_s);
  const bool inner_ok = CheckPositive(out, "inner_dt_s", inner_dt_s);
  if (params.kind == ObserverKind::kNone || params.discretisation != EsoDiscretisation::kEuler) {
    return out;
  }
  // Variant B replaces the position ESO, so only the attitude ESO's step then matters.
  if (outer_ok && params.kind == ObserverKind::kEso) {
    CheckEulerStep(out, "position_bandwidth_radps", params.position_bandwidth_radps, outer_dt_s,
                   "outer_dt_s");
  }
  if (inner_ok) {
    CheckEulerStep(out, "attitude_bandwidth_radps", params.attitude_bandwidth_radps, inner_dt_s,
                   "inner_dt_s");
  }
  return out;
}

namespace estimation_internal {

void ThrowIfInvalid(std::string_view what, const ValidationIssues& issues) {
  if (issues.empty()) return;
  std::string message = fmt::format("{}:", what);
  for (std::size_t i = 0; i < issues.size(); ++i) {
    message += (i == 0 ? " " : "; ") + FormatIssue(issues[i]);
  }
  throw std::invalid_argument(message);
}

}  // namespace estimation_internal
}  // namespace rotorlab
