#pragma once
// Helpers shared by the disturbance tests: drive a source over a time grid t_n = n dt, the way the
// simulator does (one Apply per step, on a cleared ExternalEffects).

#include <cstdint>
#include <vector>

#include "rotorlab/core/external_effects.h"
#include "rotorlab/core/state.h"
#include "rotorlab/disturbance/disturbance.h"

namespace rotorlab::disturbance_test {

inline StateVector HoverState(double altitude_m = 1.0) {
  StateVector x = StateVector::Zero();
  Position(x).z() = altitude_m;
  return x;
}

// Effects of one step at t.
inline ExternalEffects ApplyOnce(Disturbance& d, double t, double dt, const StateVector& x) {
  ExternalEffects e;
  d.Apply(t, dt, x, e);
  return e;
}

// Effects on steps n = first .. first + count - 1 (t_n = n dt), with the state held at x.
inline std::vector<ExternalEffects> RunSteps(Disturbance& d, long long first, long long count,
                                             double dt, const StateVector& x) {
  std::vector<ExternalEffects> out;
  out.reserve(static_cast<size_t>(count));
  for (long long n = first; n < first + count; ++n) {
    out.push_back(ApplyOnce(d, static_cast<double>(n) * dt, dt, x));
  }
  return out;
}

}  // namespace rotorlab::disturbance_test
