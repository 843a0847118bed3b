// The contract every registered controller must meet (architecture.md, habit 2). It runs over the
// whole registry, so a new controller is covered the moment it is registered.
#include <gtest/gtest.h>

#include <cmath>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/pd_params.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/core/rotation.h"

namespace rotorlab {
namespace {

ControllerContext Context() {
  ControllerContext c;
  c.model = PaperAirframe();
  return c;
}

ControlInput HoverInput(const Vec3& p = Vec3(0, 0, 1)) {
  ControlInput in;
  in.t = 0.0;
  in.outer_tick = true;
  in.state.p_W = p;
  in.ref.p_W = p;
  return in;
}

// Runs n inner ticks with the outer loop every 5th, state held fixed.
Command RunTicks(Controller& c, ControlInput in, int n) {
  Command cmd;
  for (int i = 0; i < n; ++i) {
    in.t = 0.002 * i;
    in.outer_tick = (i % 5 == 0);
    cmd = c.Compute(in);
  }
  return cmd;
}

// Each registered kind with its defaults.
class ControllerContract : public ::testing::TestWithParam<const ControllerKind*> {
 protected:
  static ControllerConfig Defaults() { return ControllerConfig(ParamsValue(*GetParam())); }
};

TEST_P(ControllerContract, HoverGivesHoverThrustAndZeroTorque) {
  auto c = MakeController(Defaults(), Context());
  const Command cmd = RunTicks(*c, HoverInput(), 50);
  EXPECT_NEAR(cmd.thrust_N, PaperAirframe().hover_thrust_N(), 1e-9);
  EXPECT_LT(cmd.tau_B.norm(), 1e-12);
}

TEST_P(ControllerContract, FiniteForFiniteInputs) {
  auto c = MakeController(Defaults(), Context());
  ControlInput in = HoverInput();
  for (int i = 0; i < 200; ++i) {
    in.state.p_W = Vec3(std::sin(i), std::cos(3 * i), 1 + 0.5 * std::sin(0.1 * i)) * 5.0;
    in.state.v_W = Vec3(std::cos(i), -std::sin(i), 0.3) * 3.0;
    in.state.euler = Vec3(0.4 * std::sin(i), -0.4 * std::cos(i), 3.0 * std::sin(0.7 * i));
    in.state.w_B = Vec3(std::sin(2 * i), std::cos(5 * i), 0.5) * 2.0;
    in.ref.a_W = Vec3(0.1, -0.2, 0.3);
    in.outer_tick = (i % 5 == 0);
    const Command cmd = c->Compute(in);
    ASSERT_TRUE(std::isfinite(cmd.thrust_N));
    ASSERT_TRUE(cmd.tau_B.allFinite());
    ASSERT_GE(cmd.thrust_N, 0.0);
  }
}

TEST_P(ControllerContract, CloneIsBitIdentical) {
  auto a = MakeController(Defaults(), Context());
  ControlInput in = HoverInput();
  in.state.p_W = Vec3(0.3, -0.2, 0.8);
  RunTicks(*a, in, 17);
  auto b = a->Clone();
  for (int i = 0; i < 30; ++i) {
    in.outer_tick = (i % 5 == 0);
    in.state.p_W.x() += 0.001;
    const Command ca = a->Compute(in), cb = b->Compute(in);
    ASSERT_EQ(ca.thrust_N, cb.thrust_N);
    ASSERT_EQ(ca.tau_B, cb.tau_B);
  }
}

TEST_P(ControllerContract, ResetRestoresFirstStepBehaviour) {
  auto c = MakeController(Defaults(), Context());
  ControlInput in = HoverInput();
  in.state.p_W = Vec3(0.5, 0.5, 0.5);
  const Command first = c->Compute(in);
  RunTicks(*c, in, 40);
  c->Reset();
  const Command again = c->Compute(in);
  EXPECT_EQ(first.thrust_N, again.thrust_N);
  EXPECT_EQ(first.tau_B, again.tau_B);
}

TEST_P(ControllerContract, PositionErrorGivesCorrectingCommand) {
  // Vehicle 0.1 m below the reference: more thrust. 0.1 m behind in x: pitch torque toward +x
  // after the outer loop has run (positive theta tilts thrust toward +x, spec §0).
  {
    auto c = MakeController(Defaults(), Context());
    ControlInput in = HoverInput();
    in.state.p_W.z() -= 0.1;
    const Command cmd = RunTicks(*c, in, 10);
    EXPECT_GT(cmd.thrust_N, PaperAirframe().hover_thrust_N());
  }
  {
    auto c = MakeController(Defaults(), Context());
    ControlInput in = HoverInput();
    in.state.p_W.x() -= 0.1;
    const Command cmd = c->Compute(in);
    EXPECT_GT(cmd.tau_B.y(), 0.0);
  }
  {
    auto c = MakeController(Defaults(), Context());
    ControlInput in = HoverInput();
    in.state.p_W.y() -= 0.1;  // needs thrust toward +y: negative roll
    const Command cmd = c->Compute(in);
    EXPECT_LT(cmd.tau_B.x(), 0.0);
  }
  {
    auto c = MakeController(Defaults(), Context());
    ControlInput in = HoverInput();
    in.ref.yaw = 0.2;
    const Command cmd = c->Compute(in);
    EXPECT_GT(cmd.tau_B.z(), 0.0);
  }
}

TEST_P(ControllerContract, LargeErrorsRespectThrustLimitsOfTheModel) {
  auto c = MakeController(Defaults(), Context());
  ControlInput in = HoverInput();
  in.state.p_W = Vec3(-50, 40, -30);
  const Command cmd = RunTicks(*c, in, 25);
  EXPECT_TRUE(std::isfinite(cmd.thrust_N));
  EXPECT_GE(cmd.thrust_N, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Registry, ControllerContract, ::testing::ValuesIn(ControllerKinds()),
                         [](const auto& param_info) { return param_info.param->name; });

TEST(ControllerRegistry, NamesAreUniqueAndRoundTrip) {
  for (const ControllerKind* kind : ControllerKinds()) {
    EXPECT_EQ(FindController(kind->name), kind);
    const ControllerConfig defaults(kind->name);
    EXPECT_EQ(ControllerName(defaults), kind->name);
    EXPECT_TRUE(defaults.Validate().empty()) << kind->name;
    EXPECT_FALSE(kind->description.empty());
    EXPECT_EQ(kind->origin, "built-in");
  }
  EXPECT_EQ(FindController("no-such-controller"), nullptr);
  // Only the paper's proposed method is flagged (the observer preset and paper mode use it).
  EXPECT_TRUE(FindController("dlsdf")->proposed_method);
  EXPECT_FALSE(FindController("fsmc")->proposed_method);
}

TEST(ControllerRegistry, ASecondKindWithATakenNameIsRefused) {
  KindRegistry<ControllerKind> registry("controller");
  RegisterBuiltinControllers(registry);
  EXPECT_THROW(
      RegisterController<PdParams>(registry, {.name = "pd", .description = "again", .make = {}}),
      KindError);
}

TEST(ControllerRegistry, TheSlidingFamilyIsNamedByItsReachingLaw) {
  // Four kinds share SlidingModeParams; each claims the values with its own reaching law.
  EXPECT_EQ(ControllerConfig{DlsdfDefaults()}.name(), "dlsdf");
  EXPECT_EQ(ControllerConfig{SmcDefaults()}.name(), "smc");
  EXPECT_EQ(ControllerConfig{SmcSatDefaults()}.name(), "smc_sat");
  const ControllerConfig fsmc(FsmcDefaults());
  EXPECT_EQ(fsmc.name(), "fsmc");
  EXPECT_TRUE(fsmc.Validate().empty());
  // The name fixes the reaching law: another law under the name is refused.
  const ControllerConfig wrong("fsmc", SmcDefaults());
  ASSERT_EQ(wrong.Validate().size(), 1u);
  EXPECT_EQ(wrong.Validate()[0].key, "reaching");
}

}  // namespace
}  // namespace rotorlab
