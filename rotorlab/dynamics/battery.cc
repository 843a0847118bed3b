#include "rotorlab/dynamics/battery.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace rotorlab {

ValidationIssues BatteryParams::Validate() const {
  ValidationIssues out;
  if (cell_count < 1 || cell_count > 100) {
    out.push_back({"cell_count", fmt::format("{}", cell_count), "must be in [1, 100]"});
  }
  CheckInterval(out, "capacity_mAh", capacity_mAh, {0.0, 1e7, true, false});
  CheckInterval(out, "internal_resistance_ohm", internal_resistance_ohm, {0.0, 100.0});
  CheckInterval(out, "initial_soc", initial_soc, {0.0, 1.0, true, false});
  CheckInterval(out, "efficiency", efficiency, {0.0, 1.0, true, false});
  bool ok = true;
  for (int i = 0; i < 11; ++i) {
    ok &= CheckInterval(out, fmt::format("ocv_per_cell_V[{}]", i), ocv_per_cell_V[i],
                        {0.0, 100.0, true, false});
  }
  if (ok) {
    for (int i = 1; i < 11; ++i) {
      if (!(ocv_per_cell_V[i] >= ocv_per_cell_V[i - 1])) {
        out.push_back({fmt::format("ocv_per_cell_V[{}]", i), FormatNumber(ocv_per_cell_V[i]),
                       fmt::format("must not be below ocv_per_cell_V[{}] = {} (the voltage "
                                   "cannot fall as the charge rises)",
                                   i - 1, FormatNumber(ocv_per_cell_V[i - 1]))});
        break;
      }
    }
  }
  return out;
}

Battery::Battery(const BatteryParams& params)
    : params_(params),
      full_voltage_V_(params.cell_count * params.ocv_per_cell_V[10]),
      capacity_C_(params.capacity_mAh * 3.6) {
  Reset();
}

void Battery::Reset() {
  state_ = BatteryState{};
  state_.soc = params_.initial_soc;
  state_.voltage_V = OpenCircuitVoltage(state_.soc);
}

double Battery::OpenCircuitVoltage(double soc) const {
  const double s = std::clamp(soc, 0.0, 1.0) * 10.0;
  const int i = std::min(static_cast<int>(s), 9);
  const double f = s - i;
  const Eigen::Matrix<double, 11, 1>& v = params_.ocv_per_cell_V;
  return params_.cell_count * (v[i] + f * (v[i + 1] - v[i]));
}

void Battery::Load(double shaft_power_W) {
  const double v_oc = OpenCircuitVoltage(state_.soc);
  const double p = std::max(shaft_power_W, 0.0) / params_.efficiency;
  const double r = params_.internal_resistance_ohm;
  const double disc = v_oc * v_oc - 4.0 * r * p;
  if (disc >= 0.0) {
    state_.voltage_V = 0.5 * (v_oc + std::sqrt(disc));
    state_.current_A = state_.voltage_V > 0.0 ? p / state_.voltage_V : 0.0;
  } else {
    state_.voltage_V = 0.5 * v_oc;
    state_.current_A = v_oc / (2.0 * r);
  }
}

bool Battery::Drain(double dt_s) {
  state_.soc -= state_.current_A * dt_s / capacity_C_;
  return state_.soc > 0.0;
}

}  // namespace rotorlab
