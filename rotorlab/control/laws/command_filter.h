#pragma once
// Second-order command filter of the inner-loop references (spec §6). The attitude setpoint φ_d,
// θ_d changes stepwise at the outer rate, but the attitude law needs r, ṙ and r̈, so each setpoint
// is passed through
//   ẍ_c = ω_f² (x_d − x_c) − 2 ζ_f ω_f ẋ_c,     ω_f = 20 rad/s, ζ_f = 1 (critically damped)
// integrated with forward Euler at the inner rate h, from the initial state (0, 0). Step(x_d, h)
// returns (x_c, ẋ_c, ẍ_c) at the current tick t_n (ẍ_c evaluated with the current x_d), then
// advances the state to t_n + h:
//   x_c ← x_c + h ẋ_c,   ẋ_c ← ẋ_c + h ẍ_c.
// With ζ_f = 1 the discrete system has the double eigenvalue 1 − ω_f h, so for ω_f h < 1 the step
// response is monotone (no overshoot) and matches 1 − (1 + ω_f t) e^{−ω_f t} to O(ω_f h).

namespace rotorlab::laws {

struct FilteredCommand {
  double x = 0.0;       // x_c
  double x_dot = 0.0;   // ẋ_c
  double x_ddot = 0.0;  // ẍ_c
};

class CommandFilter {
 public:
  CommandFilter() = default;
  CommandFilter(double omega_radps, double zeta) : omega_(omega_radps), zeta_(zeta) {}

  // Back to the initial state (0, 0).
  void Reset() { x_ = x_dot_ = 0.0; }

  // Outputs at t_n for the setpoint x_d, then one forward-Euler step of length dt.
  FilteredCommand Step(double x_d, double dt);

  double x() const { return x_; }
  double x_dot() const { return x_dot_; }

 private:
  double omega_ = 20.0;
  double zeta_ = 1.0;
  double x_ = 0.0;
  double x_dot_ = 0.0;
};

}  // namespace rotorlab::laws
