#pragma once
// A complete, typed description of one run: airframe, plant options, loop rates, initial condition,
// trajectory, disturbances, controller and seed. The config layer fills it from YAML
// (docs/scenario-format.md); Simulate() consumes it.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/pd_params.h"
#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"
#include "rotorlab/disturbance/disturbance_registry.h"
#include "rotorlab/dynamics/battery.h"
#include "rotorlab/dynamics/plant.h"
#include "rotorlab/dynamics/quadrotor_params.h"
#include "rotorlab/estimation/estimation_params.h"
#include "rotorlab/sensors/sensor_params.h"
#include "rotorlab/trajectory/trajectory_registry.h"

namespace rotorlab {

// Loop rates (spec §5). Every rate must divide physics_hz exactly; the outer rate must divide the
// inner rate, and the GPS rate the outer rate, so that the order of operations is well defined.
struct RateParams {
  double physics_hz = 1000.0;
  double inner_hz = 500.0;
  double outer_hz = 100.0;
  double gps_hz = 10.0;
  double log_hz = 1000.0;
  static void Declare(ParamDeclaration<RateParams>& d);
  ValidationIssues Validate() const;

  // Ticks of the physics step per task (valid only after Validate() passed).
  int inner_every() const;
  int outer_every() const;
  int gps_every() const;
  int log_every() const;
};

struct InitialConditionParams {
  bool start_on_path = false;      // p(0) = p_d(0), v(0) = v_d(0), yaw(0) = yaw_d(0)
  Vec3 position_m = Vec3::Zero();  // used when start_on_path is false
  Vec3 velocity_mps = Vec3::Zero();
  Vec3 euler_rad = Vec3::Zero();
  static void Declare(ParamDeclaration<InitialConditionParams>& d);
  ValidationIssues Validate() const;
};

// What the controller's state comes from (spec §11.1).
//   kEstimator  position and velocity from the position estimator (GPS + accelerometer, spec §9),
//               attitude from the AHRS and the body rates from the gyro (spec §3)
//   kTruth      the true state (ideal sensing: baselines, debugging, the paper's comparison)
// The sensors and the estimator run in both cases, so their output is always logged.
enum class StateSource { kEstimator, kTruth };
inline constexpr std::array<std::pair<std::string_view, StateSource>, 2> kStateSourceNames{{
    {"estimator", StateSource::kEstimator},
    {"truth", StateSource::kTruth},
}};

// Which disturbance observer runs (spec §10). kPreset follows the controller presets of spec §15.2:
// the LESO for dlsdf (C-DLSDF), none for every other controller (C-SMC, C-FSMC, the baselines).
enum class ObserverChoice { kPreset, kNone, kEso, kAcceleration };
inline constexpr std::array<std::pair<std::string_view, ObserverChoice>, 4> kObserverChoiceNames{{
    {"preset", ObserverChoice::kPreset},
    {"none", ObserverChoice::kNone},
    {"eso", ObserverChoice::kEso},
    {"acceleration", ObserverChoice::kAcceleration},
}};

struct ScenarioObserverParams {
  ObserverChoice kind = ObserverChoice::kPreset;
  // Bandwidths, filter and discretisation; settings.kind is ignored (ResolveEstimation sets it).
  ObserverParams settings;
  static void Declare(ParamDeclaration<ScenarioObserverParams>& d);
};

struct EstimationParams {
  StateSource state_source = StateSource::kEstimator;
  // Û, the applied input the observers and the model-based PE input use: the controller's
  // first-order model of the rotors (τ_m of its airframe) when the plant has motor lag, else the
  // mixer output. false: Û is always the mixer output (an ablation: the lag then shows up as d).
  bool motor_model = true;
  PositionEstimatorParams position_estimator;
  ScenarioObserverParams observer;
  static void Declare(ParamDeclaration<EstimationParams>& d);
  ValidationIssues Validate() const;
};

// How the run is scored (docs/metrics.md "Tracking phase"). The time-integrated and extreme metrics
// are also evaluated over the tracking phase [tracking_start_s, T]: a scenario that starts off its
// path (the helix starts 2.24 m from the origin) sets it past the take-off, so the *_tracking
// metrics describe how the controller tracks, not how it gets to the path. Unset: the tracking
// phase is the whole run (the *_tracking values equal the full-run ones).
struct ScenarioMetricParams {
  std::optional<double> tracking_start_s;  // s; null: the whole run
  static void Declare(ParamDeclaration<ScenarioMetricParams>& d);
};

struct ScenarioParams {
  std::string name = "default";
  std::string description;
  std::uint64_t seed = 1;
  double horizon_s = 100.0;
  QuadrotorParams airframe = PaperAirframe();
  PlantOptions plant;
  AeroParams aero;                   // the plant's aerodynamics (off by default)
  GroundEffectParams ground_effect;  // off by default
  RateParams rates;
  InitialConditionParams initial;
  TrajectoryConfig trajectory = HelixParams{};
  std::vector<DisturbanceConfig> disturbances;
  ControllerConfig controller = PdParams{};
  SensorParams sensors;
  EstimationParams estimation;
  BatteryParams battery;
  // Spec §15.2 "paper mode": every controller except dlsdf runs on the true state with no motor
  // lag (and the observer its preset gives it); dlsdf keeps the scenario's sensing and lag.
  bool paper_mode = false;
  ScenarioMetricParams metrics;

  // The whole file, in the order DumpScenarioYaml writes it.
  static void Declare(ParamDeclaration<ScenarioParams>& d);
  // Every problem in every section, with keys prefixed by section ("airframe.mass_kg",
  // "trajectory.radius_m", "disturbances[1].start_s", "controller.position_kp[0]").
  ValidationIssues Validate() const;
};

// What a run actually uses once presets and paper mode are applied.
struct ResolvedEstimation {
  StateSource state_source = StateSource::kEstimator;
  ObserverParams observer;  // kind resolved
  bool plant_motor_lag = true;
  bool motor_model = true;          // Û from the controller-side lag model
  bool paper_mode_applied = false;  // paper mode changed this controller's setup
};

// True for the proposed method's controller (dlsdf), the one paper mode leaves alone
// (ControllerKind::proposed_method).
bool IsProposedController(const ControllerConfig& controller);
ObserverKind ResolveObserverKind(ObserverChoice choice, const ControllerConfig& controller);
ResolvedEstimation ResolveEstimation(const ScenarioParams& scenario);
// The plant options the run uses (paper mode may turn the motor lag off).
PlantOptions ResolvedPlantOptions(const ScenarioParams& scenario);

std::string_view StateSourceName(StateSource source);
std::string_view ObserverChoiceName(ObserverChoice choice);

}  // namespace rotorlab
