// Second-order command filter (spec §6, §17.2 T-C8).
#include "rotorlab/control/laws/command_filter.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rotorlab::laws {
namespace {

constexpr double kOmega = 20.0;

// Closed-form unit-step response of the critically damped filter from rest.
double StepResponse(double t) {
  return 1.0 - (1.0 + kOmega * t) * std::exp(-kOmega * t);
}
double StepResponseRate(double t) {
  return kOmega * kOmega * t * std::exp(-kOmega * t);
}

struct StepErrors {
  double max_x = 0.0;
  double max_x_dot = 0.0;
};

StepErrors RunStep(double h, bool* monotone_no_overshoot) {
  CommandFilter f(kOmega, 1.0);
  StepErrors err;
  double last = 0.0;
  *monotone_no_overshoot = true;
  const int n = static_cast<int>(std::lround(1.0 / h));
  for (int i = 0; i <= n; ++i) {
    const double t = i * h;
    const FilteredCommand c = f.Step(1.0, h);
    err.max_x = std::max(err.max_x, std::abs(c.x - StepResponse(t)));
    err.max_x_dot = std::max(err.max_x_dot, std::abs(c.x_dot - StepResponseRate(t)));
    if (c.x > 1.0 || c.x < last || c.x_dot < 0.0) *monotone_no_overshoot = false;
    // ẍ_c is the filter's own right-hand side at the output state.
    EXPECT_NEAR(c.x_ddot, kOmega * kOmega * (1.0 - c.x) - 2.0 * kOmega * c.x_dot, 1e-9);
    last = c.x;
  }
  return err;
}

TEST(CommandFilter, StepResponseIsCriticallyDampedToDiscretisationError) {
  // Inner rate 500 Hz: ω_f h = 0.04. Forward Euler has a double eigenvalue 1 − ω_f h ∈ (0, 1), so
  // the response is monotone with no overshoot; its global error is first order,
  // max |x_n − x(t_n)| ≈ 0.16 ω_f h, checked against the tolerance 0.2 ω_f h (= 0.008 here), and
  // max |ẋ_n − ẋ(t_n)| ≈ 0.24 ω_f² h, checked against 0.3 ω_f² h (= 0.24 rad/s here).
  bool monotone = false;
  const double h = 0.002;
  const StepErrors e = RunStep(h, &monotone);
  EXPECT_TRUE(monotone);
  EXPECT_LT(e.max_x, 0.2 * kOmega * h);
  EXPECT_LT(e.max_x_dot, 0.3 * kOmega * h * kOmega);
  // First order: halving h halves the error.
  bool monotone_half = false;
  const StepErrors e_half = RunStep(h / 2, &monotone_half);
  EXPECT_TRUE(monotone_half);
  EXPECT_NEAR(e.max_x / e_half.max_x, 2.0, 0.1);
}

TEST(CommandFilter, StartsAtRestAndResetRestoresIt) {
  CommandFilter f(kOmega, 1.0);
  const FilteredCommand first = f.Step(0.3, 0.002);
  EXPECT_EQ(first.x, 0.0);
  EXPECT_EQ(first.x_dot, 0.0);
  EXPECT_DOUBLE_EQ(first.x_ddot, kOmega * kOmega * 0.3);
  for (int i = 0; i < 50; ++i) f.Step(0.3, 0.002);
  EXPECT_GT(f.x(), 0.0);
  f.Reset();
  EXPECT_EQ(f.x(), 0.0);
  EXPECT_EQ(f.x_dot(), 0.0);
  const FilteredCommand again = f.Step(0.3, 0.002);
  EXPECT_EQ(again.x_ddot, first.x_ddot);
}

TEST(CommandFilter, TracksARampWithTheCriticallyDampedLag) {
  // For x_d = a t the steady-state lag of the continuous filter is 2ζ a/ω_f, and ẋ_c → a.
  CommandFilter f(kOmega, 1.0);
  const double a = 0.5, h = 0.0005;
  FilteredCommand c;
  const int n = 4000;  // 2 s = 40 time constants
  for (int i = 0; i <= n; ++i) c = f.Step(a * i * h, h);
  EXPECT_NEAR(a * n * h - c.x, 2.0 * a / kOmega, 2e-3 * a);
  EXPECT_NEAR(c.x_dot, a, 1e-6);
  EXPECT_NEAR(c.x_ddot, 0.0, 1e-5);
}

}  // namespace
}  // namespace rotorlab::laws
