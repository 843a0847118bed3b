// D5 parametric mismatch (spec §13): the controller's model = nominal x (1 + delta), fixed or drawn
// from the scenario seed.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rotorlab/disturbance/disturbance.h"

namespace rotorlab {
namespace {

TEST(ParameterMismatch, FixedDeltasScaleMassInertiaAndCoefficients) {
  const QuadrotorParams nominal = PaperAirframe();
  ParameterMismatchParams mm;
  mm.mass_rel = 0.1;
  mm.inertia_rel = -0.2;
  mm.thrust_coeff_rel = 0.05;
  mm.drag_coeff_rel = -0.15;
  const std::vector<DisturbanceConfig> list{PaperRandomParams{}, mm, PayloadParams{}};
  const QuadrotorParams model = ApplyParameterMismatch(list, nominal, 1);
  EXPECT_DOUBLE_EQ(model.mass_kg, 2.75 * 1.1);
  for (int i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(model.inertia_kgm2[i], nominal.inertia_kgm2[i] * 0.8);
  EXPECT_DOUBLE_EQ(model.thrust_coeff, 0.0221 * 1.05);
  EXPECT_DOUBLE_EQ(model.drag_coeff, 0.00748 * 0.85);
  // Limits and geometry are physical facts the controller knows.
  EXPECT_EQ(model.max_rotor_thrust_N, nominal.max_rotor_thrust_N);
  EXPECT_EQ(model.min_rotor_thrust_N, nominal.min_rotor_thrust_N);
  EXPECT_EQ(model.arm_length_m, nominal.arm_length_m);
  EXPECT_EQ(model.gravity_mps2, nominal.gravity_mps2);
  EXPECT_EQ(model.motor_time_constant_s, nominal.motor_time_constant_s);
  EXPECT_EQ(model.name, "paper+mismatch");
  EXPECT_TRUE(model.Validate().empty());
  // The seed plays no part in fixed deltas.
  EXPECT_EQ(ApplyParameterMismatch(list, nominal, 99).mass_kg, model.mass_kg);
}

TEST(ParameterMismatch, NoEntryLeavesTheModelNominal) {
  const QuadrotorParams nominal = RealisticAirframe();
  const std::vector<DisturbanceConfig> list{WindParams{}, RotorLossParams{}};
  const QuadrotorParams model = ApplyParameterMismatch(list, nominal, 3);
  EXPECT_EQ(model.name, nominal.name);
  EXPECT_EQ(model.mass_kg, nominal.mass_kg);
  EXPECT_EQ(model.inertia_kgm2, nominal.inertia_kgm2);
  EXPECT_EQ(model.thrust_coeff, nominal.thrust_coeff);
  EXPECT_EQ(model.drag_coeff, nominal.drag_coeff);
}

TEST(ParameterMismatch, EntriesCompound) {
  ParameterMismatchParams a, b;
  a.mass_rel = 0.1;
  b.mass_rel = -0.5;
  const QuadrotorParams model = ApplyParameterMismatch({a, b}, PaperAirframe(), 0);
  EXPECT_DOUBLE_EQ(model.mass_kg, 2.75 * 1.1 * 0.5);
  EXPECT_EQ(model.name, "paper+mismatch");
}

struct Deltas {
  double mass, inertia, thrust, drag;
};
Deltas DeltasOf(const QuadrotorParams& model, const QuadrotorParams& nominal) {
  return {
      model.mass_kg / nominal.mass_kg - 1.0, model.inertia_kgm2[0] / nominal.inertia_kgm2[0] - 1.0,
      model.thrust_coeff / nominal.thrust_coeff - 1.0, model.drag_coeff / nominal.drag_coeff - 1.0};
}

TEST(ParameterMismatch, RandomDeltasAreSeededAndWithinRange) {
  const QuadrotorParams nominal = PaperAirframe();
  ParameterMismatchParams mm;
  mm.mass_rel = 0.5;  // ignored when random_range > 0
  mm.random_range = 0.2;
  const std::vector<DisturbanceConfig> list{mm};
  double lo = 1.0, hi = -1.0;
  bool any_differs_from_fixed = false;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const QuadrotorParams m1 = ApplyParameterMismatch(list, nominal, seed);
    const QuadrotorParams m2 = ApplyParameterMismatch(list, nominal, seed);
    ASSERT_EQ(m1.mass_kg, m2.mass_kg);  // reproducible
    ASSERT_EQ(m1.drag_coeff, m2.drag_coeff);
    const Deltas d = DeltasOf(m1, nominal);
    for (double delta : {d.mass, d.inertia, d.thrust, d.drag}) {
      ASSERT_GE(delta, -0.2 - 1e-12);
      ASSERT_LE(delta, 0.2 + 1e-12);
      lo = std::min(lo, delta);
      hi = std::max(hi, delta);
    }
    // One factor for all three moments keeps the body physical.
    ASSERT_NEAR(m1.inertia_kgm2[2] / nominal.inertia_kgm2[2] - 1.0, d.inertia, 1e-12);
    any_differs_from_fixed |= std::abs(d.mass - 0.5) > 1e-9;
    ASSERT_TRUE(m1.Validate().empty());
  }
  EXPECT_TRUE(any_differs_from_fixed);
  // 800 uniform draws fill the range.
  EXPECT_LT(lo, -0.18);
  EXPECT_GT(hi, 0.18);
  // The four deltas are distinct draws, and seeds give distinct models.
  const Deltas d = DeltasOf(ApplyParameterMismatch(list, nominal, 5), nominal);
  EXPECT_NE(d.mass, d.inertia);
  EXPECT_NE(d.thrust, d.drag);
  EXPECT_NE(ApplyParameterMismatch(list, nominal, 5).mass_kg,
            ApplyParameterMismatch(list, nominal, 6).mass_kg);
}

TEST(ParameterMismatch, StreamIsNamedByPositionInTheList) {
  const QuadrotorParams nominal = PaperAirframe();
  ParameterMismatchParams mm;
  mm.random_range = 0.2;
  const QuadrotorParams at0 = ApplyParameterMismatch({mm}, nominal, 8);
  const QuadrotorParams at2 =
      ApplyParameterMismatch({PayloadParams{}, WindParams{}, mm}, nominal, 8);
  EXPECT_NE(at0.mass_kg, at2.mass_kg);
  // The stream is exactly "mismatch/<index>": reproduce the mass delta by hand.
  Rng rng(DeriveStreamSeed(8, "mismatch/2"));
  EXPECT_DOUBLE_EQ(at2.mass_kg, nominal.mass_kg * (1.0 + rng.Uniform(-0.2, 0.2)));
}

}  // namespace
}  // namespace rotorlab
