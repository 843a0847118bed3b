#pragma once
// Open-loop replay (`rotorlab replay`): rotor-speed commands from a table, each row's held from its
// time to the next row's (zero-order hold), flown through a scenario's plant in place of a
// controller and mixer (Simulation's replay constructor, sim/simulator.h). The table is read and
// checked by config/command_reader.h.

#include <cstddef>
#include <vector>

#include "rotorlab/core/types.h"

namespace rotorlab {

struct RotorCommandSchedule {
  std::vector<double> t_s;          // strictly increasing, t_s[0] <= 0
  std::vector<Vec4> command_radps;  // Omega_cmd,1..4 held from t_s[k] to t_s[k + 1]

  // A row takes effect at the first physics step t_n = n h with t_n >= t_s[k] - kTimeTolerance h:
  // times written with fewer digits than n h has (0.003 for 3 * 0.001) land on their own step.
  static constexpr double kTimeTolerance = 1e-6;

  std::size_t size() const { return t_s.size(); }
};

}  // namespace rotorlab
