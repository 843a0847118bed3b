#pragma once
// Position estimator, PE (spec §9, the paper's Fig. 10): GPS at 10 Hz fused with a world-frame
// acceleration at the outer rate. One independent linear Kalman filter per world axis c ∈ {x, y, z}
// with state x_c = (p, v, b): position [m], velocity [m/s] and, when estimate_accel_bias is set, an
// additive bias on the acceleration input [m/s²] (otherwise b ≡ 0 with zero covariance, which is
// exactly the two-state filter of the spec).
//
// Predict over Δ with the input a = a_W,c held constant (exact for piecewise-constant
// acceleration):
//   x⁻ = F x + G a,   F = [[1, Δ, −Δ²/2·β], [0, 1, −Δ·β], [0, 0, 1]],   G = (Δ²/2, Δ, 0)ᵀ
//   P⁻ = F P Fᵀ + q_a [[Δ⁴/4, Δ³/2, 0], [Δ³/2, Δ², 0], [0, 0, 0]] + diag(0, 0, q_b Δ)
// with β = 1 only when the bias state is on, q_a = (accel_noise_scale σ_a)², q_b = bias walk².
// Correct with a position fix z of variance σ² (GPS, or the LiDAR altitude for z), H = [1, 0, 0]:
//   S = H P⁻ Hᵀ + σ²,  K = P⁻Hᵀ/S,  x = x⁻ + K (z − H x⁻),  P = (I − K H) P⁻
// and ν²/S is the normalised innovation squared (NIS) of that fix, χ²(1) when the model holds.
// Initialisation (per axis, at that axis's first fix): p̂ = z, v̂ = 0, b̂ = 0,
// P = diag(σ², σ_v0², σ_b0²). Before it the axis has no estimate (axis_initialized() is false).
//
// Delayed fixes (GPS latency): the filter keeps the last kPositionHistorySteps predict steps in a
// fixed ring buffer, each step with its start time, its prior state and covariance per axis, the
// fixes applied at that time and the input applied over it. A fix measured at t_m < time() is
// attached to the step that starts at t_m (or, if t_m falls inside a step, to the step containing
// it: an approximation of at most one step) and the axis is replayed from there with the stored
// inputs and fixes. The result equals processing every fix at its measurement time, in time order,
// whatever order the fixes arrive in. Nothing is allocated after construction; Predict and the
// Correct* methods allocate nothing (Predict throws std::invalid_argument for dt ≤ 0 or NaN).
//
// The input a_W is computed by the caller (acceleration.h: WorldAccelerationFromImu or
// ModelBasedAcceleration, as PositionEstimatorParams::input says).

#include <Eigen/Core>
#include <array>
#include <optional>

#include "rotorlab/core/types.h"
#include "rotorlab/estimation/acceleration.h"
#include "rotorlab/estimation/estimation_params.h"

namespace rotorlab {

// Predict steps a delayed fix can reach back: 0.64 s at the 100 Hz outer rate.
inline constexpr int kPositionHistorySteps = 64;
// Fixes per axis attached to one step (GPS and altimeter at the same instant need two).
inline constexpr int kMaxFixesPerAxisStep = 4;
// A fix time within this fraction of a step of a step boundary counts as on the boundary.
inline constexpr double kFixTimeToleranceSteps = 1e-3;

enum class FixStatus {
  kApplied,       // used (initialised the axis or updated it)
  kTooOld,        // measured before the oldest step held: dropped
  kInFuture,      // measured after time(): dropped
  kTooManyFixes,  // the step already holds kMaxFixesPerAxisStep fixes on that axis: dropped
  kInvalid,       // non-finite value or non-positive sigma: dropped
};

// The innovation of the most recent update of one axis.
struct AxisInnovation {
  bool valid = false;         // false until the axis has had an update (an initialising fix is not)
  double innovation_m = 0.0;  // ν = z − H x⁻
  double variance_m2 = 0.0;   // S = H P⁻ Hᵀ + σ²
  double time_s = 0.0;        // measurement time of the fix
  double nis() const { return valid ? innovation_m * innovation_m / variance_m2 : 0.0; }
};

struct PositionEstimate {
  Vec3 p_W = Vec3::Zero();           // m
  Vec3 v_W = Vec3::Zero();           // m/s
  Vec3 sigma_p_m = Vec3::Zero();     // √P11 per axis
  Vec3 accel_bias_W = Vec3::Zero();  // m/s² (zero without the bias state)
};

class PositionEstimator {
 public:
  using AxisVector = Eigen::Vector3d;  // (p [m], v [m/s], b [m/s²])
  using AxisMatrix = Eigen::Matrix3d;

  // The discrete model of one axis for a step Δ (F, G, Q above).
  struct AxisModel {
    AxisMatrix F;
    AxisVector G;
    AxisMatrix Q;
  };

  // Throws std::invalid_argument if params.Validate() reports a problem. Starts uninitialised at
  // time t0_s.
  explicit PositionEstimator(const PositionEstimatorParams& params = {}, double t0_s = 0.0);

  // Back to uninitialised at time t0_s; the history is cleared.
  void Reset(double t0_s = 0.0);
  // Clears the history and starts every axis from a known state at time t_s (truth
  // initialisation, tests): P = diag(σ_gps,c², σ_v0², σ_b0²), b̂ = 0.
  void Initialize(const Vec3& p_W, const Vec3& v_W, double t_s);

  // Propagates from time() to time() + dt_s with a_W [m/s², world frame, gravity included] held
  // constant. The input is recorded even before initialisation, so a delayed first fix can be
  // propagated to the present.
  void Predict(const Vec3& a_W, double dt_s);

  // A GPS fix p̃ measured at t_meas_s, with σ = params.gps_sigma_m or the given per-axis σ [m].
  FixStatus CorrectPosition(const Vec3& p_meas_W, double t_meas_s);
  FixStatus CorrectPosition(const Vec3& p_meas_W, const Vec3& sigma_m, double t_meas_s);
  // An altitude fix of z (LiDAR), σ = params.altimeter_sigma_m or the given σ [m].
  FixStatus CorrectAltitude(double z_meas_W, double t_meas_s);
  FixStatus CorrectAltitude(double z_meas_W, double sigma_m, double t_meas_s);
  // One axis (0 = x, 1 = y, 2 = z).
  FixStatus CorrectAxis(int axis, double p_meas, double sigma_m, double t_meas_s);

  bool initialized() const { return init_[0] && init_[1] && init_[2]; }
  bool axis_initialized(int axis) const { return init_[axis]; }
  double time() const { return slots_[head_].t; }

  // Empty until every axis is initialised.
  std::optional<PositionEstimate> estimate() const;
  // Raw accessors: zero on an axis that is not initialised.
  Vec3 p_W() const { return Vec3(x_[0](0), x_[1](0), x_[2](0)); }
  Vec3 v_W() const { return Vec3(x_[0](1), x_[1](1), x_[2](1)); }
  Vec3 accel_bias_W() const { return Vec3(x_[0](2), x_[1](2), x_[2](2)); }
  Vec3 sigma_p_m() const;
  const AxisVector& axis_state(int axis) const { return x_[axis]; }
  const AxisMatrix& axis_covariance(int axis) const { return P_[axis]; }
  const AxisInnovation& last_innovation(int axis) const { return innovation_[axis]; }
  // ν²/S of the last update per axis (0 where none yet).
  Vec3 last_nis() const;
  // Closed predict steps held for delayed fixes (≤ kPositionHistorySteps).
  int history_steps() const { return closed_; }
  const PositionEstimatorParams& params() const { return params_; }

  AxisModel DiscreteAxisModel(double dt_s) const;

 private:
  struct Fix {
    double value = 0.0;
    double variance = 0.0;
  };
  struct AxisSlot {
    AxisVector x_prior = AxisVector::Zero();  // before this step's fixes
    AxisMatrix P_prior = AxisMatrix::Zero();
    bool initialized = false;
    int num_fixes = 0;
    std::array<Fix, kMaxFixesPerAxisStep> fixes{};
  };
  // One predict step: starts at t with the prior per axis, takes its fixes, then a_W over dt. The
  // head slot (the present) has no input yet.
  struct Slot {
    double t = 0.0;
    double dt = 0.0;
    Vec3 a_W = Vec3::Zero();
    std::array<AxisSlot, 3> axes{};
  };
  static constexpr int kSlots = kPositionHistorySteps + 1;

  int SlotIndex(int age) const { return (head_ - age + kSlots) % kSlots; }
  // Age (0 = head) of the step a fix measured at t_meas_s belongs to, or the reason it has none.
  FixStatus FindStep(double t_meas_s, int& age) const;
  // Re-runs one axis from the step `age` to the present; records the innovation of fix
  // `record_fix` of that step.
  void Replay(int axis, int age, int record_fix);
  void ApplyFix(AxisVector& x, AxisMatrix& P, bool& initialized, const Fix& fix,
                AxisInnovation* record, double t_fix) const;
  void PropagateAxis(AxisVector& x, AxisMatrix& P, double a, double dt) const;
  AxisMatrix InitialCovariance(double position_variance) const;

  PositionEstimatorParams params_;
  double q_a_;  // m²/s⁴
  double q_b_;  // m²/s⁵
  std::array<Slot, kSlots> slots_{};
  int head_ = 0;
  int closed_ = 0;
  std::array<AxisVector, 3> x_{};
  std::array<AxisMatrix, 3> P_{};
  std::array<bool, 3> init_{};
  std::array<AxisInnovation, 3> innovation_{};
};

}  // namespace rotorlab
