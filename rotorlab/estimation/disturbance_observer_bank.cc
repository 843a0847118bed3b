#include "rotorlab/estimation/disturbance_observer_bank.h"

#include <cmath>

#include "rotorlab/estimation/acceleration.h"
#include "rotorlab/estimation/throw_if_invalid.h"

namespace rotorlab {
namespace {

ValidationIssues ValidateBank(const ObserverParams& params, double outer_dt_s, double inner_dt_s,
                              double gravity_mps2) {
  ValidationIssues out = params.Validate();
  const ValidationIssues rates = ValidateObserverRates(params, outer_dt_s, inner_dt_s);
  out.insert(out.end(), rates.begin(), rates.end());
  CheckFinite(out, "gravity_mps2", gravity_mps2);
  return out;
}

}  // namespace

DisturbanceObserverBank::DisturbanceObserverBank(const ObserverParams& params, double outer_dt_s,
                                                 double inner_dt_s, double gravity_mps2)
    : params_(params), gravity_mps2_(gravity_mps2) {
  estimation_internal::ThrowIfInvalid("disturbance observer",
                                      ValidateBank(params, outer_dt_s, inner_dt_s, gravity_mps2));
  if (params_.kind == ObserverKind::kNone) return;
  if (params_.kind == ObserverKind::kEso) {
    for (auto& eso : position_eso_) {
      eso.emplace(LinearEsoParams{params_.position_bandwidth_radps, outer_dt_s,
                                  params_.discretisation, false});
    }
  } else {
    acceleration_.emplace(AccelerationObserverParams{params_.accel_filter_radps});
  }
  for (int c = 0; c < 3; ++c) {
    attitude_eso_[c].emplace(LinearEsoParams{params_.attitude_bandwidth_radps, inner_dt_s,
                                             params_.discretisation, /*wrap_angle=*/c == 2});
  }
}

void DisturbanceObserverBank::Reset() {
  for (auto& eso : position_eso_) {
    if (eso) eso->Reset(0.0);
  }
  for (auto& eso : attitude_eso_) {
    if (eso) eso->Reset(0.0);
  }
  if (acceleration_) acceleration_->Reset();
  position_initialized_ = false;
  attitude_initialized_ = false;
  d_hat_ = ChannelDisturbance{};
  d_hat_rate_ = ChannelDisturbance{};
}

void DisturbanceObserverBank::ResetPosition(const Vec3& p_hat_W) {
  for (int c = 0; c < 3; ++c) {
    if (position_eso_[c]) position_eso_[c]->Reset(p_hat_W[c]);
  }
  if (acceleration_) acceleration_->Reset();
  d_hat_.translational.setZero();
  d_hat_rate_.translational.setZero();
  position_initialized_ = true;
}

void DisturbanceObserverBank::ResetAttitude(const Vec3& euler_hat) {
  for (int c = 0; c < 3; ++c) {
    if (attitude_eso_[c]) attitude_eso_[c]->Reset(euler_hat[c]);
  }
  d_hat_.rotational.setZero();
  d_hat_rate_.rotational.setZero();
  attitude_initialized_ = true;
}

void DisturbanceObserverBank::UpdatePosition(const PositionObserverInput& input, double h) {
  if (params_.kind == ObserverKind::kNone) return;
  if (!position_initialized_) ResetPosition(input.p_hat_W);
  if (acceleration_) {
    acceleration_->Update(input.euler_hat, input.f_B, input.thrust_accel_mps2, h);
    d_hat_.translational = acceleration_->d_hat_W();
    d_hat_rate_.translational = acceleration_->d_hat_rate_W();
    return;
  }
  // (Û1/m) R(η̂) e3 − g e3, with the mass already divided out.
  const Vec3 u_mod_W =
      AppliedAccelerationW(input.thrust_accel_mps2, 1.0, input.euler_hat, gravity_mps2_);
  for (int c = 0; c < 3; ++c) {
    LinearEso& eso = *position_eso_[c];
    eso.Update(input.p_hat_W[c], 0.0, u_mod_W[c], h);
    d_hat_.translational[c] = eso.d_hat();
    d_hat_rate_.translational[c] = eso.d_hat_rate();
  }
}

void DisturbanceObserverBank::UpdateAttitude(const Vec3& euler_hat, const Vec3& f_att,
                                             const Vec3& u_mod_att, double h) {
  if (params_.kind == ObserverKind::kNone) return;
  if (!attitude_initialized_) ResetAttitude(euler_hat);
  for (int c = 0; c < 3; ++c) {
    LinearEso& eso = *attitude_eso_[c];
    eso.Update(euler_hat[c], f_att[c], u_mod_att[c], h);
    d_hat_.rotational[c] = eso.d_hat();
    d_hat_rate_.rotational[c] = eso.d_hat_rate();
  }
}

ChannelDisturbance DisturbanceObserverBank::ErrorBound() const {
  ChannelDisturbance bound;
  if (params_.kind == ObserverKind::kNone) return bound;
  const double position_scale = params_.kind == ObserverKind::kAcceleration
                                    ? 1.0 / params_.accel_filter_radps
                                    : 3.0 / params_.position_bandwidth_radps;
  bound.translational = position_scale * d_hat_rate_.translational.cwiseAbs();
  bound.rotational = (3.0 / params_.attitude_bandwidth_radps) * d_hat_rate_.rotational.cwiseAbs();
  return bound;
}

}  // namespace rotorlab
