#pragma once
// The memory one simulated run holds while it runs and is scored, computed from its scenario before
// it starts (issue 18): the log (rows x columns, sim_log.h) and the controller's per-call timings.
// The edge compares it with the machine's limit and refuses a run that cannot fit, naming
// horizon_s and rates.log_hz, instead of dying in std::bad_alloc half-way (docs/log-format.md).

#include <cstdint>

#include "rotorlab/sim/scenario.h"

namespace rotorlab {

struct RunMemory {
  std::uint64_t log_rows = 0;     // LogCapacity(scenario)
  std::uint64_t log_bytes = 0;    // the SimLog's storage: rows (rounded up to a block) x columns
  std::uint64_t other_bytes = 0;  // the controller's per-call timings (and their sorted copy)
  std::uint64_t total() const { return log_bytes + other_bytes; }
};

// What Simulate(scenario, ...) allocates for one run (defined in simulator.cc beside LogCapacity).
RunMemory RunMemoryOf(const ScenarioParams& scenario);

}  // namespace rotorlab
