#include "rotorlab/dynamics/battery.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace rotorlab {

void BatteryParams::Declare(ParamDeclaration<BatteryParams>& d) {
  using P = BatteryParams;
  d.Field("enabled", &P::enabled).Doc("battery on");
  d.Field("cell_count", &P::cell_count).Closed(1, 100).Doc("cells in series");
  d.Field("capacity_mAh", &P::capacity_mAh)
      .Unit("mAh")
      .Range({0.0, 1e7, true, false})
      .Doc("charge at full state of charge");
  d.Field("internal_resistance_ohm", &P::internal_resistance_ohm)
      .Unit("Ω")
      .Closed(0.0, 100.0)
      .Doc("R of the pack");
  d.Field("initial_soc", &P::initial_soc)
      .Range({0.0, 1.0, true, false})
      .Doc("state of charge at t = 0");
  d.Field("ocv_per_cell_V", &P::ocv_per_cell_V)
      .Unit("V")
      .Range({0.0, 100.0, true, false})
      .Note("not decreasing")
      .Doc(
          "open-circuit voltage of one cell at SoC 0, 0.1, …, 1 (linear in between; a typical "
          "LiPo curve)");
  d.Field("efficiency", &P::efficiency)
      .Range({0.0, 1.0, true, false})
      .Doc("shaft power / electrical power of the motors and ESCs");
}

ValidationIssues BatteryParams::Validate() const {
  ValidationIssues out = CheckDeclared(*this);
  if (!out.empty()) return out;
  for (int i = 1; i < 11; ++i) {
    if (!(ocv_per_cell_V[i] >= ocv_per_cell_V[i - 1])) {
      out.push_back({fmt::format("ocv_per_cell_V[{}]", i), FormatNumber(ocv_per_cell_V[i]),
                     fmt::format("must not be below ocv_per_cell_V[{}] = {} (the voltage "
                                 "cannot fall as the charge rises)",
                                 i - 1, FormatNumber(ocv_per_cell_V[i - 1]))});
      break;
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
