#pragma once
// The six-channel disturbance observer of the controller (spec §10, §11.2): one estimate per
// control channel in the channel's own units, the ChannelDisturbance that goes into
// ControlInput::dhat (translational m/s² in the world frame, rotational rad/s²).
//
//   kind = eso (variant A)           x, y, z and φ, θ, ψ: LinearEso each
//   kind = acceleration (variant B)  x, y, z: AccelerationObserver;  φ, θ, ψ: LinearEso
//   kind = none                      d̂ = 0, updates do nothing
//
// Channel models (spec §7.1, §10.1), with Û the applied inputs from the controller-side motor
// model of the previous inner tick:
//   position  y = p̂_c (PE output),  f = 0,  u^mod = [(Û1/m) R(η̂) e3]_c − g δ_cz,  ω_o at the outer
//   rate variant B d_raw = R(η̂) (f̃_B − (Û1/m) e3), low-passed at ω_f (acceleration_observer.h)
//   attitude  y = η̂_c,  f_c = (a1 θ̇ψ̇, a2 φ̇ψ̇, a3 φ̇θ̇),  u^mod_c = b_c Û_{c+1},  ω_o at the inner rate
// The yaw ESO wraps its output error (linear_eso.h), so ψ̂ may jump by 2π.
// Each group initialises itself on its first update after construction or Reset() (z1 = y, z2 =
// z3 = 0), then updates from that same call on: with the PE, the first position update comes after
// the first GPS fix. The estimate rate ḋ̂ (β3 e_o for an ESO, ω_f (d_raw − d̂) for variant B) is
// the §11.3 adaptation signal. Update methods allocate nothing.

#include <array>
#include <optional>

#include "rotorlab/core/types.h"
#include "rotorlab/estimation/acceleration_observer.h"
#include "rotorlab/estimation/estimation_params.h"
#include "rotorlab/estimation/linear_eso.h"

namespace rotorlab {

// What the position channels need on an outer tick.
struct PositionObserverInput {
  Vec3 p_hat_W = Vec3::Zero();     // y of the position ESOs: PE output [m]
  Vec3 euler_hat = Vec3::Zero();   // η̂ [rad]
  double thrust_accel_mps2 = 0.0;  // Û1/m: applied collective thrust per unit (model) mass
  Vec3 f_B = Vec3::Zero();         // accelerometer specific force [m/s², body]; variant B only
};

class DisturbanceObserverBank {
 public:
  // Throws std::invalid_argument if params.Validate() or ValidateObserverRates(params, outer_dt_s,
  // inner_dt_s) reports a problem, or gravity is not finite. The periods are the steps the updates
  // will be called with (used for the ω_o·h check and the ZOH matrices).
  DisturbanceObserverBank(const ObserverParams& params, double outer_dt_s, double inner_dt_s,
                          double gravity_mps2 = 9.81);

  // d̂ = 0 and both groups uninitialised.
  void Reset();
  // Explicit initialisation of one group: z = (y, 0, 0), d̂ = 0.
  void ResetPosition(const Vec3& p_hat_W);
  void ResetAttitude(const Vec3& euler_hat);

  // One outer-loop step of length h.
  void UpdatePosition(const PositionObserverInput& input, double h);
  // One inner-loop step of length h: euler_hat = η̂ [rad], f_att the known dynamics f_c [rad/s²],
  // u_mod_att = (b_φ Û2, b_θ Û3, b_ψ Û4) [rad/s²].
  void UpdateAttitude(const Vec3& euler_hat, const Vec3& f_att, const Vec3& u_mod_att, double h);

  const ChannelDisturbance& estimate() const { return d_hat_; }
  const ChannelDisturbance& estimate_rate() const { return d_hat_rate_; }
  // δ̂_c, the tracking-lag bound on |d − d̂| that the current estimate rate implies (spec §10.4,
  // §11.3): 3|ḋ̂_c|/ω_o for an ESO channel (the ramp lag of (s + ω_o)³) and |ḋ̂_c|/ω_f for a
  // variant-B channel (first-order ramp lag); 0 without an observer.
  ChannelDisturbance ErrorBound() const;
  ObserverKind kind() const { return params_.kind; }
  const ObserverParams& params() const { return params_; }
  bool position_initialized() const { return position_initialized_; }
  bool attitude_initialized() const { return attitude_initialized_; }

  // The channel observers (empty where the kind does not use one); axis 0..2 = x, y, z / φ, θ, ψ.
  const std::optional<LinearEso>& position_eso(int axis) const { return position_eso_[axis]; }
  const std::optional<LinearEso>& attitude_eso(int axis) const { return attitude_eso_[axis]; }
  const std::optional<AccelerationObserver>& acceleration_observer() const { return acceleration_; }

 private:
  ObserverParams params_;
  double gravity_mps2_;
  std::array<std::optional<LinearEso>, 3> position_eso_;
  std::array<std::optional<LinearEso>, 3> attitude_eso_;
  std::optional<AccelerationObserver> acceleration_;
  bool position_initialized_ = false;
  bool attitude_initialized_ = false;
  ChannelDisturbance d_hat_;
  ChannelDisturbance d_hat_rate_;
};

}  // namespace rotorlab
