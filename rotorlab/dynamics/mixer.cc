#include "rotorlab/dynamics/mixer.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace rotorlab {
namespace {

// A squared speed this close to a limit (relative to w_max) counts as on the limit, not beyond it,
// so a command that puts a rotor exactly at F_min or F_max is not reported as saturated because of
// rounding in M^-1.
constexpr double kSaturationRelTol = 1e-12;

}  // namespace

Mixer::Mixer(const QuadrotorParams& params)
    : kt_(params.thrust_coeff),
      kd_(params.drag_coeff),
      arm_(params.arm_length_m),
      w_min_(params.min_rotor_thrust_N / params.thrust_coeff),
      w_max_(params.max_rotor_thrust_N / params.thrust_coeff),
      paper_geometry_(params.IsPaperGeometry()),
      r_B_(params.RotorPositionsB()),
      directions_(params.rotor_directions),
      inverse_(params.AllocationMatrix().inverse()) {}

Vec4 Mixer::SquaredSpeeds(const Command& command) const {
  if (!paper_geometry_) {
    const Vec4 u(command.thrust_N, command.tau_B.x(), command.tau_B.y(), command.tau_B.z());
    return (inverse_ * u) / kt_;
  }
  // Closed-form inverse of the eq. (15) matrix (spec §2.2), with U2 = tau_x/l and U3 = tau_y/l.
  const double a = command.thrust_N / (4.0 * kt_);
  const double b2 = command.tau_B.x() / (arm_ * 2.0 * kt_);
  const double b3 = command.tau_B.y() / (arm_ * 2.0 * kt_);
  const double c = command.tau_B.z() / (4.0 * kd_);
  return {a - b3 - c, a - b2 + c, a + b3 - c, a + b2 + c};
}

MixerOutput Mixer::Mix(const Command& command) const {
  const Vec4 w = SquaredSpeeds(command);
  const double tol = kSaturationRelTol * w_max_;
  MixerOutput out;
  Vec4 w_clipped;
  for (int i = 0; i < 4; ++i) {
    // NaN fails both comparisons below and would pass through: treat it as saturated at w_min.
    if (!(w[i] >= w_min_ - tol && w[i] <= w_max_ + tol)) out.saturated = true;
    w_clipped[i] = std::isnan(w[i]) ? w_min_ : std::clamp(w[i], w_min_, w_max_);
  }
  out.rotor_speed_cmd = w_clipped.cwiseSqrt();
  out.rotor_thrust_N = kt_ * w_clipped;
  out.achieved = Forward(out.rotor_speed_cmd);
  return out;
}

Command Mixer::Forward(const Vec4& rotor_speed, const Vec4& effectiveness) const {
  const Vec4 w = effectiveness.cwiseProduct(rotor_speed.cwiseAbs2());
  const Vec4 f = kt_ * w;
  Command out;
  out.thrust_N = f.sum();
  if (paper_geometry_) {
    out.tau_B = {arm_ * (f[3] - f[1]), arm_ * (f[2] - f[0]), kd_ * (-w[0] + w[1] - w[2] + w[3])};
  } else {
    out.tau_B = {r_B_.col(1).dot(f), -r_B_.col(0).dot(f), kd_ * directions_.dot(w)};
  }
  return out;
}

}  // namespace rotorlab
