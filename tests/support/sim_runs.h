#pragma once
// What the simulation tests share: a scenario flown closed loop into a log, and bitwise equality
// of two logs (the determinism and step-API tests compare logs byte for byte).

#include <cstddef>
#include <cstring>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab::testing {

// Simulate() with the scenario's own controller; `result`, when given, receives its result.
inline SimLog SimulateToLog(const ScenarioParams& s, SimResult* result = nullptr) {
  auto controller = MakeScenarioController(s);
  SimLog log;
  const SimResult r = Simulate(s, *controller, log);
  if (result != nullptr) *result = r;
  return log;
}

inline bool BitwiseEqual(const SimLog& a, const SimLog& b) {
  if (a.rows() != b.rows()) return false;
  for (std::size_t c = 0; c < kLogColumnCount; ++c) {
    const auto ca = a.column(static_cast<LogColumn>(c));
    const auto cb = b.column(static_cast<LogColumn>(c));
    if (std::memcmp(ca.data(), cb.data(), ca.size() * sizeof(double)) != 0) return false;
  }
  return true;
}

}  // namespace rotorlab::testing
