#pragma once
// Internal to the config module: the YAML key of every field of every params struct, as one
// VisitFields overload per struct. The reader, the writer (DumpScenarioYaml) and the "valid keys"
// lists in error messages all walk these lists, so a key cannot be readable but not written, and
// docs/scenario-format.md is checked against them by a test.
//
// Adding a params struct (a new controller, trajectory or disturbance kind) means one overload
// here; the key names are the struct's field names. Supported field types: double, integers, bool,
// std::string, std::optional<double>, fixed-size Eigen column vectors, enums with an EnumNames
// specialisation below, and nested structs that have their own VisitFields.

#include <array>
#include <string_view>
#include <utility>
#include <vector>

#include "rotorlab/control/controller_params.h"
#include "rotorlab/disturbance/disturbance_params.h"
#include "rotorlab/dynamics/plant.h"
#include "rotorlab/dynamics/quadrotor_params.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/trajectory/trajectory_params.h"

namespace rotorlab::config_internal {

// ---- enums: the names written in YAML ----
template <class E>
struct EnumNames;

template <>
struct EnumNames<PlantModel> {
  static constexpr std::array<std::pair<std::string_view, PlantModel>, 2> kValues{{
      {"full", PlantModel::kFull},
      {"design", PlantModel::kDesign},
  }};
};

template <>
struct EnumNames<TurbulenceModel> {
  static constexpr std::array<std::pair<std::string_view, TurbulenceModel>, 2> kValues{{
      {"none", TurbulenceModel::kNone},
      {"dryden", TurbulenceModel::kDryden},
  }};
};

// ---- scenario sections ----
// Every QuadrotorParams field except `name`, which is set by the preset.
template <class V>
void VisitFields(V& v, QuadrotorParams& p) {
  v("mass_kg", p.mass_kg);
  v("gravity_mps2", p.gravity_mps2);
  v("arm_length_m", p.arm_length_m);
  v("inertia_kgm2", p.inertia_kgm2);
  v("thrust_coeff", p.thrust_coeff);
  v("drag_coeff", p.drag_coeff);
  v("rotor_inertia_kgm2", p.rotor_inertia_kgm2);
  v("min_rotor_thrust_N", p.min_rotor_thrust_N);
  v("max_rotor_thrust_N", p.max_rotor_thrust_N);
  v("motor_time_constant_s", p.motor_time_constant_s);
}

template <class V>
void VisitFields(V& v, PlantOptions& p) {
  v("model", p.model);
  v("motor_lag", p.motor_lag);
}

template <class V>
void VisitFields(V& v, RateParams& p) {
  v("physics_hz", p.physics_hz);
  v("inner_hz", p.inner_hz);
  v("outer_hz", p.outer_hz);
  v("gps_hz", p.gps_hz);
  v("log_hz", p.log_hz);
}

template <class V>
void VisitFields(V& v, InitialConditionParams& p) {
  v("start_on_path", p.start_on_path);
  v("position_m", p.position_m);
  v("velocity_mps", p.velocity_mps);
  v("euler_rad", p.euler_rad);
}

// ---- trajectories (the `type` key is handled by the reader) ----
template <class V>
void VisitFields(V& v, HelixParams& p) {
  v("center_m", p.center_m);
  v("radius_m", p.radius_m);
  v("angular_rate_radps", p.angular_rate_radps);
  v("z0_m", p.z0_m);
  v("climb_rate_mps", p.climb_rate_mps);
  v("phase_rad", p.phase_rad);
  v("heading_follows_path", p.heading_follows_path);
}

template <class V>
void VisitFields(V& v, CircleParams& p) {
  v("center_m", p.center_m);
  v("radius_m", p.radius_m);
  v("angular_rate_radps", p.angular_rate_radps);
  v("height_m", p.height_m);
  v("phase_rad", p.phase_rad);
  v("heading_follows_path", p.heading_follows_path);
}

template <class V>
void VisitFields(V& v, DiamondParams& p) {
  v("half_diagonal_m", p.half_diagonal_m);
  v("height_m", p.height_m);
  v("edge_time_s", p.edge_time_s);
}

template <class V>
void VisitFields(V& v, HoverParams& p) {
  v("position_m", p.position_m);
  v("yaw_rad", p.yaw_rad);
  v("yaw_step_rad", p.yaw_step_rad);
  v("yaw_step_time_s", p.yaw_step_time_s);
}

template <class V>
void VisitFields(V& v, LemniscateParams& p) {
  v("center_m", p.center_m);
  v("amplitude_m", p.amplitude_m);
  v("angular_rate_radps", p.angular_rate_radps);
  v("height_m", p.height_m);
}

// ---- disturbances (the `type` key is handled by the reader) ----
template <class V>
void VisitFields(V& v, PaperRandomParams& p) {
  v("start_s", p.start_s);
  v("mean_mps2", p.mean_mps2);
  v("sigma_mps2", p.sigma_mps2);
  v("hold_s", p.hold_s);
  v("filter_tau_s", p.filter_tau_s);
  v("yaw_mean_radps2", p.yaw_mean_radps2);
  v("yaw_sigma_radps2", p.yaw_sigma_radps2);
}

template <class V>
void VisitFields(V& v, WindParams& p) {
  v("start_s", p.start_s);
  v("mean_wind_mps", p.mean_wind_mps);
  v("drag_coeff_Nspm", p.drag_coeff_Nspm);
  v("gust_amplitude_mps", p.gust_amplitude_mps);
  v("gust_direction", p.gust_direction);
  v("gust_start_s", p.gust_start_s);
  v("gust_duration_s", p.gust_duration_s);
  v("turbulence", p.turbulence);
  v("turbulence_w20_mps", p.turbulence_w20_mps);
}

template <class V>
void VisitFields(V& v, StepForceParams& p) {
  v("start_s", p.start_s);
  v("end_s", p.end_s);
  v("force_N", p.force_N);
  v("torque_Nm", p.torque_Nm);
}

template <class V>
void VisitFields(V& v, PayloadParams& p) {
  v("added_mass_kg", p.added_mass_kg);
  v("start_s", p.start_s);
  v("release_s", p.release_s);
}

template <class V>
void VisitFields(V& v, RotorLossParams& p) {
  v("rotor", p.rotor);
  v("effectiveness", p.effectiveness);
  v("start_s", p.start_s);
}

template <class V>
void VisitFields(V& v, ParameterMismatchParams& p) {
  v("mass_rel", p.mass_rel);
  v("inertia_rel", p.inertia_rel);
  v("thrust_coeff_rel", p.thrust_coeff_rel);
  v("drag_coeff_rel", p.drag_coeff_rel);
  v("random_range", p.random_range);
}

template <class V>
void VisitFields(V& v, GpsOutageParams& p) {
  v("start_s", p.start_s);
  v("duration_s", p.duration_s);
}

template <class V>
void VisitFields(V& v, AccelBiasStepParams& p) {
  v("start_s", p.start_s);
  v("bias_mps2", p.bias_mps2);
}

// ---- controllers (the `name` key is handled by the reader) ----
template <class V>
void VisitFields(V& v, PdParams& p) {
  v("position_kp", p.position_kp);
  v("position_kd", p.position_kd);
  v("attitude_kp", p.attitude_kp);
  v("attitude_kd", p.attitude_kd);
  v("max_tilt_rad", p.max_tilt_rad);
}

// ---- the whole file, in the order DumpScenarioYaml writes it ----
template <class V>
void VisitFields(V& v, ScenarioParams& p) {
  v("name", p.name);
  v("description", p.description);
  v("seed", p.seed);
  v("horizon_s", p.horizon_s);
  v("airframe", p.airframe);
  v("plant", p.plant);
  v("rates", p.rates);
  v("initial", p.initial);
  v("trajectory", p.trajectory);
  v("disturbances", p.disturbances);
  v("controller", p.controller);
}

// Collects the keys of a struct, for "valid keys" messages.
struct KeyCollector {
  std::vector<std::string_view> keys;
  template <class T>
  void operator()(std::string_view key, T& /*field*/) {
    keys.push_back(key);
  }
};

template <class P>
concept HasFields = requires(P& p, KeyCollector& v) {
  VisitFields(v, p);
};

}  // namespace rotorlab::config_internal
