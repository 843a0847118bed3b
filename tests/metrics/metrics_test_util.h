#pragma once
// Synthetic logs for the metric tests: rows at t = k / rate_hz over [0, duration_s]; every column
// not set by `fill` is 0.

#include <cmath>
#include <cstddef>

#include "rotorlab/core/sim_log.h"

namespace rotorlab::testing {

template <class Fill>
SimLog MakeLog(double duration_s, double rate_hz, Fill fill) {
  const auto rows = static_cast<std::size_t>(std::llround(duration_s * rate_hz)) + 1;
  SimLog log(rows);
  for (std::size_t k = 0; k < rows; ++k) {
    log.BeginRow();
    const double t = static_cast<double>(k) / rate_hz;
    log.Set(LogColumn::kT, t);
    fill(t, log);
  }
  return log;
}

inline SimLog MakeLog(double duration_s, double rate_hz) {
  return MakeLog(duration_s, rate_hz, [](double, SimLog&) {});
}

}  // namespace rotorlab::testing
