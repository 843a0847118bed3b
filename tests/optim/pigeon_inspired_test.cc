// PIO (optim/pigeon_inspired.h) on the sphere and Rosenbrock functions, its budget schedule, and
// the contract every BoxMinimizer keeps: the same seed gives the same search bit for bit, another
// seed another path, every point in the box, the history complete and its best-so-far monotone.
#include "rotorlab/optim/pigeon_inspired.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace rotorlab {
namespace {

double Sphere(const std::vector<double>& x) {
  return std::inner_product(x.begin(), x.end(), x.begin(), 0.0);
}

double Rosenbrock(const std::vector<double>& x) {
  return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
}

// Wraps a scalar function as a batch objective and records the batch sizes it was called with.
struct Recorded {
  std::vector<std::size_t> batches;
  BoxBounds bounds;
  bool all_in_box = true;

  template <class F>
  BatchObjective Objective(F f) {
    return [this, f](const std::vector<std::vector<double>>& points, std::size_t) {
      batches.push_back(points.size());
      std::vector<double> values;
      for (const auto& x : points) {
        all_in_box = all_in_box && bounds.Contains(x);
        values.push_back(f(x));
      }
      return values;
    };
  }
};

BoxBounds Cube(std::size_t d, double lo, double hi) {
  return BoxBounds{std::vector<double>(d, lo), std::vector<double>(d, hi)};
}

MinimizeOptions Options(std::size_t budget, std::uint64_t seed) {
  MinimizeOptions o;
  o.budget = budget;
  o.seed = seed;
  return o;
}

TEST(Pio, FindsTheMinimumOfTheSphereInTwoToFiveDimensions) {
  const PigeonInspiredOptimizer pio;
  for (std::size_t d = 2; d <= 5; ++d) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      Recorded rec;
      rec.bounds = Cube(d, -5.0, 4.0);  // asymmetric, so the box centre is not the answer
      const MinimizeResult r = pio.Minimize(rec.bounds, rec.Objective(Sphere), Options(2000, seed));
      EXPECT_LT(r.f_best, 1e-5) << "d=" << d << " seed=" << seed;
      for (double xi : r.x_best) EXPECT_NEAR(xi, 0.0, 3e-3) << "d=" << d << " seed=" << seed;
      EXPECT_TRUE(rec.all_in_box);
    }
  }
}

TEST(Pio, FindsTheMinimumOfRosenbrockInTwoDimensions) {
  const PigeonInspiredOptimizer pio;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    Recorded rec;
    rec.bounds = Cube(2, -2.0, 2.0);
    const MinimizeResult r =
        pio.Minimize(rec.bounds, rec.Objective(Rosenbrock), Options(4000, seed));
    EXPECT_LT(r.f_best, 1e-4) << "seed=" << seed;
    EXPECT_NEAR(r.x_best[0], 1.0, 0.02) << "seed=" << seed;
    EXPECT_NEAR(r.x_best[1], 1.0, 0.04) << "seed=" << seed;
  }
}

TEST(Pio, TheSameSeedGivesTheSameSearchBitForBit) {
  const PigeonInspiredOptimizer pio;
  const BoxBounds box = Cube(3, -2.0, 2.0);
  auto f = [](const std::vector<std::vector<double>>& points, std::size_t) {
    std::vector<double> v;
    for (const auto& x : points) v.push_back(Rosenbrock(x) + x[2] * x[2]);
    return v;
  };
  const MinimizeResult a = pio.Minimize(box, f, Options(300, 7));
  const MinimizeResult b = pio.Minimize(box, f, Options(300, 7));
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].x, b.history[i].x) << i;  // exact equality of doubles
    EXPECT_EQ(a.history[i].value, b.history[i].value) << i;
  }
  EXPECT_EQ(a.x_best, b.x_best);

  const MinimizeResult c = pio.Minimize(box, f, Options(300, 8));
  ASSERT_EQ(c.history.size(), a.history.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.history.size(); ++i) same += a.history[i].x == c.history[i].x;
  EXPECT_LE(same, 1u);  // only the start point (pigeon 0 of generation 0) is shared
}

TEST(Pio, KeepsToTheBoxWhenTheMinimumIsOutsideIt) {
  const PigeonInspiredOptimizer pio;
  Recorded rec;
  rec.bounds = BoxBounds{{1.0, -3.0}, {2.0, -1.0}};
  // The unconstrained minimum (0, 0) lies outside; the constrained one is the corner (1, -1).
  const MinimizeResult r = pio.Minimize(rec.bounds, rec.Objective(Sphere), Options(400, 3));
  EXPECT_TRUE(rec.all_in_box);
  EXPECT_NEAR(r.x_best[0], 1.0, 1e-6);
  EXPECT_NEAR(r.x_best[1], -1.0, 1e-6);
  for (const Evaluation& e : r.history) EXPECT_TRUE(rec.bounds.Contains(e.x));
}

TEST(Pio, EvaluatesWholeGenerationsOnTheScheduleOfItsBudget) {
  const PigeonInspiredOptimizer pio;
  const PioSchedule s = pio.Schedule(200);
  EXPECT_EQ(s.flock_size, 10u);  // round(sqrt(200 / 2))
  EXPECT_EQ(s.landmark_sizes, (std::vector<std::size_t>{5, 3, 2}));
  EXPECT_EQ(s.map_compass_generations, (200u - 10u - 10u) / 10u);
  EXPECT_EQ(s.evaluations, 10u * (1u + 18u) + 10u);
  EXPECT_LE(s.evaluations, 200u);

  Recorded rec;
  rec.bounds = Cube(2, -1.0, 1.0);
  const MinimizeResult r = pio.Minimize(rec.bounds, rec.Objective(Sphere), Options(200, 1));
  EXPECT_EQ(r.evaluations, s.evaluations);
  ASSERT_EQ(rec.batches.size(), 1u + 18u + 3u);
  for (std::size_t g = 0; g <= 18; ++g) EXPECT_EQ(rec.batches[g], 10u) << g;
  EXPECT_EQ(rec.batches[19], 5u);
  EXPECT_EQ(rec.batches[20], 3u);
  EXPECT_EQ(rec.batches[21], 2u);
  // Generation numbers follow the batches; best-so-far is the running minimum.
  EXPECT_EQ(r.history.front().iteration, 0u);
  EXPECT_EQ(r.history.back().iteration, 21u);
  double best = r.history.front().value;
  for (const Evaluation& e : r.history) {
    best = std::min(best, e.value);
    EXPECT_EQ(e.best_so_far, best);
  }
  EXPECT_EQ(r.f_best, best);
}

TEST(Pio, StartsItsFirstPigeonAtTheStartPoint) {
  const PigeonInspiredOptimizer pio;
  MinimizeOptions o = Options(50, 1);
  o.start = std::vector<double>{0.25, -0.5};
  Recorded rec;
  rec.bounds = Cube(2, -1.0, 1.0);
  const MinimizeResult r = pio.Minimize(rec.bounds, rec.Objective(Sphere), o);
  EXPECT_EQ(r.history.front().x, *o.start);
  EXPECT_LE(r.f_best, Sphere(*o.start));
}

TEST(Pio, RefusesBadInput) {
  EXPECT_THROW(PigeonInspiredOptimizer(PioParams{2, 0.2, 0.5}), std::invalid_argument);
  EXPECT_THROW(PigeonInspiredOptimizer(PioParams{0, -1.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(PigeonInspiredOptimizer(PioParams{0, 0.2, 1.0}), std::invalid_argument);
  const PigeonInspiredOptimizer pio;
  auto f = [](const std::vector<std::vector<double>>& p, std::size_t) {
    return std::vector<double>(p.size());
  };
  EXPECT_THROW(pio.Minimize(Cube(2, -1, 1), f, Options(9, 1)), std::invalid_argument);  // < 10
  EXPECT_NO_THROW(pio.Minimize(Cube(2, -1, 1), f, Options(10, 1)));
  EXPECT_THROW(pio.Minimize(BoxBounds{{0.0}, {0.0}}, f, Options(100, 1)), std::invalid_argument);
  EXPECT_THROW(pio.Minimize(BoxBounds{{0.0}, {INFINITY}}, f, Options(100, 1)),
               std::invalid_argument);
  MinimizeOptions outside = Options(100, 1);
  outside.start = std::vector<double>{2.0, 0.0};
  EXPECT_THROW(pio.Minimize(Cube(2, -1, 1), f, outside), std::invalid_argument);
  auto nan = [](const std::vector<std::vector<double>>& p, std::size_t) {
    return std::vector<double>(p.size(), NAN);
  };
  EXPECT_THROW(pio.Minimize(Cube(2, -1, 1), nan, Options(100, 1)), std::invalid_argument);
  auto short_batch = [](const std::vector<std::vector<double>>&, std::size_t) {
    return std::vector<double>{};
  };
  EXPECT_THROW(pio.Minimize(Cube(2, -1, 1), short_batch, Options(100, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace rotorlab
