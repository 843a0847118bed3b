#pragma once
// Control-effort metrics of spec §14: M2 (chattering of the rotor speeds, input ripple and total
// variation), M3 (control input energy against the ideal-tracking reference), the saturation
// fraction and the maximum tilt. Pure functions of a SimLog; nullopt means undefined (window too
// short, a zero scale), never NaN for a finite log. Definitions and tests: docs/metrics.md.

#include <array>
#include <optional>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/metrics/metric_options.h"

namespace rotorlab {

// One value per input U1..U4 (index 0..3).
using PerInput = std::array<std::optional<double>, 4>;

// M2: Omega_bar_i = centred moving average over T_w = chattering_window_s of rotor speed i
// (trapezoid-weighted, so exactly 10 periods of a 50-Hz ripple average to zero), evaluated on the
// window's rows at least T_w/2 from either end of the window;
//   CH = 100 sqrt(mean_{i,t} (Omega_i - Omega_bar_i)^2) / mean_{i,t} Omega_bar_i   [%]
// with time means by the trapezoid rule. Undefined when the window is shorter than T_w plus two
// samples, T_w is below two samples, or the mean speed is not positive.
std::optional<double> ComputeChattering(const SimLog& log, const MetricOptions& options,
                                        TimeWindow window = {});

// The ripple scales used by the run table: every input's ripple is a fraction of the hover thrust
// m g, expressed in the input's unit: {m g, m g, m g} N for U1, U2, U3 (U2, U3 are thrust
// differences) and (K_d / K_t) m g N*m for U4 (the yaw torque that thrust's rotor drag gives).
std::array<double, 4> DefaultRippleScales(const AirframeConstants& airframe);

// M2 secondary: ripple_j = 100 RMS(U_j - U_bar_j) / scale_j [%], U_bar_j the same moving average
// and evaluation rows as ComputeChattering; undefined where scale_j <= 0 or the window is too
// short.
PerInput ComputeInputRipple(const SimLog& log, const std::array<double, 4>& scales,
                            const MetricOptions& options, TimeWindow window = {});

// M2 secondary: TV_j = (1 / (t_b - t_a)) sum_k |U_j[k] - U_j[k-1]| over the window's rows
// [N/s for U1..U3, N*m/s for U4]. Undefined with fewer than two rows.
PerInput ComputeTotalVariation(const SimLog& log, TimeWindow window = {});

// M3 over the window:
//   energy_J = int sum_i K_d |Omega_i|^3 dt          (shaft power of the four rotors)
//   reference_energy_J = int 4 K_d (T_ref / (4 K_t))^{3/2} dt,  T_ref = m ||a_ref + g e3||
//   excess_pct = 100 (energy_J - reference_energy_J) / reference_energy_J  (undefined if E_ref = 0)
struct ControlEnergy {
  double energy_J = 0.0;
  double reference_energy_J = 0.0;
  std::optional<double> excess_pct;
};
// Undefined when the window spans no time or the airframe constants are invalid.
std::optional<ControlEnergy> ComputeControlEnergy(const SimLog& log,
                                                  const AirframeConstants& airframe,
                                                  TimeWindow window = {});

// M3 optional ISE form: int sum_j U_j^2 dt, raw (mixes N^2 s and (N*m)^2 s). Undefined when the
// window spans no time.
std::optional<double> ComputeInputSquareIntegral(const SimLog& log, TimeWindow window = {});

// Mean of the `saturated` column over the window's rows (a per-row sample of the last inner
// tick; the simulator's own count over every inner tick is the exact value). Needs one row.
std::optional<double> ComputeSaturationFraction(const SimLog& log, TimeWindow window = {});

// max over rows of acos(cos phi cos theta) [rad]. Needs one row.
std::optional<double> ComputeMaxTilt(const SimLog& log, TimeWindow window = {});

}  // namespace rotorlab
