// Predict, Correct* and every observer Update allocate nothing (they run once per outer or inner
// tick). Replaces the global operator new, hence its own binary.
#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "rotorlab/estimation/disturbance_observer_bank.h"
#include "rotorlab/estimation/position_estimator.h"

namespace rotorlab {
namespace {

TEST(EstimationNoAllocation, CountingWorks) {
  testing::StartCountingAllocations();
  double* volatile p = new double(1.0);  // volatile: the new/delete pair must not be elided
  const long n = testing::StopCountingAllocations();
  delete p;
  EXPECT_EQ(n, 1);
}

TEST(EstimationNoAllocation, PositionEstimatorStep) {
  PositionEstimatorParams params;
  params.estimate_accel_bias = true;
  PositionEstimator pe(params);
  testing::StartCountingAllocations();
  int applied = 0;
  for (int k = 0; k < 500; ++k) {
    const double t = pe.time();
    const Vec3 a_W = WorldAccelerationFromImu(Vec3(0.01, -0.02, 0.3), Vec3(0.1, 0.0, 9.9), 9.81);
    if (k % 10 == 0) {
      applied += pe.CorrectPosition(Vec3(0.01 * k, 0.0, 1.0), t) == FixStatus::kApplied;
    }
    if (k % 10 == 5) {  // delayed by 50 ms: a replay through the ring buffer
      applied += pe.CorrectPosition(Vec3(0.01 * k, 0.0, 1.0), t - 0.05) == FixStatus::kApplied;
    }
    if (k % 2 == 0) applied += pe.CorrectAltitude(1.0, t) == FixStatus::kApplied;
    pe.Predict(a_W, 0.01);
  }
  const std::optional<PositionEstimate> e = pe.estimate();
  EXPECT_EQ(testing::StopCountingAllocations(), 0) << "heap allocation in the estimator step";
  EXPECT_EQ(applied, 350);
  EXPECT_TRUE(e.has_value());
}

TEST(EstimationNoAllocation, ObserverBankUpdates) {
  for (const auto kind : {ObserverKind::kEso, ObserverKind::kAcceleration}) {
    for (const auto disc : {EsoDiscretisation::kEuler, EsoDiscretisation::kZoh}) {
      ObserverParams params;
      params.kind = kind;
      params.discretisation = disc;
      DisturbanceObserverBank bank(params, 0.01, 0.002);
      testing::StartCountingAllocations();
      for (int n = 0; n < 200; ++n) {
        // The step size changes once: the ZOH matrices are recomputed in place.
        const double h = n < 100 ? 0.01 : 0.011;
        bank.UpdatePosition(
            {Vec3(0.0, 0.0, 1.0 + 1e-3 * n), Vec3(0.01, 0.02, 0.3), 9.9, Vec3(0.1, 0.0, 9.9)}, h);
        for (int i = 0; i < 5; ++i) {
          bank.UpdateAttitude(Vec3(0.01, 0.02, 3.1 + 0.01 * n), Vec3::Zero(), Vec3(0.1, -0.1, 0.0),
                              h / 5.0);
        }
      }
      const ChannelDisturbance d = bank.estimate();
      EXPECT_EQ(testing::StopCountingAllocations(), 0)
          << ObserverKindName(kind) << "/" << EsoDiscretisationName(disc);
      EXPECT_TRUE(d.translational.allFinite());
    }
  }
}

}  // namespace
}  // namespace rotorlab
