#include "rotorlab/sim/scenario.h"

#include <cmath>
#include <fmt/format.h>

#include "rotorlab/disturbance/disturbance_params.h"

namespace rotorlab {
namespace {

// Number of physics ticks per task tick, or 0 when the ratio is not an integer.
int TicksPer(double fast_hz, double slow_hz) {
  const double ratio = fast_hz / slow_hz;
  const double rounded = std::round(ratio);
  if (rounded < 1.0 || std::abs(ratio - rounded) > 1e-9 * ratio) return 0;
  return static_cast<int>(rounded);
}

void CheckDivides(ValidationIssues& out, std::string_view key, double slow_hz, std::string_view fast_key,
                  double fast_hz) {
  if (TicksPer(fast_hz, slow_hz) == 0) {
    out.push_back({std::string(key), FormatNumber(slow_hz),
                   fmt::format("must divide {} = {} exactly (an integer number of ticks)", fast_key,
                               FormatNumber(fast_hz))});
  }
}

}  // namespace

ValidationIssues RateParams::Validate() const {
  ValidationIssues out;
  bool ok = CheckInterval(out, "physics_hz", physics_hz, {10.0, 100000.0});
  ok &= CheckInterval(out, "inner_hz", inner_hz, {1.0, 100000.0});
  ok &= CheckInterval(out, "outer_hz", outer_hz, {0.1, 100000.0});
  ok &= CheckInterval(out, "gps_hz", gps_hz, {0.01, 100000.0});
  ok &= CheckInterval(out, "log_hz", log_hz, {0.01, 100000.0});
  if (!ok) return out;
  CheckDivides(out, "inner_hz", inner_hz, "physics_hz", physics_hz);
  CheckDivides(out, "outer_hz", outer_hz, "inner_hz", inner_hz);
  CheckDivides(out, "gps_hz", gps_hz, "outer_hz", outer_hz);
  CheckDivides(out, "log_hz", log_hz, "physics_hz", physics_hz);
  return out;
}

int RateParams::inner_every() const { return TicksPer(physics_hz, inner_hz); }
int RateParams::outer_every() const { return TicksPer(physics_hz, outer_hz); }
int RateParams::gps_every() const { return TicksPer(physics_hz, gps_hz); }
int RateParams::log_every() const { return TicksPer(physics_hz, log_hz); }

ValidationIssues InitialConditionParams::Validate() const {
  ValidationIssues out;
  for (int i = 0; i < 3; ++i) {
    CheckInterval(out, fmt::format("position_m[{}]", i), position_m[i], {-1000.0, 1000.0});
    CheckInterval(out, fmt::format("velocity_mps[{}]", i), velocity_mps[i], {-100.0, 100.0});
  }
  CheckInterval(out, "euler_rad[0]", euler_rad[0], {-1.5, 1.5});
  CheckInterval(out, "euler_rad[1]", euler_rad[1], {-1.5, 1.5});
  CheckInterval(out, "euler_rad[2]", euler_rad[2], {-kPi, kPi});
  return out;
}

ValidationIssues ScenarioParams::Validate() const {
  ValidationIssues out;
  if (name.empty()) out.push_back({"name", "\"\"", "must not be empty"});
  CheckInterval(out, "horizon_s", horizon_s, {0.0, 100000.0, true, false});
  AppendWithPrefix(out, "airframe", airframe.Validate());
  AppendWithPrefix(out, "rates", rates.Validate());
  AppendWithPrefix(out, "initial", initial.Validate());
  AppendWithPrefix(out, "trajectory", ValidateTrajectory(trajectory));
  for (std::size_t i = 0; i < disturbances.size(); ++i) {
    AppendWithPrefix(out, fmt::format("disturbances[{}]", i), ValidateDisturbance(disturbances[i]));
  }
  AppendWithPrefix(out, "controller", ValidateController(controller));
  return out;
}

}  // namespace rotorlab
