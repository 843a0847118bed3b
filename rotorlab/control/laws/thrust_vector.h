#pragma once
// The outer-loop output of the thrust-vector baselines (pid, pd): a desired specific force
// f = a_cmd + g e3 [m/s², world frame, z up] limited for tilt and thrust, and the attitude that
// points the thrust axis along it. Pure functions: no state, no allocation, no I/O.

#include <algorithm>
#include <cmath>

#include "rotorlab/core/types.h"

namespace rotorlab::laws {

// f limited in this order (PX4's mc_pos_control):
//   f_z into [f_min, f_max];  |f_xy| ≤ f_z tan(max_tilt_rad);  |f_xy| ≤ √(f_max² − f_z²)
// (vertical priority: the horizontal part is shortened, its direction kept). f_max = +∞ leaves
// only the floor and the tilt cap (pd). vertical_at_min/max say which bound clamped f_z.
struct LimitedThrust {
  Vec3 f = Vec3::Zero();
  bool vertical_at_min = false;
  bool vertical_at_max = false;
};
// Inline: it runs on every outer tick of pd and pid, and the call cost pd 2 % of an update.
inline LimitedThrust LimitThrustVector(const Vec3& f, double max_tilt_rad, double f_min,
                                       double f_max) {
  LimitedThrust out;
  out.f = f;
  if (out.f.z() < f_min) {
    out.f.z() = f_min;
    out.vertical_at_min = true;
  } else if (out.f.z() > f_max) {
    out.f.z() = f_max;
    out.vertical_at_max = true;
  }
  const double horizontal = out.f.head<2>().norm();
  const double by_tilt = out.f.z() * std::tan(max_tilt_rad);
  const double by_magnitude =
      std::isinf(f_max) ? f_max : std::sqrt(std::max(0.0, f_max * f_max - out.f.z() * out.f.z()));
  const double max_horizontal = std::min(by_tilt, by_magnitude);
  if (horizontal > max_horizontal) out.f.head<2>() *= max_horizontal / horizontal;
  return out;
}

// Desired ZYX Euler angles (φ, θ, ψ) [rad] whose thrust axis R e3 is along f_W (|f| > 0, f not
// horizontal) and whose ZYX yaw is `yaw` exactly. A force along +x at yaw 0 gives θ > 0, along
// +y gives φ < 0.
Vec3 AttitudeFromThrustDirection(const Vec3& f_W, double yaw);

}  // namespace rotorlab::laws
