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

template <class E, std::size_t N>
void CheckEnum(ValidationIssues& out, std::string_view key,
               const std::array<std::pair<std::string_view, E>, N>& table, E value) {
  for (const auto& entry : table) {
    if (entry.second == value) return;
  }
  std::string names;
  for (const auto& entry : table) {
    if (!names.empty()) names += ", ";
    names += entry.first;
  }
  out.push_back({std::string(key), fmt::format("{}", static_cast<int>(value)),
                 fmt::format("must be one of {}", names)});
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

ValidationIssues PositionEstimatorParams::Validate() const {
  ValidationIssues out;
  CheckEnum(out, "input", kAccelerationInputNames, input);
  CheckPositive(out, "accel_sigma_mps2", accel_sigma_mps2);
  CheckPositive(out, "accel_noise_scale", accel_noise_scale);
  for (int i = 0; i < 3; ++i) CheckPositive(out, fmt::format("gps_sigma_m[{}]", i), gps_sigma_m[i]);
  CheckPositive(out, "altimeter_sigma_m", altimeter_sigma_m);
  CheckPositive(out, "initial_velocity_sigma_mps", initial_velocity_sigma_mps);
  CheckNonNegative(out, "initial_accel_bias_sigma_mps2", initial_accel_bias_sigma_mps2);
  CheckNonNegative(out, "accel_bias_walk_mps2_per_sqrt_s", accel_bias_walk_mps2_per_sqrt_s);
  return out;
}

ValidationIssues ObserverParams::Validate() const {
  ValidationIssues out;
  CheckEnum(out, "kind", kObserverKindNames, kind);
  CheckPositive(out, "position_bandwidth_radps", position_bandwidth_radps);
  CheckPositive(out, "attitude_bandwidth_radps", attitude_bandwidth_radps);
  CheckPositive(out, "accel_filter_radps", accel_filter_radps);
  CheckEnum(out, "discretisation", kEsoDiscretisationNames, discretisation);
  return out;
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
