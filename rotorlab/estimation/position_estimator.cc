#include "rotorlab/estimation/position_estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rotorlab/estimation/throw_if_invalid.h"

namespace rotorlab {
namespace {

// Tolerance for a fix time when no step has been taken yet.
constexpr double kInitialTimeTolerance_s = 1e-9;

}  // namespace

PositionEstimator::PositionEstimator(const PositionEstimatorParams& params, double t0_s)
    : params_(params) {
  estimation_internal::ThrowIfInvalid("position estimator", params_.Validate());
  q_a_ = params_.accel_noise_intensity();
  q_b_ = params_.estimate_accel_bias
             ? params_.accel_bias_walk_mps2_per_sqrt_s * params_.accel_bias_walk_mps2_per_sqrt_s
             : 0.0;
  Reset(t0_s);
}

void PositionEstimator::Reset(double t0_s) {
  for (Slot& s : slots_) {
    s.t = 0.0;
    s.dt = 0.0;
    s.a_W.setZero();
    for (AxisSlot& a : s.axes) {
      a.x_prior.setZero();
      a.P_prior.setZero();
      a.initialized = false;
      a.num_fixes = 0;
    }
  }
  head_ = 0;
  closed_ = 0;
  slots_[head_].t = t0_s;
  for (int c = 0; c < 3; ++c) {
    x_[c].setZero();
    P_[c].setZero();
    init_[c] = false;
    innovation_[c] = AxisInnovation{};
  }
}

void PositionEstimator::Initialize(const Vec3& p_W, const Vec3& v_W, double t_s) {
  Reset(t_s);
  for (int c = 0; c < 3; ++c) {
    x_[c] = AxisVector(p_W[c], v_W[c], 0.0);
    P_[c] = InitialCovariance(params_.gps_sigma_m[c] * params_.gps_sigma_m[c]);
    init_[c] = true;
    AxisSlot& a = slots_[head_].axes[c];
    a.x_prior = x_[c];
    a.P_prior = P_[c];
    a.initialized = true;
  }
}

PositionEstimator::AxisMatrix PositionEstimator::InitialCovariance(double position_variance) const {
  const double sv = params_.initial_velocity_sigma_mps;
  const double sb = params_.estimate_accel_bias ? params_.initial_accel_bias_sigma_mps2 : 0.0;
  AxisMatrix P = AxisMatrix::Zero();
  P(0, 0) = position_variance;
  P(1, 1) = sv * sv;
  P(2, 2) = sb * sb;
  return P;
}

PositionEstimator::AxisModel PositionEstimator::DiscreteAxisModel(double dt) const {
  const double beta = params_.estimate_accel_bias ? 1.0 : 0.0;
  const double dt2 = dt * dt;
  AxisModel m;
  const double dt3 = dt2 * dt;
  // clang-format off
  m.F << 1.0, dt,  -0.5 * dt2 * beta,
         0.0, 1.0, -dt * beta,
         0.0, 0.0, 1.0;
  m.G << 0.5 * dt2, dt, 0.0;
  m.Q << 0.25 * dt2 * dt2 * q_a_, 0.5 * dt3 * q_a_, 0.0,
         0.5 * dt3 * q_a_,        dt2 * q_a_,       0.0,
         0.0,                     0.0,              q_b_ * dt;
  // clang-format on
  return m;
}

void PositionEstimator::PropagateAxis(AxisVector& x, AxisMatrix& P, double a, double dt) const {
  const AxisModel m = DiscreteAxisModel(dt);
  x = m.F * x + m.G * a;
  const AxisMatrix P_next = m.F * P * m.F.transpose() + m.Q;
  P = 0.5 * (P_next + P_next.transpose());
}

void PositionEstimator::ApplyFix(AxisVector& x, AxisMatrix& P, bool& initialized, const Fix& fix,
                                 AxisInnovation* record, double t_fix) const {
  if (!initialized) {
    x = AxisVector(fix.value, 0.0, 0.0);
    P = InitialCovariance(fix.variance);
    initialized = true;
    return;
  }
  const double S = P(0, 0) + fix.variance;
  const double nu = fix.value - x(0);
  const AxisVector PHt = P.col(0);
  const AxisVector K = PHt / S;
  x += K * nu;
  const AxisMatrix P_next = P - K * PHt.transpose();
  P = 0.5 * (P_next + P_next.transpose());
  if (record != nullptr) {
    record->valid = true;
    record->innovation_m = nu;
    record->variance_m2 = S;
    record->time_s = t_fix;
  }
}

void PositionEstimator::Predict(const Vec3& a_W, double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw std::invalid_argument("PositionEstimator::Predict: dt_s must be finite and > 0");
  }
  Slot& open = slots_[head_];
  open.a_W = a_W;
  open.dt = dt_s;
  const double t_next = open.t + dt_s;
  for (int c = 0; c < 3; ++c) {
    if (init_[c]) PropagateAxis(x_[c], P_[c], a_W[c], dt_s);
  }
  head_ = (head_ + 1) % kSlots;
  closed_ = std::min(closed_ + 1, kPositionHistorySteps);
  Slot& next = slots_[head_];
  next.t = t_next;
  next.dt = 0.0;
  next.a_W.setZero();
  for (int c = 0; c < 3; ++c) {
    AxisSlot& a = next.axes[c];
    a.x_prior = x_[c];
    a.P_prior = P_[c];
    a.initialized = init_[c];
    a.num_fixes = 0;
  }
}

FixStatus PositionEstimator::FindStep(double t_meas_s, int& age) const {
  const double head_tolerance =
      closed_ > 0 ? kFixTimeToleranceSteps * slots_[SlotIndex(1)].dt : kInitialTimeTolerance_s;
  if (t_meas_s > time() + head_tolerance) return FixStatus::kInFuture;
  for (int k = 0; k <= closed_; ++k) {
    const Slot& s = slots_[SlotIndex(k)];
    const double tolerance = k == 0 ? head_tolerance : kFixTimeToleranceSteps * s.dt;
    if (t_meas_s >= s.t - tolerance) {
      age = k;
      return FixStatus::kApplied;
    }
  }
  return FixStatus::kTooOld;  // also NaN
}

void PositionEstimator::Replay(int axis, int age, int record_fix) {
  const AxisSlot& start = slots_[SlotIndex(age)].axes[axis];
  AxisVector x = start.x_prior;
  AxisMatrix P = start.P_prior;
  bool initialized = start.initialized;
  for (int k = age;; --k) {
    Slot& s = slots_[SlotIndex(k)];
    AxisSlot& a = s.axes[axis];
    a.x_prior = x;
    a.P_prior = P;
    a.initialized = initialized;
    for (int i = 0; i < a.num_fixes; ++i) {
      AxisInnovation* record = (k == age && i == record_fix) ? &innovation_[axis] : nullptr;
      ApplyFix(x, P, initialized, a.fixes[i], record, s.t);
    }
    if (k == 0) break;
    if (initialized) PropagateAxis(x, P, s.a_W[axis], s.dt);
  }
  x_[axis] = x;
  P_[axis] = P;
  init_[axis] = initialized;
}

FixStatus PositionEstimator::CorrectAxis(int axis, double p_meas, double sigma_m, double t_meas_s) {
  if (axis < 0 || axis > 2 || !std::isfinite(p_meas) || !(sigma_m > 0.0) ||
      !std::isfinite(sigma_m)) {
    return FixStatus::kInvalid;
  }
  int age = 0;
  const FixStatus found = FindStep(t_meas_s, age);
  if (found != FixStatus::kApplied) return found;
  AxisSlot& a = slots_[SlotIndex(age)].axes[axis];
  if (a.num_fixes >= kMaxFixesPerAxisStep) return FixStatus::kTooManyFixes;
  a.fixes[a.num_fixes] = Fix{p_meas, sigma_m * sigma_m};
  ++a.num_fixes;
  Replay(axis, age, a.num_fixes - 1);
  return FixStatus::kApplied;
}

FixStatus PositionEstimator::CorrectPosition(const Vec3& p_meas_W, const Vec3& sigma_m,
                                             double t_meas_s) {
  // All three axes or none: check everything before changing anything.
  for (int c = 0; c < 3; ++c) {
    if (!std::isfinite(p_meas_W[c]) || !(sigma_m[c] > 0.0) || !std::isfinite(sigma_m[c])) {
      return FixStatus::kInvalid;
    }
  }
  int age = 0;
  const FixStatus found = FindStep(t_meas_s, age);
  if (found != FixStatus::kApplied) return found;
  for (int c = 0; c < 3; ++c) {
    if (slots_[SlotIndex(age)].axes[c].num_fixes >= kMaxFixesPerAxisStep) {
      return FixStatus::kTooManyFixes;
    }
  }
  for (int c = 0; c < 3; ++c) CorrectAxis(c, p_meas_W[c], sigma_m[c], t_meas_s);
  return FixStatus::kApplied;
}

FixStatus PositionEstimator::CorrectPosition(const Vec3& p_meas_W, double t_meas_s) {
  return CorrectPosition(p_meas_W, params_.gps_sigma_m, t_meas_s);
}

FixStatus PositionEstimator::CorrectAltitude(double z_meas_W, double sigma_m, double t_meas_s) {
  return CorrectAxis(2, z_meas_W, sigma_m, t_meas_s);
}

FixStatus PositionEstimator::CorrectAltitude(double z_meas_W, double t_meas_s) {
  return CorrectAxis(2, z_meas_W, params_.altimeter_sigma_m, t_meas_s);
}

std::optional<PositionEstimate> PositionEstimator::estimate() const {
  if (!initialized()) return std::nullopt;
  return PositionEstimate{p_W(), v_W(), sigma_p_m(), accel_bias_W()};
}

Vec3 PositionEstimator::sigma_p_m() const {
  return Vec3(std::sqrt(P_[0](0, 0)), std::sqrt(P_[1](0, 0)), std::sqrt(P_[2](0, 0)));
}

Vec3 PositionEstimator::last_nis() const {
  return Vec3(innovation_[0].nis(), innovation_[1].nis(), innovation_[2].nis());
}

}  // namespace rotorlab
