// The evaluators run every control step: no heap allocation. This binary links the allocation
// counter (it replaces the global operator new), hence its own executable.

#include <gtest/gtest.h>

#include <cmath>

#include "allocation_counter.h"
#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"


namespace rotorlab::fuzzy {
namespace {

TEST(FuzzyEvaluators, DoNotAllocate) {
  rotorlab::testing::StartCountingAllocations();
  double sink = 0.0;
  for (int i = -500; i <= 500; ++i) {
    const double a = 0.0013 * i;
    const double b = -0.0009 * i + 0.1;
    sink += EvaluateFlc2(a, b) + EvaluateFlc2(a, b, TNorm::kMinimum) +
            EvaluateFlc1(SignedDistance(a, b));
  }
  EXPECT_EQ(rotorlab::testing::StopCountingAllocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter works.
  rotorlab::testing::StartCountingAllocations();
  auto* p = new double(1.0);
  EXPECT_GT(rotorlab::testing::StopCountingAllocations(), 0);
  delete p;
}

}  // namespace
}  // namespace rotorlab::fuzzy
