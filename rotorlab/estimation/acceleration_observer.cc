#include "rotorlab/estimation/acceleration_observer.h"

#include <cmath>

#include "rotorlab/core/rotation.h"
#include "rotorlab/estimation/throw_if_invalid.h"

namespace rotorlab {

ValidationIssues AccelerationObserverParams::Validate() const {
  ValidationIssues out;
  CheckPositive(out, "filter_radps", filter_radps);
  return out;
}

AccelerationObserver::AccelerationObserver(const AccelerationObserverParams& params)
    : params_(params) {
  estimation_internal::ThrowIfInvalid("acceleration observer", params_.Validate());
}

void AccelerationObserver::Reset() {
  d_hat_W_.setZero();
  d_hat_rate_W_.setZero();
  d_raw_W_.setZero();
}

Vec3 AccelerationObserver::RawDisturbance(const Vec3& euler_hat, const Vec3& f_B,
                                          double thrust_accel_mps2) {
  Vec3 f_minus_thrust = f_B;
  f_minus_thrust.z() -= thrust_accel_mps2;
  return RotationZYX(euler_hat) * f_minus_thrust;
}

void AccelerationObserver::Update(const Vec3& euler_hat, const Vec3& f_B, double thrust_accel_mps2,
                                  double h) {
  UpdateRaw(RawDisturbance(euler_hat, f_B, thrust_accel_mps2), h);
}

void AccelerationObserver::UpdateRaw(const Vec3& d_raw_W, double h) {
  if (h != alpha_h_) {
    alpha_ = -std::expm1(-params_.filter_radps * h);
    alpha_h_ = h;
  }
  d_raw_W_ = d_raw_W;
  d_hat_W_ += alpha_ * (d_raw_W - d_hat_W_);
  d_hat_rate_W_ = params_.filter_radps * (d_raw_W - d_hat_W_);
}

}  // namespace rotorlab
