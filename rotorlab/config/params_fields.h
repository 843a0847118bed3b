#pragma once
// Internal to the config module: the YAML key of every field of every params struct, as one
// VisitFields overload per struct. The reader, the writer (DumpScenarioYaml) and the "valid keys"
// lists in error messages all walk these lists, so a key cannot be readable but not written, and
// docs/scenario-format.md is checked against them by a test.
//
// Adding a params struct (a new controller, trajectory or disturbance kind) means one overload
// here; the key names are the struct's field names. Supported field types: double, integers, bool,
// std::string, std::optional<double>, fixed-size Eigen column vectors and matrices (a matrix is a
// list of rows), enums with an EnumNames specialisation below, and nested structs that have their
// own VisitFields.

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
struct EnumNames<RotorLayout> {
  static constexpr auto kValues = kRotorLayoutNames;
};

template <>
struct EnumNames<fuzzy::TNorm> {
  static constexpr std::array<std::pair<std::string_view, fuzzy::TNorm>, 2> kValues{{
      {"product", fuzzy::TNorm::kProduct},
      {"min", fuzzy::TNorm::kMinimum},
  }};
};

template <>
struct EnumNames<TurbulenceModel> {
  static constexpr std::array<std::pair<std::string_view, TurbulenceModel>, 2> kValues{{
      {"none", TurbulenceModel::kNone},
      {"dryden", TurbulenceModel::kDryden},
  }};
};

template <>
struct EnumNames<StateSource> {
  static constexpr auto kValues = kStateSourceNames;
};

template <>
struct EnumNames<ObserverChoice> {
  static constexpr auto kValues = kObserverChoiceNames;
};

template <>
struct EnumNames<AccelerationInput> {
  static constexpr auto kValues = kAccelerationInputNames;
};

template <>
struct EnumNames<EsoDiscretisation> {
  static constexpr auto kValues = kEsoDiscretisationNames;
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
  v("rotor_layout", p.rotor_layout);
  v("rotor_positions_m", p.rotor_positions_m);
  v("rotor_directions", p.rotor_directions);
  v("rotor_radius_m", p.rotor_radius_m);
  v("frame_drag_coeff", p.frame_drag_coeff);
  v("rotor_drag_coeff", p.rotor_drag_coeff);
  v("induced_inflow_coeff", p.induced_inflow_coeff);
  v("translational_lift_coeff", p.translational_lift_coeff);
  v("flapping_coeff", p.flapping_coeff);
}

template <class V>
void VisitFields(V& v, AeroParams& p) {
  v("enabled", p.enabled);
  v("frame_drag", p.frame_drag);
  v("rotor_drag", p.rotor_drag);
  v("translational_lift", p.translational_lift);
  v("blade_flapping", p.blade_flapping);
}

template <class V>
void VisitFields(V& v, GroundEffectParams& p) {
  v("enabled", p.enabled);
  v("ground_height_m", p.ground_height_m);
}

template <class V>
void VisitFields(V& v, BatteryParams& p) {
  v("enabled", p.enabled);
  v("cell_count", p.cell_count);
  v("capacity_mAh", p.capacity_mAh);
  v("internal_resistance_ohm", p.internal_resistance_ohm);
  v("initial_soc", p.initial_soc);
  v("ocv_per_cell_V", p.ocv_per_cell_V);
  v("efficiency", p.efficiency);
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

// The reaching law is not a key: the controller name (smc, smc_sat, fsmc, dlsdf) fixes it.
template <class V>
void VisitFields(V& v, SlidingChannelGains& p) {
  v("lambda", p.lambda);
  v("rho", p.rho);
  v("k", p.k);
  v("phi_s", p.phi_s);
  v("beta_r", p.beta_r);
}

template <class V>
void VisitFields(V& v, SlidingAdaptationParams& p) {
  v("enabled", p.enabled);
  v("kappa", p.kappa);
  v("k_min_position", p.k_min_position);
  v("k_min_attitude", p.k_min_attitude);
  v("gamma_lambda", p.gamma_lambda);
  v("d_ref_position_mps2", p.d_ref_position_mps2);
  v("d_ref_attitude_radps2", p.d_ref_attitude_radps2);
  v("freeze_error_m", p.freeze_error_m);
  v("freeze_before_s", p.freeze_before_s);
  v("lambda_rate_limit", p.lambda_rate_limit);
}

template <class V>
void VisitFields(V& v, SlidingModeParams& p) {
  v("x", p.x);
  v("y", p.y);
  v("z", p.z);
  v("roll", p.roll);
  v("pitch", p.pitch);
  v("yaw", p.yaw);
  v("t_norm", p.t_norm);
  v("alpha", p.alpha);
  v("max_tilt_rad", p.max_tilt_rad);
  v("min_vertical_accel_g", p.min_vertical_accel_g);
  v("min_cos_tilt", p.min_cos_tilt);
  v("command_filter_omega_radps", p.command_filter_omega_radps);
  v("command_filter_zeta", p.command_filter_zeta);
  v("exact_inverse_mapping", p.exact_inverse_mapping);
  v("surface_from_lqr", p.surface_from_lqr);
  v("lqr_q_position", p.lqr_q_position);
  v("lqr_q_attitude", p.lqr_q_attitude);
  v("adaptation", p.adaptation);
}

template <class V>
void VisitFields(V& v, PidParams& p) {
  v("position_p", p.position_p);
  v("max_velocity_xy_mps", p.max_velocity_xy_mps);
  v("max_velocity_up_mps", p.max_velocity_up_mps);
  v("max_velocity_down_mps", p.max_velocity_down_mps);
  v("velocity_p", p.velocity_p);
  v("velocity_i", p.velocity_i);
  v("velocity_d", p.velocity_d);
  v("velocity_integrator_limit_mps2", p.velocity_integrator_limit_mps2);
  v("velocity_d_cutoff_hz", p.velocity_d_cutoff_hz);
  v("max_tilt_rad", p.max_tilt_rad);
  v("min_thrust_frac", p.min_thrust_frac);
  v("max_thrust_frac", p.max_thrust_frac);
  v("attitude_p", p.attitude_p);
  v("yaw_weight", p.yaw_weight);
  v("max_rate_radps", p.max_rate_radps);
  v("rate_p", p.rate_p);
  v("rate_i", p.rate_i);
  v("rate_d", p.rate_d);
  v("rate_integrator_limit_radps2", p.rate_integrator_limit_radps2);
  v("rate_d_cutoff_hz", p.rate_d_cutoff_hz);
}

template <class V>
void VisitFields(V& v, LqrParams& p) {
  v("position_q", p.position_q);
  v("position_qd", p.position_qd);
  v("position_r", p.position_r);
  v("attitude_q", p.attitude_q);
  v("attitude_qd", p.attitude_qd);
  v("attitude_r", p.attitude_r);
  v("max_tilt_rad", p.max_tilt_rad);
  v("min_vertical_accel_g", p.min_vertical_accel_g);
  v("min_cos_tilt", p.min_cos_tilt);
}

template <class V>
void VisitFields(V& v, Se3Params& p) {
  v("position_gain", p.position_gain);
  v("velocity_gain", p.velocity_gain);
  v("attitude_gain", p.attitude_gain);
  v("rate_gain", p.rate_gain);
  v("min_vertical_accel_g", p.min_vertical_accel_g);
  v("desired_rate_feedforward", p.desired_rate_feedforward);
}

template <class V>
void VisitFields(V& v, SuperTwistingParams& p) {
  v("position_lambda", p.position_lambda);
  v("position_lipschitz", p.position_lipschitz);
  v("attitude_lambda", p.attitude_lambda);
  v("attitude_lipschitz", p.attitude_lipschitz);
  v("max_tilt_rad", p.max_tilt_rad);
  v("min_vertical_accel_g", p.min_vertical_accel_g);
  v("min_cos_tilt", p.min_cos_tilt);
  v("command_filter_omega_radps", p.command_filter_omega_radps);
  v("command_filter_zeta", p.command_filter_zeta);
}

template <class V>
void VisitFields(V& v, SensorParams& p) {
  v("noise_free", p.noise_free);
  v("gyro_sigma_radps", p.gyro_sigma_radps);
  v("gyro_bias_radps", p.gyro_bias_radps);
  v("gyro_bias_walk_radps_per_sqrt_s", p.gyro_bias_walk_radps_per_sqrt_s);
  v("attitude_sigma_rad", p.attitude_sigma_rad);
  v("accel_sigma_mps2", p.accel_sigma_mps2);
  v("accel_bias_mps2", p.accel_bias_mps2);
  v("accel_bias_walk_mps2_per_sqrt_s", p.accel_bias_walk_mps2_per_sqrt_s);
  v("accel_averaging", p.accel_averaging);
  v("gps_sigma_m", p.gps_sigma_m);
  v("gps_latency_s", p.gps_latency_s);
  v("lidar_enabled", p.lidar_enabled);
  v("lidar_sigma_m", p.lidar_sigma_m);
  v("lidar_hz", p.lidar_hz);
}

template <class V>
void VisitFields(V& v, PositionEstimatorParams& p) {
  v("input", p.input);
  v("accel_sigma_mps2", p.accel_sigma_mps2);
  v("accel_noise_scale", p.accel_noise_scale);
  v("gps_sigma_m", p.gps_sigma_m);
  v("altimeter_sigma_m", p.altimeter_sigma_m);
  v("initial_velocity_sigma_mps", p.initial_velocity_sigma_mps);
  v("estimate_accel_bias", p.estimate_accel_bias);
  v("initial_accel_bias_sigma_mps2", p.initial_accel_bias_sigma_mps2);
  v("accel_bias_walk_mps2_per_sqrt_s", p.accel_bias_walk_mps2_per_sqrt_s);
}

// The observer's kind (with "preset") and its settings in one YAML mapping.
template <class V>
void VisitFields(V& v, ScenarioObserverParams& p) {
  v("kind", p.kind);
  v("position_bandwidth_radps", p.settings.position_bandwidth_radps);
  v("attitude_bandwidth_radps", p.settings.attitude_bandwidth_radps);
  v("accel_filter_radps", p.settings.accel_filter_radps);
  v("discretisation", p.settings.discretisation);
}

template <class V>
void VisitFields(V& v, EstimationParams& p) {
  v("state_source", p.state_source);
  v("motor_model", p.motor_model);
  v("position_estimator", p.position_estimator);
  v("observer", p.observer);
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
  v("aero", p.aero);
  v("ground_effect", p.ground_effect);
  v("battery", p.battery);
  v("rates", p.rates);
  v("initial", p.initial);
  v("trajectory", p.trajectory);
  v("disturbances", p.disturbances);
  v("controller", p.controller);
  v("sensors", p.sensors);
  v("estimation", p.estimation);
  v("paper_mode", p.paper_mode);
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
