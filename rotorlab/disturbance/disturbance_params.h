#pragma once
// Parameter sets of the disturbance, fault and uncertainty models (spec §13). Times in s from the
// start of the run; an onset time t means the effect is present on every step with t_n >= t.

#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

// D1 "paper random" (and D1-strong, D1-yaw): a_d,c(t) = H(t - t_d)[mu_c + n_c(t)], F_ext = m a_d.
// n_c is Gaussian N(0, sigma^2) redrawn every hold_s (zero-order hold), then low-passed with time
// constant filter_tau_s (first-order, exact discretisation). The yaw part applies
// tau_ext,z = J_psi (mu_psi + n_psi) with the same hold and filter.
struct PaperRandomParams {
  double start_s = 25.0;
  Vec3 mean_mps2{0.5, -0.4, -0.6};
  double sigma_mps2 = 0.4;
  double hold_s = 0.1;
  double filter_tau_s = 0.3;
  double yaw_mean_radps2 = 0.0;
  double yaw_sigma_radps2 = 0.0;
  static void Declare(ParamDeclaration<PaperRandomParams>& d);
  ValidationIssues Validate() const;
};
PaperRandomParams PaperRandomStrong();  // mu = (1.5, -1.5, -2.0), sigma = 1.0
PaperRandomParams PaperRandomYaw();     // D1 plus mu_psi = 0.2 rad/s^2

enum class TurbulenceModel { kNone, kDryden };
inline constexpr std::array<std::pair<std::string_view, TurbulenceModel>, 2> kTurbulenceModelNames{{
    {"none", TurbulenceModel::kNone},
    {"dryden", TurbulenceModel::kDryden},
}};

// D2 wind: F_w = C_w (v_w - v), C_w = diag(drag_coeff). v_w = mean from start_s, plus a 1-cosine
// gust v_g = (A/2)(1 - cos(2 pi (t - t_g)/T_g)) along gust_direction for t in [t_g, t_g + T_g],
// plus optional Dryden turbulence (MIL-F-8785C low-altitude form, shaping filters driven by white
// noise).
struct WindParams {
  double start_s = 25.0;
  Vec3 mean_wind_mps{3.0, 0.0, 0.0};
  Vec3 drag_coeff_Nspm{0.25, 0.25, 0.35};
  double gust_amplitude_mps = 4.0;
  Vec3 gust_direction{0.0, 1.0, 0.0};  // normalised on use
  double gust_start_s = 40.0;
  double gust_duration_s = 3.0;
  TurbulenceModel turbulence = TurbulenceModel::kNone;
  double turbulence_w20_mps = 7.7;  // wind speed at 6 m (20 ft): 15 kt = "light" in MIL-F-8785C
  static void Declare(ParamDeclaration<WindParams>& d);
  ValidationIssues Validate() const;
};

// A deterministic step in force and torque over [start_s, end_s) (end_s empty: until the end).
// Used for the observers' step responses (spec §14 M7).
struct StepForceParams {
  double start_s = 25.0;
  std::optional<double> end_s;
  Vec3 force_N{0.0, 0.0, 0.0};    // world frame
  Vec3 torque_Nm{0.0, 0.0, 0.0};  // body frame
  static void Declare(ParamDeclaration<StepForceParams>& d);
  ValidationIssues Validate() const;
};

// D3 payload: m_true = m + added_mass_kg from start_s; optional release at release_s.
struct PayloadParams {
  double added_mass_kg = 0.2;
  double start_s = 40.0;
  std::optional<double> release_s;
  static void Declare(ParamDeclaration<PayloadParams>& d);
  ValidationIssues Validate() const;
};

// D4 rotor effectiveness loss: eta_i = effectiveness for rotor i (1..4) from start_s.
struct RotorLossParams {
  int rotor = 1;
  double effectiveness = 0.8;
  double start_s = 50.0;
  static void Declare(ParamDeclaration<RotorLossParams>& d);
  ValidationIssues Validate() const;
};

// D5 parametric mismatch: the controller's model = nominal x (1 + delta). When random_range > 0
// each delta is drawn uniformly from [-random_range, random_range] from the scenario seed instead.
struct ParameterMismatchParams {
  double mass_rel = 0.0;
  double inertia_rel = 0.0;
  double thrust_coeff_rel = 0.0;
  double drag_coeff_rel = 0.0;
  double random_range = 0.0;
  static void Declare(ParamDeclaration<ParameterMismatchParams>& d);
  ValidationIssues Validate() const;
};

// D6 sensor faults.
struct GpsOutageParams {
  double start_s = 50.0;
  double duration_s = 5.0;
  static void Declare(ParamDeclaration<GpsOutageParams>& d);
  ValidationIssues Validate() const;
};
struct AccelBiasStepParams {
  double start_s = 50.0;
  Vec3 bias_mps2{0.2, 0.0, 0.0};  // body frame
  static void Declare(ParamDeclaration<AccelBiasStepParams>& d);
  ValidationIssues Validate() const;
};

}  // namespace rotorlab
