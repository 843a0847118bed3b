// The NLopt adapter (optim/nlopt_minimizer.h) and the method table (optim/minimizer_registry.h):
// every method runs within its budget and the box, the local ones converge on the sphere and
// Rosenbrock, the stochastic ones are reproducible by seed.
#include "rotorlab/optim/nlopt_minimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotorlab/optim/minimizer_registry.h"

namespace rotorlab {
namespace {

double Sphere(const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - 0.3) * (x[i] - 0.3);
  return s;
}

double Rosenbrock(const std::vector<double>& x) {
  return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
}

template <class F>
BatchObjective Batch(F f, const BoxBounds& box, bool& in_box, std::size_t& max_batch) {
  return
      [f, &box, &in_box, &max_batch](const std::vector<std::vector<double>>& points, std::size_t) {
        max_batch = std::max(max_batch, points.size());
        std::vector<double> v;
        for (const auto& x : points) {
          in_box = in_box && box.Contains(x);
          v.push_back(f(x));
        }
        return v;
      };
}

MinimizeOptions Options(std::size_t budget, std::uint64_t seed) {
  MinimizeOptions o;
  o.budget = budget;
  o.seed = seed;
  return o;
}

TEST(Nlopt, EveryMethodKeepsToItsBudgetAndTheBoxAndImproves) {
  const BoxBounds box{{-1.0, -2.0, -1.5}, {2.0, 1.0, 1.0}};
  for (const NloptMethodInfo& m : NloptMethods()) {
    const NloptMinimizer opt(m.name);
    bool in_box = true;
    std::size_t max_batch = 0;
    const MinimizeResult r =
        opt.Minimize(box, Batch(Sphere, box, in_box, max_batch), Options(300, 1));
    EXPECT_TRUE(in_box) << m.name;
    EXPECT_EQ(max_batch, 1u) << m.name;  // NLopt evaluates one point at a time
    EXPECT_LE(r.evaluations, 300u) << m.name;
    EXPECT_EQ(r.history.size(), r.evaluations) << m.name;
    EXPECT_LT(r.f_best, 0.1) << m.name;  // the box centre scores 0.9825
  }
}

TEST(Nlopt, LocalMethodsConvergeOnTheSphereAndRosenbrock) {
  for (const char* name : {"sbplx", "neldermead", "bobyqa"}) {
    const NloptMinimizer opt(name);
    for (std::size_t d = 2; d <= 5; ++d) {
      const BoxBounds box{std::vector<double>(d, -5.0), std::vector<double>(d, 4.0)};
      bool in_box = true;
      std::size_t max_batch = 0;
      const MinimizeResult r =
          opt.Minimize(box, Batch(Sphere, box, in_box, max_batch), Options(2000, 1));
      for (double xi : r.x_best) EXPECT_NEAR(xi, 0.3, 1e-4) << name << " d=" << d;
    }
  }
  const BoxBounds box{{-2.0, -2.0}, {2.0, 2.0}};
  bool in_box = true;
  std::size_t max_batch = 0;
  const MinimizeResult r = NloptMinimizer("sbplx").Minimize(
      box, Batch(Rosenbrock, box, in_box, max_batch), Options(3000, 1));
  EXPECT_NEAR(r.x_best[0], 1.0, 1e-3);
  EXPECT_NEAR(r.x_best[1], 1.0, 2e-3);
}

TEST(Nlopt, StochasticMethodsAreReproducibleBySeed) {
  const BoxBounds box{{-2.0, -2.0}, {2.0, 2.0}};
  auto f = [](const std::vector<std::vector<double>>& points, std::size_t) {
    std::vector<double> v;
    for (const auto& x : points) v.push_back(Rosenbrock(x));
    return v;
  };
  for (const char* name : {"crs2", "isres", "esch"}) {
    const NloptMinimizer opt(name);
    const MinimizeResult a = opt.Minimize(box, f, Options(200, 11));
    const MinimizeResult b = opt.Minimize(box, f, Options(200, 11));
    const MinimizeResult c = opt.Minimize(box, f, Options(200, 12));
    ASSERT_EQ(a.history.size(), b.history.size()) << name;
    for (std::size_t i = 0; i < a.history.size(); ++i) {
      ASSERT_EQ(a.history[i].x, b.history[i].x) << name << " " << i;
    }
    bool differs = a.history.size() != c.history.size();
    for (std::size_t i = 0; !differs && i < a.history.size(); ++i) {
      differs = a.history[i].x != c.history[i].x;
    }
    EXPECT_TRUE(differs) << name;
  }
}

TEST(Nlopt, PropagatesTheObjectivesExceptionAndRefusesUnknownNames) {
  EXPECT_THROW(NloptMinimizer("simplex"), std::invalid_argument);
  const BoxBounds box{{-1.0}, {1.0}};
  int calls = 0;
  auto f = [&calls](const std::vector<std::vector<double>>& points, std::size_t) {
    if (++calls == 3) throw std::runtime_error("interrupted");
    return std::vector<double>(points.size(), 1.0);
  };
  EXPECT_THROW(NloptMinimizer("sbplx").Minimize(box, f, Options(100, 1)), std::runtime_error);
  EXPECT_EQ(calls, 3);
  EXPECT_THROW(NloptMinimizer("sbplx").Minimize(box, f, Options(3, 1)), std::invalid_argument);
}

TEST(MinimizerRegistry, ListsPioFirstAndMakesEveryMethod) {
  const auto methods = MinimizerMethods();
  ASSERT_EQ(methods.size(), 1 + NloptMethods().size());
  EXPECT_EQ(methods.front().name, "pio");
  EXPECT_TRUE(methods.front().batch);
  for (const MinimizerInfo& m : methods) {
    const auto opt = MakeMinimizer(m.name);
    ASSERT_NE(opt, nullptr) << m.name;
    EXPECT_EQ(opt->name(), m.name);
  }
  EXPECT_EQ(MakeMinimizer("nope"), nullptr);
}

}  // namespace
}  // namespace rotorlab
