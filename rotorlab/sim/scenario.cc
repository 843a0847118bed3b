#include "rotorlab/sim/scenario.h"

#include <fmt/format.h>

#include <cmath>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/pid_params.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/disturbance/disturbance_registry.h"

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

void RateParams::Declare(ParamDeclaration<RateParams>& d) {
  using P = RateParams;
  d.Field("physics_hz", &P::physics_hz)
      .Unit("Hz")
      .Closed(10.0, 100000.0)
      .Doc("integration rate, h = 1 / physics_hz");
  d.Field("inner_hz", &P::inner_hz)
      .Unit("Hz")
      .Closed(1.0, 100000.0)
      .Note("divides `physics_hz`")
      .Doc("attitude loop");
  d.Field("outer_hz", &P::outer_hz)
      .Unit("Hz")
      .Closed(0.1, 100000.0)
      .Note("divides `inner_hz`")
      .Doc("position loop");
  d.Field("gps_hz", &P::gps_hz)
      .Unit("Hz")
      .Closed(0.01, 100000.0)
      .Note("divides `outer_hz`")
      .Doc("GPS fixes");
  d.Field("log_hz", &P::log_hz)
      .Unit("Hz")
      .Closed(0.01, 100000.0)
      .Note("divides `physics_hz`")
      .Doc("rows of log.csv ([log format](log-format.md))");
}

ValidationIssues RateParams::Validate() const {
  ValidationIssues out = CheckDeclared(*this);
  if (!out.empty()) return out;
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

void InitialConditionParams::Declare(ParamDeclaration<InitialConditionParams>& d) {
  using P = InitialConditionParams;
  d.Field("start_on_path", &P::start_on_path)
      .Doc(
          "`true`: start on the reference, p(0) = p_d(0), v(0) = ṗ_d(0), roll(0) = pitch(0) = 0, "
          "yaw(0) = ψ_d(0); the three keys below are then ignored");
  d.Field("position_m", &P::position_m)
      .Unit("m")
      .Closed(-1000.0, 1000.0)
      .Doc("p(0), world frame (z up)");
  d.Field("velocity_mps", &P::velocity_mps)
      .Unit("m/s")
      .Closed(-100.0, 100.0)
      .Doc("v(0), world frame");
  d.Field("euler_rad", &P::euler_rad)
      .Unit("rad")
      .EntryRanges({{-1.5, 1.5}, {-1.5, 1.5}, {-kPi, kPi}})
      .Doc("(φ, θ, ψ)(0), ZYX");
}

ValidationIssues InitialConditionParams::Validate() const {
  return CheckDeclared(*this);
}

void ScenarioObserverParams::Declare(ParamDeclaration<ScenarioObserverParams>& d) {
  d.Field("kind", &ScenarioObserverParams::kind, kObserverChoiceNames)
      .Doc(
          "`preset`: `eso` for the proposed method `dlsdf` (C-DLSDF), `none` for every other "
          "controller (C-SMC, C-FSMC, baselines); `eso`: linear ESO on all six channels "
          "(variant A); `acceleration`: variant B on x, y, z and the ESO on φ, θ, ψ");
  DeclareObserverSettings(d,
                          [](ScenarioObserverParams& p) -> ObserverParams& { return p.settings; });
}

void EstimationParams::Declare(ParamDeclaration<EstimationParams>& d) {
  using P = EstimationParams;
  d.Field("state_source", &P::state_source, kStateSourceNames)
      .Doc(
          "`estimator`: p̂, v̂ from the position estimator, η̃ from the AHRS, ω̃ from the gyro; "
          "`truth`: the true state");
  d.Field("motor_model", &P::motor_model)
      .Doc(
          "the applied input Û that the observers (and the model-based estimator input) use "
          "comes from the controller's first-order rotor model (τ_m of the controller's "
          "airframe) when the plant has motor lag; `false`: Û = the mixer output (an ablation)");
  d.Field("position_estimator", &P::position_estimator)
      .Doc("the Kalman filter of docs/model.md §9");
  d.Field("observer", &P::observer).Doc("the disturbance observer of docs/model.md §10");
}

ValidationIssues EstimationParams::Validate() const {
  return CheckDeclared(*this);
}

bool IsProposedController(const ControllerConfig& controller) {
  return controller.kind().proposed_method;
}

ObserverKind ResolveObserverKind(ObserverChoice choice, const ControllerConfig& controller) {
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

void ScenarioParams::Declare(ParamDeclaration<ScenarioParams>& d) {
  using P = ScenarioParams;
  d.Field("name", &P::name).NonEmpty().Doc("scenario name, used in output folders and reports");
  d.Field("description", &P::description).Doc("one line for people");
  d.Field("seed", &P::seed)
      .Doc(
          "seed of every random stream of the run: disturbances, sensor noise, D5's random "
          "mismatch");
  d.Field("horizon_s", &P::horizon_s)
      .Unit("s")
      .Range({0.0, 100000.0, true, false})
      .Doc("simulated time T");
  d.Preset(
       "airframe", &P::airframe,
       [] {
         std::vector<PresetOption> out;
         for (const auto& p : AirframePresets()) {
           out.push_back({std::string(p.name), std::string(p.description)});
         }
         return out;
       },
       [](QuadrotorParams& a, std::string_view name) {
         for (const auto& p : AirframePresets()) {
           if (p.name == name) {
             a = p.make();
             return true;
           }
         }
         return false;
       },
       [](const QuadrotorParams& a) {
         // An unregistered name cannot be read back: every field follows, so "paper" is exact.
         for (const auto& p : AirframePresets()) {
           if (p.name == a.name) return std::string(p.name);
         }
         return std::string("paper");
       })
      .Doc("the vehicle");
  d.Field("plant", &P::plant).Doc("truth model options");
  d.Field("aero", &P::aero).Doc("the plant's rotor and frame aerodynamics (off by default)");
  d.Field("ground_effect", &P::ground_effect)
      .Doc("ground effect on the rotors' thrust (off by default)");
  d.Field("battery", &P::battery).Doc("a battery, its voltage sag and charge (off by default)");
  d.Field("rates", &P::rates).Doc("loop rates");
  d.Field("initial", &P::initial).Doc("initial condition");
  d.Field("trajectory", &P::trajectory).Doc("the reference");
  d.Field("disturbances", &P::disturbances)
      .Doc("disturbances, faults and uncertainty, applied together");
  d.Field("controller", &P::controller).Doc("the controller and its gains");
  d.Field("sensors", &P::sensors)
      .Doc("sensor noise, biases, GPS latency, LiDAR (docs/model.md §3)");
  d.Field("estimation", &P::estimation)
      .Doc("state source, position estimator, disturbance observer (docs/model.md §9–§11)");
  d.Field("paper_mode", &P::paper_mode)
      .Doc(
          "docs/model.md §15.2 paper mode: every controller except `dlsdf` gets the true state and "
          "no "
          "motor lag");
  d.Field("metrics", &P::metrics).Doc("how the run is scored: the tracking phase");
}

void ScenarioMetricParams::Declare(ParamDeclaration<ScenarioMetricParams>& d) {
  d.Field("tracking_start_s", &ScenarioMetricParams::tracking_start_s)
      .Unit("s")
      .NonNegative()
      .Doc(
          "start of the tracking phase [t, T] over which the `*_tracking` metrics (ISE, RMSE, max "
          "error, chattering, control energy) are evaluated; null: the whole run");
}

ValidationIssues ScenarioParams::Validate() const {
  ValidationIssues out = CheckDeclared(*this);
  if (!out.empty()) return out;

  // Conditions that join sections.
  const ResolvedEstimation resolved = ResolveEstimation(*this);
  AppendWithPrefix(
      out, "estimation.observer",
      ValidateObserverRates(resolved.observer, 1.0 / rates.outer_hz, 1.0 / rates.inner_hz));
  if (const auto* sliding = controller.As<SlidingModeParams>();
      sliding && sliding->adaptation.enabled && resolved.observer.kind == ObserverKind::kNone) {
    out.push_back({"controller.adaptation.enabled", "true",
                   "needs a disturbance observer (estimation.observer.kind is none for this "
                   "controller; set it to eso or acceleration)"});
  }
  // PID's thrust limits are fractions of the rotors' total (PX4's convention): on an airframe with
  // a large thrust-to-weight ratio (the Hummingbird's is 10) the default floor is above the hover
  // thrust and the vehicle could never descend.
  if (const auto* pid = controller.As<PidParams>()) {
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
