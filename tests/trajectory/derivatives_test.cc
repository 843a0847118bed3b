// Every analytic derivative against the central finite difference of the one below it (spec §4:
// "analytic derivatives up to 4th order"), for every kind, default and fast parameters.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rotorlab/trajectory/trajectory.h"
#include "trajectory_test_util.h"

namespace rotorlab {
namespace {

using testing::NamedParams;

constexpr double kStep = 1e-5;  // s; truncation h^2/6 |f'''| and rounding eps |f|/h both << tol
constexpr double kRelTol = 2e-7;

// Times that stay one step away from the diamond's vertices (snap jumps there) and the hover yaw
// step, and include long times (phase wrap, many laps).
std::vector<double> TimesFor(const TrajectoryConfig& params) {
  if (const auto* d = params.As<DiamondParams>()) {
    const double te = d->edge_time_s;
    std::vector<double> t = {3 * kStep, 0.25 * te, 0.5 * te, 0.9 * te, 1001.37 * te};
    for (int k = 1; k <= 5; ++k) {
      t.push_back(k * te - 3 * kStep);
      t.push_back(k * te + 3 * kStep);
      t.push_back(k * te - 1e-3 * te);
      t.push_back(k * te + 1e-3 * te);
    }
    return t;
  }
  if (const auto* h = params.As<HoverParams>()) {
    const double ts = h->yaw_step_time_s;
    return {0.3 * ts, ts - 10 * kStep, ts + 10 * kStep, ts + 3.7};
  }
  return {3 * kStep, 0.4, 1.7, 6.25, 12.5, 37.9, 99.99};
}

void ExpectNear(const Vec3& analytic, const Vec3& fd, const std::string& what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(analytic[i], fd[i], kRelTol * (1.0 + std::abs(analytic[i])))
        << what << " component " << i;
  }
}

void ExpectNear(double analytic, double fd, const std::string& what) {
  EXPECT_NEAR(analytic, fd, kRelTol * (1.0 + std::abs(analytic))) << what;
}

class TrajectoryDerivatives : public ::testing::TestWithParam<NamedParams> {};

TEST_P(TrajectoryDerivatives, EachDerivativeMatchesFiniteDifferenceOfTheOneBelow) {
  const auto traj = MakeTrajectory(GetParam().params);
  for (const double t : TimesFor(GetParam().params)) {
    // The step actually taken (t +- h rounds at large t).
    const double tp = t + kStep;
    const double tm = t - kStep;
    const double inv2h = 1.0 / (tp - tm);
    const Reference r = traj->Sample(t);
    const Reference rp = traj->Sample(tp);
    const Reference rm = traj->Sample(tm);
    const std::string at = " at t = " + std::to_string(t);
    ExpectNear(r.v_W, (rp.p_W - rm.p_W) * inv2h, "v vs dp/dt" + at);
    ExpectNear(r.a_W, (rp.v_W - rm.v_W) * inv2h, "a vs dv/dt" + at);
    ExpectNear(r.j_W, (rp.a_W - rm.a_W) * inv2h, "jerk vs da/dt" + at);
    ExpectNear(r.s_W, (rp.j_W - rm.j_W) * inv2h, "snap vs dj/dt" + at);
    ExpectNear(r.yaw_rate, (rp.yaw - rm.yaw) * inv2h, "yaw_rate vs dyaw/dt" + at);
    ExpectNear(r.yaw_acc, (rp.yaw_rate - rm.yaw_rate) * inv2h, "yaw_acc vs dyaw_rate/dt" + at);
  }
}

// The finite-difference check is only as good as its sensitivity: a 1% error in any derivative of
// the fast sets must exceed the tolerance somewhere on the sampled times.
TEST_P(TrajectoryDerivatives, ToleranceWouldCatchAOnePercentError) {
  const auto traj = MakeTrajectory(GetParam().params);
  double max_v = 0, max_a = 0, max_j = 0, max_s = 0;
  for (const double t : TimesFor(GetParam().params)) {
    const Reference r = traj->Sample(t);
    max_v = std::max(max_v, r.v_W.cwiseAbs().maxCoeff());
    max_a = std::max(max_a, r.a_W.cwiseAbs().maxCoeff());
    max_j = std::max(max_j, r.j_W.cwiseAbs().maxCoeff());
    max_s = std::max(max_s, r.s_W.cwiseAbs().maxCoeff());
  }
  if (GetParam().label.rfind("hover", 0) == 0) {
    // All derivatives are identically zero (checked exactly in closed_form_test).
    EXPECT_EQ(max_v + max_a + max_j + max_s, 0.0);
    return;
  }
  for (const double m : {max_v, max_a, max_j, max_s}) {
    EXPECT_GT(0.01 * m, kRelTol * (1.0 + m));
  }
}

std::string CaseName(const ::testing::TestParamInfo<NamedParams>& case_info) {
  return case_info.param.label;
}

INSTANTIATE_TEST_SUITE_P(AllKinds, TrajectoryDerivatives, ::testing::ValuesIn(testing::AllKinds()),
                         CaseName);

}  // namespace
}  // namespace rotorlab
