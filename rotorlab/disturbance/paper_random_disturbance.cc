#include "rotorlab/disturbance/paper_random_disturbance.h"

#include <fmt/format.h>

#include <cmath>

#include "rotorlab/disturbance/event_time.h"

namespace rotorlab {

PaperRandomDisturbance::PaperRandomDisturbance(const PaperRandomParams& params,
                                               const QuadrotorParams& plant, int index)
    : params_(params),
      mass_kg_(plant.mass_kg),
      yaw_inertia_kgm2_(plant.inertia_kgm2.z()),
      stream_name_(fmt::format("disturbance/{}/paper_random", index)) {}

void PaperRandomDisturbance::DoReset(std::uint64_t scenario_seed) {
  rng_.Seed(DeriveStreamSeed(scenario_seed, stream_name_));
  draws_ = 0;
  held_.setZero();
  filtered_.setZero();
}

void PaperRandomDisturbance::DoApply(double t, double dt, const StateVector& /*x*/,
                                     ExternalEffects& effects) {
  if (!AtOrAfter(t, params_.start_s)) return;

  // Sample k is due at t_d + k hold_s; computing the due time from k (not by accumulation) keeps
  // the schedule exact however long the run. A loop, so hold_s < dt still yields one sample per
  // hold and the k-th sample stays the same whatever dt.
  while (AtOrAfter(t, params_.start_s + static_cast<double>(draws_) * params_.hold_s)) {
    for (int c = 0; c < 3; ++c) held_[c] = params_.sigma_mps2 * rng_.Gaussian();
    held_[3] = params_.yaw_sigma_radps2 * rng_.Gaussian();
    ++draws_;
  }

  if (params_.filter_tau_s > 0.0) {
    if (dt != gain_dt_) {
      gain_ = -std::expm1(-dt / params_.filter_tau_s);  // 1 - exp(-dt / tau)
      gain_dt_ = dt;
    }
    filtered_ += gain_ * (held_ - filtered_);
  } else {
    filtered_ = held_;
  }

  effects.force_W += mass_kg_ * (params_.mean_mps2 + filtered_.head<3>());
  effects.torque_B.z() += yaw_inertia_kgm2_ * (params_.yaw_mean_radps2 + filtered_[3]);
}

std::unique_ptr<Disturbance> PaperRandomDisturbance::DoClone() const {
  return std::make_unique<PaperRandomDisturbance>(*this);
}

}  // namespace rotorlab
