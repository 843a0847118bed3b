#pragma once
// A battery feeding the rotors (scenario section `battery`, off unless enabled).
//
// Open-circuit voltage V_oc = n_cells OCV(SoC), OCV linear between the 11 points of
// ocv_per_cell_V (SoC 0, 0.1, ..., 1). The rotors draw the electrical power
// P = sum_i K_d |Omega_i|^3 / efficiency (the shaft power of the rotors' drag torques); with the
// internal resistance R the terminal voltage solves V = V_oc - R P / V:
//   V = (V_oc + sqrt(V_oc^2 - 4 R P)) / 2,   I = P / V,
// and when V_oc^2 < 4 R P (more power than the battery can give) V = V_oc / 2 and I = V_oc / (2R),
// its maximum power. dSoC/dt = -I / capacity, integrated once per physics step from the state at
// its start. Voltage sag lowers the rotors' speed limit: a motor's top speed is proportional to its
// supply voltage, so Omega_max(V) = Omega_max V / V_full with Omega_max the airframe's limit
// (sqrt(F_max / K_t)) and V_full = n_cells OCV(1), the unloaded full pack. A run whose charge
// reaches zero ends (exit status battery_empty).

#include "rotorlab/core/params.h"
#include "rotorlab/core/types.h"
#include "rotorlab/core/validation.h"

namespace rotorlab {

struct BatteryParams {
  bool enabled = false;
  int cell_count = 4;                     // cells in series
  double capacity_mAh = 5000.0;           // charge at SoC = 1
  double internal_resistance_ohm = 0.02;  // of the pack
  double initial_soc = 1.0;               // state of charge at t = 0, in (0, 1]
  // OCV of one cell [V] at SoC 0, 0.1, ..., 1: a typical LiPo resting-voltage curve.
  Eigen::Matrix<double, 11, 1> ocv_per_cell_V = (Eigen::Matrix<double, 11, 1>() << 3.27, 3.69, 3.73,
                                                 3.77, 3.80, 3.84, 3.87, 3.95, 4.02, 4.11, 4.20)
                                                    .finished();
  double efficiency = 0.7;  // shaft power / electrical power (motors and ESCs)
  static void Declare(ParamDeclaration<BatteryParams>& d);
  ValidationIssues Validate() const;
};

struct BatteryState {
  double soc = 1.0;
  double voltage_V = 0.0;  // terminal voltage at the last update
  double current_A = 0.0;
};

class Battery {
 public:
  explicit Battery(const BatteryParams& params);

  void Reset();
  // Terminal voltage and current for the shaft power `shaft_power_W` at the present charge
  // (updates voltage and current, not the charge).
  void Load(double shaft_power_W);
  // Draws the present current for dt seconds. Returns false once the charge is gone (soc <= 0).
  bool Drain(double dt_s);
  // Omega_max(V) / Omega_max, the factor on the rotors' speed limit at the present voltage.
  double SpeedLimitFactor() const { return state_.voltage_V / full_voltage_V_; }
  double OpenCircuitVoltage(double soc) const;

  const BatteryState& state() const { return state_; }
  const BatteryParams& params() const { return params_; }

 private:
  BatteryParams params_;
  double full_voltage_V_;
  double capacity_C_;
  BatteryState state_;
};

}  // namespace rotorlab
