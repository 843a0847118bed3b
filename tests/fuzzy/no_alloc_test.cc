// The evaluators run every control step: no heap allocation. This binary replaces the global
// operator new to count allocations, hence its own executable.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return ::operator new(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace rotorlab::fuzzy {
namespace {

TEST(FuzzyEvaluators, DoNotAllocate) {
  const long before = g_allocations.load();
  double sink = 0.0;
  for (int i = -500; i <= 500; ++i) {
    const double a = 0.0013 * i;
    const double b = -0.0009 * i + 0.1;
    sink += EvaluateFlc2(a, b) + EvaluateFlc2(a, b, TNorm::kMinimum) +
            EvaluateFlc1(SignedDistance(a, b));
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter works.
  auto* p = new double(1.0);
  EXPECT_GT(g_allocations.load() - before, 0);
  delete p;
}

}  // namespace
}  // namespace rotorlab::fuzzy
