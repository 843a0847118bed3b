#pragma once
// Acceleration-based disturbance observer, variant B (spec §10.2, the paper's Fig. 11,
// "Tomić 2014"-style), translational channels only. The accelerometer measures the total specific
// force, the motor model gives the applied thrust, and their difference is the disturbance:
//   d_raw = R(η̂) f̃_B − g e3 − [(Û1/m) R(η̂) e3 − g e3] = R(η̂) (f̃_B − (Û1/m) e3)   [m/s², world]
// Gravity cancels exactly (the "gravity reduction" block). The estimate is d_raw through a
// first-order low-pass of bandwidth ω_f, discretised exactly for d_raw held over the step:
//   d̂+ = d̂ + α (d_raw − d̂),  α = 1 − e^{−ω_f h}
// so a step of size d gives d̂(t_k) = d (1 − e^{−ω_f t_k}) at the samples (90% at ln 10/ω_f).
// Update() allocates nothing.

#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

struct AccelerationObserverParams {
  double filter_radps = 5.0;  // ω_f
  ValidationIssues Validate() const;
};

class AccelerationObserver {
 public:
  // Throws std::invalid_argument if params.Validate() reports a problem. d̂ = 0.
  explicit AccelerationObserver(const AccelerationObserverParams& params);

  // d̂ = 0.
  void Reset();

  // euler_hat η̂ [rad], f_B the accelerometer's specific force [m/s², body], thrust_accel_mps2 =
  // Û1/m.
  void Update(const Vec3& euler_hat, const Vec3& f_B, double thrust_accel_mps2, double h);
  // The filter alone, for a d_raw computed elsewhere.
  void UpdateRaw(const Vec3& d_raw_W, double h);

  const Vec3& d_hat_W() const { return d_hat_W_; }
  // ω_f (d_raw − d̂) after the last update: the filter's output rate [m/s³].
  const Vec3& d_hat_rate_W() const { return d_hat_rate_W_; }
  const Vec3& d_raw_W() const { return d_raw_W_; }
  const AccelerationObserverParams& params() const { return params_; }

  // R(η̂) (f̃_B − (Û1/m) e3).
  static Vec3 RawDisturbance(const Vec3& euler_hat, const Vec3& f_B, double thrust_accel_mps2);

 private:
  AccelerationObserverParams params_;
  Vec3 d_hat_W_ = Vec3::Zero();
  Vec3 d_hat_rate_W_ = Vec3::Zero();
  Vec3 d_raw_W_ = Vec3::Zero();
  double alpha_h_ = 0.0;  // the h alpha_ was computed for
  double alpha_ = 0.0;
};

}  // namespace rotorlab
