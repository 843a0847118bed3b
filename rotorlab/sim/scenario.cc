#include "rotorlab/sim/scenario.h"

#include <fmt/format.h>

#include <cmath>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/disturbance/disturbance_params.h"

namespace rotorlab {
namespace {

// Number of physics ticks per task tick, or 0 when the ratio is not an integer.
int TicksPer(double fast_hz, double slow_hz) {
  const double ratio = fast_hz / slow_hz;
  const double rounded = std::round(ratio);
  if (rounded < 1.0 || std::abs(ratio - rounded) > 1e-9 * ratio) return 0;
  return static_cast<int>(rounded);
}

void CheckDivides(ValidationIssues& out, std::string_view key, double slow_hz,
                  std::string_view fast_key, double fast_hz) {
  if (TicksPer(fast_hz, slow_hz) == 0) {
    out.push_back({std::string(key), FormatNumber(slow_hz),
                   fmt::format("must divide {} = {} exactly (an integer number of ticks)", fast_key,
                               FormatNumber(fast_hz))});
  }
}

}  // namespace

ValidationIssues RateParams::Validate() const {
  ValidationIssues out;
  bool ok = CheckInterval(out, "physics_hz", physics_hz, {10.0, 100000.0});
  ok &= CheckInterval(out, "inner_hz", inner_hz, {1.0, 100000.0});
  ok &= CheckInterval(out, "outer_hz", outer_hz, {0.1, 100000.0});
  ok &= CheckInterval(out, "gps_hz", gps_hz, {0.01, 100000.0});
  ok &= CheckInterval(out, "log_hz", log_hz, {0.01, 100000.0});
  if (!ok) return out;
  CheckDivides(out, "inner_hz", inner_hz, "physics_hz", physics_hz);
  CheckDivides(out, "outer_hz", outer_hz, "inner_hz", inner_hz);
  CheckDivides(out, "gps_hz", gps_hz, "outer_hz", outer_hz);
  CheckDivides(out, "log_hz", log_hz, "physics_hz", physics_hz);
  return out;
}

int RateParams::inner_every() const {
  return TicksPer(physics_hz, inner_hz);
}
int RateParams::outer_every() const {
  return TicksPer(physics_hz, outer_hz);
}
int RateParams::gps_every() const {
  return TicksPer(physics_hz, gps_hz);
}
int RateParams::log_every() const {
  return TicksPer(physics_hz, log_hz);
}

ValidationIssues InitialConditionParams::Validate() const {
  ValidationIssues out;
  for (int i = 0; i < 3; ++i) {
    CheckInterval(out, fmt::format("position_m[{}]", i), position_m[i], {-1000.0, 1000.0});
    CheckInterval(out, fmt::format("velocity_mps[{}]", i), velocity_mps[i], {-100.0, 100.0});
  }
  CheckInterval(out, "euler_rad[0]", euler_rad[0], {-1.5, 1.5});
  CheckInterval(out, "euler_rad[1]", euler_rad[1], {-1.5, 1.5});
  CheckInterval(out, "euler_rad[2]", euler_rad[2], {-kPi, kPi});
  return out;
}

ValidationIssues EstimationParams::Validate() const {
  ValidationIssues out;
  AppendWithPrefix(out, "position_estimator", position_estimator.Validate());
  ValidationIssues observer_issues = observer.settings.Validate();
  // kind is ours, not the settings'; drop anything the settings say about their own kind.
  std::erase_if(observer_issues, [](const ValidationIssue& i) { return i.key == "kind"; });
  AppendWithPrefix(out, "observer", observer_issues);
  return out;
}

bool IsProposedController(const ControllerParams& controller) {
  return ControllerName(controller) == "dlsdf";
}

ObserverKind ResolveObserverKind(ObserverChoice choice, const ControllerParams& controller) {
  switch (choice) {
    case ObserverChoice::kPreset:
      return IsProposedController(controller) ? ObserverKind::kEso : ObserverKind::kNone;
    case ObserverChoice::kNone:
      return ObserverKind::kNone;
    case ObserverChoice::kEso:
      return ObserverKind::kEso;
    case ObserverChoice::kAcceleration:
      return ObserverKind::kAcceleration;
  }
  return ObserverKind::kNone;
}

ResolvedEstimation ResolveEstimation(const ScenarioParams& s) {
  ResolvedEstimation r;
  r.state_source = s.estimation.state_source;
  r.observer = s.estimation.observer.settings;
  r.observer.kind = ResolveObserverKind(s.estimation.observer.kind, s.controller);
  r.plant_motor_lag = s.plant.motor_lag;
  if (s.paper_mode && !IsProposedController(s.controller)) {
    r.state_source = StateSource::kTruth;
    r.plant_motor_lag = false;
    r.paper_mode_applied = true;
  }
  r.motor_model = s.estimation.motor_model && r.plant_motor_lag;
  return r;
}

PlantOptions ResolvedPlantOptions(const ScenarioParams& s) {
  PlantOptions options = s.plant;
  options.motor_lag = ResolveEstimation(s).plant_motor_lag;
  return options;
}

std::string_view StateSourceName(StateSource source) {
  for (const auto& [name, value] : kStateSourceNames) {
    if (value == source) return name;
  }
  return "unknown";
}

std::string_view ObserverChoiceName(ObserverChoice choice) {
  for (const auto& [name, value] : kObserverChoiceNames) {
    if (value == choice) return name;
  }
  return "unknown";
}

ValidationIssues ScenarioParams::Validate() const {
  ValidationIssues out;
  if (name.empty()) out.push_back({"name", "\"\"", "must not be empty"});
  CheckInterval(out, "horizon_s", horizon_s, {0.0, 100000.0, true, false});
  AppendWithPrefix(out, "airframe", airframe.Validate());
  AppendWithPrefix(out, "ground_effect", ground_effect.Validate());
  AppendWithPrefix(out, "battery", battery.Validate());
  AppendWithPrefix(out, "rates", rates.Validate());
  AppendWithPrefix(out, "initial", initial.Validate());
  AppendWithPrefix(out, "trajectory", ValidateTrajectory(trajectory));
  for (std::size_t i = 0; i < disturbances.size(); ++i) {
    AppendWithPrefix(out, fmt::format("disturbances[{}]", i), ValidateDisturbance(disturbances[i]));
  }
  AppendWithPrefix(out, "controller", ValidateController(controller));
  AppendWithPrefix(out, "sensors", sensors.Validate());
  AppendWithPrefix(out, "estimation", estimation.Validate());
  if (!out.empty()) return out;

  // Conditions that join sections.
  const ResolvedEstimation resolved = ResolveEstimation(*this);
  AppendWithPrefix(
      out, "estimation.observer",
      ValidateObserverRates(resolved.observer, 1.0 / rates.outer_hz, 1.0 / rates.inner_hz));
  if (const auto* sliding = std::get_if<SlidingModeParams>(&controller);
      sliding && sliding->adaptation.enabled && resolved.observer.kind == ObserverKind::kNone) {
    out.push_back({"controller.adaptation.enabled", "true",
                   "needs a disturbance observer (estimation.observer.kind is none for this "
                   "controller; set it to eso or acceleration)"});
  }
  // PID's thrust limits are fractions of the rotors' total (PX4's convention): on an airframe with
  // a large thrust-to-weight ratio (the Hummingbird's is 10) the default floor is above the hover
  // thrust and the vehicle could never descend.
  if (const auto* pid = std::get_if<PidParams>(&controller)) {
    const double total = 4.0 * airframe.max_rotor_thrust_N;
    const double hover = airframe.hover_thrust_N();
    if (pid->min_thrust_frac * total >= hover) {
      out.push_back(
          {"controller.min_thrust_frac", FormatNumber(pid->min_thrust_frac),
           fmt::format("must be below m g / (4 airframe.max_rotor_thrust_N) = {:.4g}: "
                       "the thrust floor {:.4g} N is not below the hover thrust {:.4g} N, "
                       "so the vehicle could not descend",
                       hover / total, pid->min_thrust_frac * total, hover)});
    }
    if (pid->max_thrust_frac * total <= hover) {
      out.push_back({"controller.max_thrust_frac", FormatNumber(pid->max_thrust_frac),
                     fmt::format("must be above m g / (4 airframe.max_rotor_thrust_N) = {:.4g}: "
                                 "the thrust ceiling {:.4g} N is not above the hover thrust "
                                 "{:.4g} N, so the vehicle could not climb",
                                 hover / total, pid->max_thrust_frac * total, hover)});
    }
  }
  if (sensors.lidar_enabled && TicksPer(rates.outer_hz, sensors.lidar_hz) == 0) {
    out.push_back({"sensors.lidar_hz", FormatNumber(sensors.lidar_hz),
                   fmt::format("must divide rates.outer_hz = {} exactly (the altimeter update runs "
                               "on outer ticks)",
                               FormatNumber(rates.outer_hz))});
  }
  return out;
}

}  // namespace rotorlab
