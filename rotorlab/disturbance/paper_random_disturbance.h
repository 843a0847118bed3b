#pragma once
// D1 "paper random" disturbance (spec §13, §2.5): from t_d = start_s,
//   a_c(t) = mu_c + n_f,c(t),   F_ext,W = m a,   tau_ext,z = J_psi (mu_psi + n_f,psi(t)),
// c = x, y, z (world frame, m/s^2) and psi (rad/s^2). m and J_psi are the plant's nominal airframe
// values (a payload's mass is not included). Noise: every hold_s from onset a fresh held sample
// n_c ~ N(0, sigma^2) (zero-order hold, Simulink "Random Number" style), passed through the
// first-order lag tau dn_f/dt = n - n_f, discretised exactly for a held input:
//   n_f <- n_f + (1 - exp(-dt/tau)) (n - n_f)   (tau = 0: n_f = n, no filter),
// starting from n_f = 0 at onset. The value applied over [t_n, t_n + dt) is n_f after this update,
// so tau -> 0 tends to the unfiltered held noise (at the cost of a one-step lead, 1 ms by default).
//
// Determinism: the stream is DeriveStreamSeed(scenario_seed, "disturbance/<index>/paper_random").
// Each hold draws four Gaussians, x, y, z then psi, whether or not yaw is enabled, so the sequence
// depends only on t (never on the state) and enabling yaw leaves the x, y, z force unchanged. The
// k-th sample (k = 0, 1, ...) is taken on the first step with t_n >= t_d + k hold_s (event_time.h).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "rotorlab/core/rng.h"
#include "rotorlab/core/types.h"
#include "rotorlab/disturbance/disturbance.h"

namespace rotorlab {

class PaperRandomDisturbance final : public Disturbance {
 public:
  PaperRandomDisturbance(const PaperRandomParams& params, const QuadrotorParams& plant, int index);

  const PaperRandomParams& params() const { return params_; }
  // The current filtered noise (n_f,x, n_f,y, n_f,z, n_f,psi), for tests and logging.
  const Vec4& filtered_noise() const { return filtered_; }

 private:
  void DoApply(double t, double dt, const StateVector& x, ExternalEffects& effects) override;
  void DoReset(std::uint64_t scenario_seed) override;
  std::string_view DoName() const override { return "paper_random"; }
  std::unique_ptr<Disturbance> DoClone() const override;

  PaperRandomParams params_;
  double mass_kg_;
  double yaw_inertia_kgm2_;
  std::string stream_name_;
  Rng rng_;
  long long draws_ = 0;       // held samples taken since onset
  Vec4 held_ = Vec4::Zero();  // current held sample n (x, y, z, psi)
  Vec4 filtered_ = Vec4::Zero();
  // 1 - exp(-dt/tau) for the dt it was computed for: dt is the same on every step of a run, and
  // expm1 on every step was a visible part of the step's cost.
  double gain_dt_ = -1.0;
  double gain_ = 0.0;
};

}  // namespace rotorlab
