// CheckFeasibility (trajectory.h). For perfect tracking the collective thrust vector is
// f = m (a + g e3): its norm is the thrust U1 and its angle from e3 the tilt. Run once before a
// simulation, not per step, so it may allocate (the warning strings).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rotorlab/trajectory/trajectory.h"

namespace rotorlab {
namespace {

// Share of 4 F_max that perfect tracking may use; the rest is left for attitude control.
constexpr double kThrustUsable = 0.9;

double Deg(double rad) {
  return rad * 180.0 / kPi;
}

}  // namespace

FeasibilityReport CheckFeasibility(const Trajectory& trajectory, const QuadrotorParams& airframe,
                                   double horizon_s, double max_tilt_rad, double dt_s) {
  if (!std::isfinite(horizon_s) || horizon_s < 0.0) {
    throw std::invalid_argument(
        fmt::format("CheckFeasibility: horizon_s = {} must be >= 0", FormatNumber(horizon_s)));
  }
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument(
        fmt::format("CheckFeasibility: dt_s = {} must be > 0", FormatNumber(dt_s)));
  }
  if (!std::isfinite(max_tilt_rad) || max_tilt_rad <= 0.0) {
    throw std::invalid_argument(
        fmt::format("CheckFeasibility: max_tilt_rad = {} must be > 0", FormatNumber(max_tilt_rad)));
  }

  const double m = airframe.mass_kg;
  const double g = airframe.gravity_mps2;
  FeasibilityReport report;
  report.max_available_thrust_N = 4.0 * airframe.max_rotor_thrust_N;
  report.max_allowed_tilt_rad = max_tilt_rad;

  double t_thrust = 0.0, t_tilt = 0.0, t_fz = 0.0, t_min_thrust = 0.0;
  double min_fz = std::numeric_limits<double>::infinity();
  double min_thrust = std::numeric_limits<double>::infinity();
  bool non_finite = false;
  double t_non_finite = 0.0;
  // Samples 0, dt, 2 dt, ... and always the horizon itself (the last step may be shorter).
  const auto steps = static_cast<long long>(std::ceil(horizon_s / dt_s - 1e-9));
  for (long long i = 0; i <= steps; ++i) {
    const double t = std::min(static_cast<double>(i) * dt_s, horizon_s);
    const Reference ref = trajectory.Sample(t);
    const Vec3 f = ref.a_W + Vec3(0.0, 0.0, g);
    if (!f.allFinite() || !ref.v_W.allFinite()) {
      if (!non_finite) t_non_finite = t;
      non_finite = true;
      continue;
    }
    const double thrust = m * f.norm();
    const double tilt = std::atan2(std::hypot(f.x(), f.y()), f.z());
    if (thrust > report.max_required_thrust_N) {
      report.max_required_thrust_N = thrust;
      t_thrust = t;
    }
    if (tilt > report.max_required_tilt_rad) {
      report.max_required_tilt_rad = tilt;
      t_tilt = t;
    }
    if (f.z() < min_fz) {
      min_fz = f.z();
      t_fz = t;
    }
    if (thrust < min_thrust) {
      min_thrust = thrust;
      t_min_thrust = t;
    }
    report.max_speed_mps = std::max(report.max_speed_mps, ref.v_W.norm());
  }

  const std::string_view name = trajectory.name();
  if (non_finite) {
    report.warnings.push_back(fmt::format(
        "{}: non-finite reference acceleration or velocity at t = {:.2f} s", name, t_non_finite));
  }
  const double usable = kThrustUsable * report.max_available_thrust_N;
  if (report.max_required_thrust_N > usable) {
    report.warnings.push_back(
        fmt::format("{}: thrust m|a + g e3| reaches {:.4g} N at t = {:.2f} s, above {:.0f}% of "
                    "4*F_max = {:.4g} "
                    "N ({:.4g} N; the rest is the attitude-control margin)",
                    name, report.max_required_thrust_N, t_thrust, 100.0 * kThrustUsable,
                    report.max_available_thrust_N, usable));
  }
  if (report.max_required_tilt_rad > max_tilt_rad) {
    report.warnings.push_back(fmt::format(
        "{}: tilt of a + g e3 from vertical reaches {:.1f} deg ({:.3f} rad) at t = {:.2f} s, above "
        "the allowed {:.1f} deg ({:.3f} rad)",
        name, Deg(report.max_required_tilt_rad), report.max_required_tilt_rad, t_tilt,
        Deg(max_tilt_rad), max_tilt_rad));
  }
  if (min_fz <= 0.0) {
    report.warnings.push_back(fmt::format(
        "{}: vertical component a_z + g reaches {:.4g} m/s^2 at t = {:.2f} s; following it needs "
        "zero or negative thrust",
        name, min_fz, t_fz));
  }
  const double min_available = 4.0 * airframe.min_rotor_thrust_N;
  if (min_thrust < min_available) {
    report.warnings.push_back(fmt::format(
        "{}: thrust m|a + g e3| drops to {:.4g} N at t = {:.2f} s, below 4*F_min = {:.4g} N", name,
        min_thrust, t_min_thrust, min_available));
  }
  return report;
}

}  // namespace rotorlab
