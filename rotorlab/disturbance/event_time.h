#pragma once
// Time tests shared by the disturbance models (spec §2.5, §13). An event at t_e takes effect on the
// first physics step whose start time t_n satisfies t_n >= t_e - kEventTimeTolerance_s, so that
// t_n = n * dt computed in floating point (e.g. 24999 * 0.001 + 0.001 = 24.999999999999996) still
// switches on the step the user meant. 1 ns is far below any step size and far above the rounding
// error of t_n for runs of any practical length.

namespace rotorlab {

inline constexpr double kEventTimeTolerance_s = 1e-9;

// True on every step with t_n >= t_event (within the tolerance).
inline bool AtOrAfter(double t, double t_event) {
  return t >= t_event - kEventTimeTolerance_s;
}

// True on every step with t_begin <= t_n < t_end (both within the tolerance).
inline bool InWindow(double t, double t_begin, double t_end) {
  return AtOrAfter(t, t_begin) && !AtOrAfter(t, t_end);
}

}  // namespace rotorlab
