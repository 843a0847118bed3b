#pragma once
// Parameters of the position estimator (spec §9) and of the disturbance observers (spec §10, §16.1
// defaults). Keys in ValidationIssue are the field names; vector entries are "name[i]". The enum
// name tables are the strings a scenario file uses (the config layer maps them).

#include <array>
#include <optional>
#include <string_view>
#include <utility>

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

// Where the PE's world-frame acceleration input comes from (spec §9, Fig. 10). The estimator only
// consumes a_W; this tells the caller which helper of acceleration.h builds it.
//   kAccelerometer  a_W = R(η̂) f̃_B − g e3                 (WorldAccelerationFromImu)
//   kModel          a_W = (Û1/m) R(η̂) e3 − g e3 + d̂       (ModelBasedAcceleration)
enum class AccelerationInput { kAccelerometer, kModel };

inline constexpr std::array<std::pair<std::string_view, AccelerationInput>, 2>
    kAccelerationInputNames{{
        {"accelerometer", AccelerationInput::kAccelerometer},
        {"model", AccelerationInput::kModel},
    }};

// Which disturbance observer runs (spec §10).
//   kNone          no observer: d̂ = 0 in every channel
//   kEso           variant A: a linear ESO on all six channels (default of the spec)
//   kAcceleration  variant B on x, y, z (accelerometer-based, §10.2) and the ESO on φ, θ, ψ
enum class ObserverKind { kNone, kEso, kAcceleration };

inline constexpr std::array<std::pair<std::string_view, ObserverKind>, 3> kObserverKindNames{{
    {"none", ObserverKind::kNone},
    {"eso", ObserverKind::kEso},
    {"acceleration", ObserverKind::kAcceleration},
}};

// How the ESO's continuous dynamics are discretised (spec §10.1).
//   kEuler  forward Euler at the loop rate; needs ω_o·h ≤ 0.1
//   kZoh    exact for inputs held over the step: z+ = e^{Hh} z + ∫₀ʰ e^{Hs} ds [L e2] (y, f+u)
enum class EsoDiscretisation { kEuler, kZoh };

inline constexpr std::array<std::pair<std::string_view, EsoDiscretisation>, 2>
    kEsoDiscretisationNames{{
        {"euler", EsoDiscretisation::kEuler},
        {"zoh", EsoDiscretisation::kZoh},
    }};

std::string_view AccelerationInputName(AccelerationInput value);
std::string_view ObserverKindName(ObserverKind value);
std::string_view EsoDiscretisationName(EsoDiscretisation value);
std::optional<AccelerationInput> ParseAccelerationInput(std::string_view name);
std::optional<ObserverKind> ParseObserverKind(std::string_view name);
std::optional<EsoDiscretisation> ParseEsoDiscretisation(std::string_view name);

// Position estimator (spec §9): per world axis a Kalman filter on (p, v[, b]).
//   q_a = (accel_noise_scale · accel_sigma_mps2)², the white-acceleration intensity of the
//   process noise (the factor 2 covers attitude-error leakage into R(η̂) f̃_B).
// The optional third state b is an additive bias on the world-frame acceleration input (an
// accelerometer bias seen through R(η̂), or with the model input the mean model error), modelled as
// a random walk of intensity accel_bias_walk_mps2_per_sqrt_s².
struct PositionEstimatorParams {
  AccelerationInput input = AccelerationInput::kAccelerometer;
  double accel_sigma_mps2 = 0.05;           // σ_a of the accelerometer
  double accel_noise_scale = 2.0;           // q_a = (scale σ_a)²
  Vec3 gps_sigma_m{0.10, 0.10, 0.15};       // σ_gps per axis, used by CorrectPosition(p, t)
  double altimeter_sigma_m = 0.02;          // LiDAR σ, used by CorrectAltitude(z, t)
  double initial_velocity_sigma_mps = 0.1;  // P22 at the first fix = σ²
  bool estimate_accel_bias = false;
  double initial_accel_bias_sigma_mps2 = 0.1;      // P33 at the first fix (bias state only)
  double accel_bias_walk_mps2_per_sqrt_s = 0.002;  // bias random walk (bias state only)
  static void Declare(ParamDeclaration<PositionEstimatorParams>& d);
  ValidationIssues Validate() const;

  double accel_noise_intensity() const {  // q_a [m²/s⁴]
    const double s = accel_noise_scale * accel_sigma_mps2;
    return s * s;
  }
};

// Disturbance observers (spec §10, defaults §16.1). The bandwidths are the ESO's ω_o: the error
// dynamics have characteristic polynomial (s + ω_o)³.
struct ObserverParams {
  ObserverKind kind = ObserverKind::kEso;
  double position_bandwidth_radps = 4.0;   // ω_o of x, y, z (outer loop rate)
  double attitude_bandwidth_radps = 30.0;  // ω_o of φ, θ, ψ (inner loop rate)
  double accel_filter_radps = 5.0;         // ω_f of variant B's low-pass
  EsoDiscretisation discretisation = EsoDiscretisation::kEuler;
  static void Declare(ParamDeclaration<ObserverParams>& d);
  // Values in range; does not know the loop periods (see ValidateObserverRates).
  ValidationIssues Validate() const;
};

// The declarations of ObserverParams' settings (all but `kind`) on the struct P that holds them,
// reached through `settings` (P& -> ObserverParams&): the scenario's observer section declares the
// same keys with its own `kind`.
template <class P, class Settings>
void DeclareObserverSettings(ParamDeclaration<P>& d, Settings settings) {
  d.Field("position_bandwidth_radps",
          [settings](P& p) -> double& { return settings(p).position_bandwidth_radps; })
      .Unit("rad/s")
      .Positive()
      .Note("with `euler`: ω_o / `outer_hz` ≤ 0.1")
      .Doc("ω_o of x, y, z");
  d.Field("attitude_bandwidth_radps",
          [settings](P& p) -> double& { return settings(p).attitude_bandwidth_radps; })
      .Unit("rad/s")
      .Positive()
      .Note("with `euler`: ω_o / `inner_hz` ≤ 0.1")
      .Doc("ω_o of φ, θ, ψ");
  d.Field("accel_filter_radps",
          [settings](P& p) -> double& { return settings(p).accel_filter_radps; })
      .Unit("rad/s")
      .Positive()
      .Doc("ω_f of variant B's low-pass");
  d.Field(
       "discretisation",
       [settings](P& p) -> EsoDiscretisation& { return settings(p).discretisation; },
       kEsoDiscretisationNames)
      .Doc("forward Euler (the default, docs/model.md §10.1) or exact zero-order hold");
}

// The step-size conditions that need the loop periods: both periods > 0 and, for Euler, ω_o·h ≤ 0.1
// in each loop (spec §10.1). Issues are keyed by the bandwidth field that is too high.
ValidationIssues ValidateObserverRates(const ObserverParams& params, double outer_dt_s,
                                       double inner_dt_s);

// Largest ω_o·h accepted for the forward-Euler ESO (spec §10.1).
inline constexpr double kMaxEulerBandwidthStep = 0.1;

}  // namespace rotorlab
