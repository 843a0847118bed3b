// Our evaluators against fuzzylite 6 (GPL-3; linked into this test binary only, never into the
// library or the CLI): fuzzylite imports our exported FLL and must give the same outputs, on
// seeded random inputs (some outside the range, where lock-range clips) and on the set vertices.
//
// fuzzylite compares floating-point numbers with an epsilon, fl::fuzzylite::macheps() (default
// 1e-6): Triangle returns 1 within macheps of its apex and rules weaker than macheps do not fire.
// With the default the two implementations agree to ~1e-7; with macheps = 1e-15 to ~1e-16.

#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rotorlab/core/rng.h"
#include "rotorlab/fuzzy/fll_export.h"
#include "rotorlab/fuzzy/fuzzy_sliding_surface.h"

namespace rotorlab::fuzzy {
namespace {

constexpr TNorm kBothTNorms[] = {TNorm::kProduct, TNorm::kMinimum};
constexpr int kRandomSamples = 10000;

class ScopedMachEps {
 public:
  explicit ScopedMachEps(fl::scalar eps) : saved_(fl::fuzzylite::macheps()) {
    fl::fuzzylite::setMachEps(eps);
  }
  ~ScopedMachEps() { fl::fuzzylite::setMachEps(saved_); }
  ScopedMachEps(const ScopedMachEps&) = delete;
  ScopedMachEps& operator=(const ScopedMachEps&) = delete;

 private:
  fl::scalar saved_;
};

std::unique_ptr<fl::Engine> Import(const std::string& fll) {
  std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fll));
  std::string status;
  EXPECT_TRUE(engine->isReady(&status)) << status;
  return engine;
}

// Inputs: the set vertices and midpoints (multiples of 0.1 up to +-0.7), a few far outside the
// range, then seeded random points on [-0.7, 0.7]^2.
std::vector<std::pair<double, double>> Flc2Inputs(std::uint64_t seed) {
  std::vector<std::pair<double, double>> in;
  for (int a = -7; a <= 7; ++a) {
    for (int b = -7; b <= 7; ++b) in.emplace_back(a / 10.0, b / 10.0);
  }
  in.insert(in.end(), {{-5.0, 5.0}, {5.0, 5.0}, {-5.0, -0.3}, {0.1, 5.0}});
  Rng rng(seed);
  for (int n = 0; n < kRandomSamples; ++n) {
    const double a = rng.Uniform(-0.7, 0.7);
    in.emplace_back(a, rng.Uniform(-0.7, 0.7));
  }
  return in;
}

double MaxFlc2Difference(TNorm t) {
  const auto engine = Import(ExportFll(FllEngineKind::kFsmc, t));
  fl::InputVariable* lsn = engine->getInputVariable("Lsn");
  fl::InputVariable* lo = engine->getInputVariable("Lo");
  fl::OutputVariable* u = engine->getOutputVariable("u");
  double max_diff = 0.0;
  for (const auto& [xi_sn, xi_o] : Flc2Inputs(42)) {
    lsn->setValue(xi_sn);
    lo->setValue(xi_o);
    engine->process();
    const double theirs = u->getValue();
    EXPECT_FALSE(std::isnan(theirs)) << xi_sn << " " << xi_o;
    max_diff = std::max(max_diff, std::abs(theirs - EvaluateFlc2(xi_sn, xi_o, t)));
  }
  return max_diff;
}

double MaxFlc1Difference(TNorm t) {
  const auto engine = Import(ExportFll(FllEngineKind::kDlsdf, t));
  fl::InputVariable* g_in = engine->getInputVariable("G");
  fl::OutputVariable* u = engine->getOutputVariable("u");
  std::vector<double> in;
  // Vertices and midpoints 0.1 k/sqrt(2), |k| <= 7 (beyond the range at |k| = 7), far outside.
  for (int k = -7; k <= 7; ++k) in.push_back(k / (10.0 * std::sqrt(2.0)));
  in.insert(in.end(), {-5.0, 5.0});
  Rng rng(43);
  for (int n = 0; n < kRandomSamples; ++n) in.push_back(rng.Uniform(-0.5, 0.5));
  double max_diff = 0.0;
  for (const double g : in) {
    g_in->setValue(g);
    engine->process();
    const double theirs = u->getValue();
    EXPECT_FALSE(std::isnan(theirs)) << g;
    max_diff = std::max(max_diff, std::abs(theirs - EvaluateFlc1(g)));
  }
  return max_diff;
}

TEST(Fuzzylite, Flc2AgreesWithTightEpsilon) {
  const ScopedMachEps eps(1e-15);
  for (const TNorm t : kBothTNorms) {
    const double d = MaxFlc2Difference(t);
    RecordProperty(t == TNorm::kProduct ? "max_diff_product" : "max_diff_min", std::to_string(d));
    std::printf("FLC2 %s, macheps 1e-15: max |fuzzylite - ours| = %.3g\n", TNormName(t), d);
    EXPECT_LE(d, 1e-12);
  }
}

TEST(Fuzzylite, Flc1AgreesWithTightEpsilon) {
  const ScopedMachEps eps(1e-15);
  for (const TNorm t : kBothTNorms) {
    const double d = MaxFlc1Difference(t);
    std::printf("FLC1 %s, macheps 1e-15: max |fuzzylite - ours| = %.3g\n", TNormName(t), d);
    EXPECT_LE(d, 1e-12);
  }
}

// With fuzzylite's default epsilon the outputs differ only by its epsilon-sized shortcuts.
TEST(Fuzzylite, AgreesToItsDefaultEpsilon) {
  ASSERT_EQ(fl::fuzzylite::macheps(), 1e-6);
  for (const TNorm t : kBothTNorms) {
    const double d2 = MaxFlc2Difference(t);
    const double d1 = MaxFlc1Difference(t);
    std::printf("%s, default macheps 1e-6: FLC2 max diff %.3g, FLC1 max diff %.3g\n", TNormName(t),
                d2, d1);
    EXPECT_LE(d2, 1e-6);
    EXPECT_LE(d1, 1e-6);
  }
}

}  // namespace
}  // namespace rotorlab::fuzzy
