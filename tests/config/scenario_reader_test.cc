// Scenario files -> ScenarioParams: the shipped scenarios, defaults, overrides (--set) and the
// DumpScenarioYaml round trip (docs/scenario-format.md).

#include "rotorlab/config/scenario_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/sliding_mode_params.h"

namespace rotorlab {
namespace {

// Tests run with the repository root as the working directory.
const std::filesystem::path kScenarioDir = "scenarios";

std::vector<std::filesystem::path> ShippedScenarios() {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarioDir)) {
    if (entry.path().extension() == ".yaml") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// What() of the ConfigError `f` throws, or "" when it does not throw.
template <class F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------- shipped scenarios

TEST(ShippedScenarios, EveryFileParsesAndValidates) {
  const auto files = ShippedScenarios();
  ASSERT_GE(files.size(), 9u);
  std::set<std::string> names;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const ScenarioParams s = LoadScenarioFile(file);
    EXPECT_TRUE(s.Validate().empty());
    EXPECT_EQ(s.name, file.stem().string()) << "name should match the file name";
    EXPECT_FALSE(s.description.empty());
    EXPECT_EQ(ControllerName(s.controller), "dlsdf")
        << "the shipped scenarios fly the proposed controller";
    EXPECT_TRUE(names.insert(s.name).second) << "duplicate scenario name " << s.name;
    // S7 is a 30-s step, the RotorPy cross-check the 4 s of its reference flight.
    const double horizon =
        s.name == "s7-step" ? 30.0 : (s.name == "xcheck-hummingbird-wind" ? 4.0 : 100.0);
    EXPECT_EQ(s.horizon_s, horizon);
  }
}

TEST(ShippedScenarios, MatchSpecTable15_1) {
  const auto load = [](const char* name) {
    return LoadScenarioFile(kScenarioDir / (std::string(name) + ".yaml"));
  };
  {
    const ScenarioParams s = load("s0-nominal");
    ASSERT_TRUE(s.trajectory.Holds<HelixParams>());
    EXPECT_TRUE(s.disturbances.empty());
  }
  {
    const ScenarioParams s = load("s1-paper");
    ASSERT_TRUE(s.trajectory.Holds<HelixParams>());
    const auto& h = s.trajectory.Get<HelixParams>();
    EXPECT_EQ(h.radius_m, 2.0);
    EXPECT_EQ(h.angular_rate_radps, 2.0 * kPi / 25.0);
    EXPECT_EQ(h.z0_m, 1.0);
    EXPECT_EQ(h.climb_rate_mps, 0.1);
    ASSERT_EQ(s.disturbances.size(), 1u);
    const auto& d = s.disturbances[0].Get<PaperRandomParams>();
    EXPECT_EQ(d.start_s, 25.0);
    EXPECT_EQ(d.mean_mps2, Vec3(0.5, -0.4, -0.6));
    EXPECT_EQ(d.sigma_mps2, 0.4);
    EXPECT_EQ(d.hold_s, 0.1);
    EXPECT_EQ(d.filter_tau_s, 0.3);
    EXPECT_EQ(d.yaw_mean_radps2, 0.0);
  }
  {
    const ScenarioParams s = load("s1-strong");
    ASSERT_EQ(s.disturbances.size(), 1u);
    const auto& d = s.disturbances[0].Get<PaperRandomParams>();
    EXPECT_EQ(d.mean_mps2, Vec3(1.5, -1.5, -2.0));
    EXPECT_EQ(d.sigma_mps2, 1.0);
    EXPECT_EQ(d.start_s, 25.0);
  }
  {
    const ScenarioParams s = load("s2-wind");
    ASSERT_EQ(s.disturbances.size(), 1u);
    const auto& w = s.disturbances[0].Get<WindParams>();
    EXPECT_EQ(w.start_s, 25.0);
    EXPECT_EQ(w.mean_wind_mps, Vec3(3, 0, 0));
    EXPECT_EQ(w.drag_coeff_Nspm, Vec3(0.25, 0.25, 0.35));
    EXPECT_EQ(w.gust_amplitude_mps, 4.0);
    EXPECT_EQ(w.gust_direction, Vec3(0, 1, 0));
    EXPECT_EQ(w.gust_start_s, 40.0);
    EXPECT_EQ(w.gust_duration_s, 3.0);
    EXPECT_EQ(w.turbulence, TurbulenceModel::kNone);
  }
  {
    const ScenarioParams s = load("s3-payload");
    ASSERT_EQ(s.disturbances.size(), 1u);
    const auto& p = s.disturbances[0].Get<PayloadParams>();
    EXPECT_EQ(p.added_mass_kg, 0.2);
    EXPECT_EQ(p.start_s, 40.0);
    EXPECT_FALSE(p.release_s.has_value());
  }
  {
    const ScenarioParams s = load("s4-rotor-loss");
    ASSERT_EQ(s.disturbances.size(), 1u);
    const auto& r = s.disturbances[0].Get<RotorLossParams>();
    EXPECT_EQ(r.rotor, 1);
    EXPECT_EQ(r.effectiveness, 0.8);
    EXPECT_EQ(r.start_s, 50.0);
  }
  {
    const ScenarioParams s = load("s5-circle");
    ASSERT_TRUE(s.trajectory.Holds<CircleParams>());
    ASSERT_EQ(s.disturbances.size(), 1u);
    EXPECT_TRUE(s.disturbances[0].Holds<PaperRandomParams>());
  }
  {
    const ScenarioParams s = load("s6-diamond");
    ASSERT_TRUE(s.trajectory.Holds<DiamondParams>());
    EXPECT_EQ(s.trajectory.Get<DiamondParams>().edge_time_s, 5.0);
    ASSERT_EQ(s.disturbances.size(), 1u);
    EXPECT_TRUE(s.disturbances[0].Holds<PaperRandomParams>());
  }
  {
    const ScenarioParams s = load("s7-step");
    ASSERT_TRUE(s.trajectory.Holds<HoverParams>());
    EXPECT_EQ(s.trajectory.Get<HoverParams>().position_m, Vec3(1, 0, 1));
    EXPECT_TRUE(s.disturbances.empty());
    EXPECT_EQ(s.horizon_s, 30.0);
  }
}

// ---------------------------------------------------------------- defaults

TEST(ScenarioDefaults, AbsentKeysKeepStructDefaults) {
  const ScenarioParams s = ParseScenario("name: minimal\n", "minimal.yaml");
  ScenarioParams expected;
  expected.name = "minimal";
  // The dump lists every field in shortest round-trip form, so equal dumps mean equal params.
  EXPECT_EQ(DumpScenarioYaml(s), DumpScenarioYaml(expected));
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.horizon_s, 100.0);
  EXPECT_EQ(s.airframe.name, "paper");
  EXPECT_EQ(s.airframe.mass_kg, 2.75);
  EXPECT_EQ(s.plant.model, PlantModel::kFull);
  EXPECT_TRUE(s.plant.motor_lag);
  EXPECT_EQ(s.rates.physics_hz, 1000.0);
  EXPECT_TRUE(s.trajectory.Holds<HelixParams>());
  EXPECT_TRUE(s.disturbances.empty());
  EXPECT_TRUE(s.controller.Holds<PdParams>());
}

TEST(ScenarioDefaults, PartialSectionsKeepTheOtherFields) {
  const ScenarioParams s = ParseScenario(
      "name: partial\n"
      "trajectory: {type: helix, radius_m: 3}\n"
      "rates: {log_hz: 100}\n"
      "controller: {name: pd, max_tilt_rad: 0.4}\n"
      "disturbances:\n",
      "partial.yaml");
  const auto& h = s.trajectory.Get<HelixParams>();
  EXPECT_EQ(h.radius_m, 3.0);
  EXPECT_EQ(h.z0_m, HelixParams{}.z0_m);
  EXPECT_EQ(h.angular_rate_radps, HelixParams{}.angular_rate_radps);
  EXPECT_EQ(s.rates.log_hz, 100.0);
  EXPECT_EQ(s.rates.inner_hz, RateParams{}.inner_hz);
  const auto& pd = s.controller.Get<PdParams>();
  EXPECT_EQ(pd.max_tilt_rad, 0.4);
  EXPECT_EQ(pd.position_kp, PdParams{}.position_kp);
  EXPECT_TRUE(s.disturbances.empty());
}

TEST(ScenarioDefaults, AirframePresetAndFieldOverrides) {
  const ScenarioParams s = ParseScenario(
      "name: a\nairframe:\n  preset: realistic\n  mass_kg: 3.0\n  inertia_kgm2: [0.07, 0.07, "
      "0.13]\n",
      "a.yaml");
  const QuadrotorParams realistic = RealisticAirframe();
  EXPECT_EQ(s.airframe.name, "realistic");
  EXPECT_EQ(s.airframe.mass_kg, 3.0);
  EXPECT_EQ(s.airframe.inertia_kgm2, Vec3(0.07, 0.07, 0.13));
  EXPECT_EQ(s.airframe.thrust_coeff, realistic.thrust_coeff);
  EXPECT_EQ(s.airframe.rotor_inertia_kgm2, realistic.rotor_inertia_kgm2);

  const ScenarioParams scalar = ParseScenario("name: b\nairframe: realistic\n", "b.yaml");
  EXPECT_EQ(scalar.airframe.thrust_coeff, realistic.thrust_coeff);

  // A mapping without a preset starts from the paper airframe.
  const ScenarioParams no_preset = ParseScenario("name: c\nairframe: {mass_kg: 2.5}\n", "c.yaml");
  EXPECT_EQ(no_preset.airframe.name, "paper");
  EXPECT_EQ(no_preset.airframe.mass_kg, 2.5);
  EXPECT_EQ(no_preset.airframe.thrust_coeff, PaperAirframe().thrust_coeff);
}

TEST(ScenarioDefaults, DisturbanceNamesSelectDefaults) {
  const ScenarioParams s = ParseScenario(
      "name: d\n"
      "disturbances:\n"
      "  - type: paper_random_strong\n"
      "  - type: paper_random_yaw\n"
      "  - {type: paper_random_strong, sigma_mps2: 0.5}\n"
      "  - {type: step_force, start_s: 10, end_s: 20, force_N: [1, 2, 3]}\n"
      "  - {type: step_force, end_s: null}\n"
      "  - {type: wind, turbulence: dryden}\n",
      "d.yaml");
  ASSERT_EQ(s.disturbances.size(), 6u);
  const PaperRandomParams strong = PaperRandomStrong();
  const PaperRandomParams yaw = PaperRandomYaw();
  EXPECT_EQ(s.disturbances[0].Get<PaperRandomParams>().mean_mps2, strong.mean_mps2);
  EXPECT_EQ(s.disturbances[0].Get<PaperRandomParams>().sigma_mps2, strong.sigma_mps2);
  EXPECT_EQ(s.disturbances[1].Get<PaperRandomParams>().yaw_mean_radps2, yaw.yaw_mean_radps2);
  EXPECT_EQ(s.disturbances[2].Get<PaperRandomParams>().sigma_mps2, 0.5);
  EXPECT_EQ(s.disturbances[2].Get<PaperRandomParams>().mean_mps2, strong.mean_mps2);
  const auto& step = s.disturbances[3].Get<StepForceParams>();
  ASSERT_TRUE(step.end_s.has_value());
  EXPECT_EQ(*step.end_s, 20.0);
  EXPECT_EQ(step.force_N, Vec3(1, 2, 3));
  EXPECT_FALSE(s.disturbances[4].Get<StepForceParams>().end_s.has_value());
  EXPECT_EQ(s.disturbances[5].Get<WindParams>().turbulence, TurbulenceModel::kDryden);
}

TEST(ScenarioDefaults, TrajectoryAliasAndShorthands) {
  const ScenarioParams s = ParseScenario(
      "name: e\ntrajectory: {type: step, position_m: [0, 1, 2]}\ncontroller: pd\n", "e.yaml");
  ASSERT_TRUE(s.trajectory.Holds<HoverParams>());
  EXPECT_EQ(s.trajectory.Get<HoverParams>().position_m, Vec3(0, 1, 2));
  EXPECT_TRUE(s.controller.Holds<PdParams>());
}

TEST(ScenarioDefaults, NumberSpellings) {
  const ScenarioParams s = ParseScenario(
      "name: n\nhorizon_s: +1.5e1\nseed: 18446744073709551615\n"
      "initial: {position_m: [.5, -0., 3.]}\n",
      "n.yaml");
  EXPECT_EQ(s.horizon_s, 15.0);
  EXPECT_EQ(s.seed, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(s.initial.position_m, Vec3(0.5, 0.0, 3.0));
  EXPECT_TRUE(std::signbit(s.initial.position_m[1]));
}

// ---------------------------------------------------------------- overrides

TEST(ScenarioOverrides, ScalarVectorAndListIndex) {
  const ScenarioParams s = LoadScenarioFile(
      kScenarioDir / "s1-paper.yaml",
      {"airframe.mass_kg=3", "trajectory.radius_m=1.5", "disturbances.0.start_s=30",
       "controller.x.k=0.7", "seed=7", "plant.model=design"});
  EXPECT_EQ(s.airframe.mass_kg, 3.0);
  EXPECT_EQ(s.airframe.name, "paper");  // the scalar `airframe: paper` became {preset: paper, ...}
  EXPECT_EQ(s.trajectory.Get<HelixParams>().radius_m, 1.5);
  EXPECT_EQ(s.trajectory.Get<HelixParams>().z0_m, 1.0);
  EXPECT_EQ(s.disturbances[0].Get<PaperRandomParams>().start_s, 30.0);
  EXPECT_EQ(s.disturbances[0].Get<PaperRandomParams>().sigma_mps2, 0.4);
  EXPECT_EQ(s.controller.Get<SlidingModeParams>().x.k, 0.7);
  EXPECT_EQ(s.controller.Get<SlidingModeParams>().x.lambda, 0.8);  // the rest of x stays
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.plant.model, PlantModel::kDesign);  // `plant` is absent in the file
}

TEST(ScenarioOverrides, BracketIndexWholeSectionsAndOrder) {
  const ScenarioParams s =
      LoadScenarioFile(kScenarioDir / "s1-paper.yaml",
                       {"disturbances[0].start_s=31", "trajectory={type: circle, radius_m: 3}",
                        "trajectory.height_m=2", "horizon_s=10", "horizon_s=20",
                        "airframe=realistic", "initial.position_m=[0, 0, 0.5]"});
  EXPECT_EQ(s.disturbances[0].Get<PaperRandomParams>().start_s, 31.0);
  const auto& c = s.trajectory.Get<CircleParams>();
  EXPECT_EQ(c.radius_m, 3.0);
  EXPECT_EQ(c.height_m, 2.0);
  EXPECT_EQ(s.horizon_s, 20.0);  // later overrides win
  EXPECT_EQ(s.airframe.name, "realistic");
  EXPECT_EQ(s.initial.position_m, Vec3(0, 0, 0.5));
}

TEST(ScenarioOverrides, ListElementInTheFile) {
  // s0-nominal writes initial.position_m, so one element can be set.
  const ScenarioParams s =
      LoadScenarioFile(kScenarioDir / "s0-nominal.yaml", {"initial.position_m.2=0.5"});
  EXPECT_EQ(s.initial.position_m, Vec3(0, 0, 0.5));
}

TEST(ScenarioOverrides, ReplaceAndClearDisturbances) {
  const ScenarioParams none = LoadScenarioFile(kScenarioDir / "s1-paper.yaml", {"disturbances=[]"});
  EXPECT_TRUE(none.disturbances.empty());
  const ScenarioParams wind = LoadScenarioFile(kScenarioDir / "s0-nominal.yaml",
                                               {"disturbances=[{type: wind, start_s: 5}]"});
  ASSERT_EQ(wind.disturbances.size(), 1u);
  EXPECT_EQ(wind.disturbances[0].Get<WindParams>().start_s, 5.0);
}

TEST(ScenarioOverrides, ErrorsNameTheOverride) {
  const auto path = kScenarioDir / "s1-paper.yaml";
  const auto error = [&](std::string override_text) {
    return ErrorOf([&] { LoadScenarioFile(path, {std::move(override_text)}); });
  };
  EXPECT_EQ(
      error("trajectory.radiuss_m=1")
          .rfind("--set: trajectory.radiuss_m: unknown key; valid keys for a helix trajectory: "
                 "type, center_m, radius_m",
                 0),
      0u)
      << error("trajectory.radiuss_m=1");
  EXPECT_EQ(error("colour=red").rfind("--set: colour: unknown key; valid keys at the top level", 0),
            0u);
  EXPECT_EQ(error("airframe.mass_kg=-1"), "--set: airframe.mass_kg: -1 must be in (0, 1000]");
  EXPECT_EQ(error("horizon_s=abc"), "--set: horizon_s: expected a number, got 'abc'");
  EXPECT_EQ(error("disturbances.3.start_s=1"),
            "--set: disturbances[3].start_s: index 3 out of range: 'disturbances' has 1 entries");
  EXPECT_EQ(error("seed.x=1"), "--set: seed.x: 'seed' is a value, not a mapping");
  EXPECT_EQ(error("horizon_s"),
            "--set: horizon_s: expected dotted.key=value (e.g. airframe.mass_kg=3)");
  EXPECT_EQ(error("a..b=1").rfind("--set: a..b: malformed key", 0), 0u) << error("a..b=1");
  EXPECT_EQ(error("horizon_s=[1").rfind("--set: horizon_s: YAML syntax error in the value", 0), 0u)
      << error("horizon_s=[1");
  EXPECT_EQ(error("trajectory.0=1"), "--set: trajectory[0]: 'trajectory' is not a list");
  EXPECT_EQ(error("initial.position_m.2=0.5"),
            "--set: initial.position_m[2]: 'initial.position_m' is not in the file, so it has no "
            "entries to index; set the whole list instead (initial.position_m=[...])");
  EXPECT_EQ(error("trajectory.center_m=[1, 2]"),
            "--set: trajectory.center_m: expected a list of 3 numbers, got a list of 2");
  EXPECT_EQ(
      error("disturbances.0.rotor=5")
          .rfind("--set: disturbances[0].rotor: unknown key; valid keys for a paper_random", 0),
      0u);
}

// A problem in a file key that an override did not touch still points into the file.
TEST(ScenarioOverrides, FileProblemsKeepTheirLine) {
  const std::string text = "name: x\nhorizon_s: 10\nairframe:\n  mass_kg: -2\n";
  EXPECT_EQ(ErrorOf([&] { ParseScenario(text, "x.yaml", {"horizon_s=20"}); }),
            "x.yaml:4: airframe.mass_kg: -2 must be in (0, 1000]");
}

// ---------------------------------------------------------------- dump round trip

ScenarioParams RoundTrip(const ScenarioParams& s) {
  return ParseScenario(DumpScenarioYaml(s), "dump.yaml");
}

TEST(DumpScenarioYaml, ShippedScenariosRoundTrip) {
  for (const auto& file : ShippedScenarios()) {
    SCOPED_TRACE(file.string());
    const ScenarioParams s = LoadScenarioFile(file);
    const std::string dump = DumpScenarioYaml(s);
    EXPECT_EQ(DumpScenarioYaml(RoundTrip(s)), dump);
    // Fully resolved: every section is written even where the file left it out.
    for (const char* key : {"\nseed: ", "\nhorizon_s: ", "\nairframe:\n  preset: ", "\nplant:\n",
                            "\nrates:\n", "\ninitial:\n", "\ntrajectory:\n  type: ",
                            "\ndisturbances:", "\ncontroller:\n  name: dlsdf\n",
                            "\n  motor_time_constant_s: ", "\n  x:\n    lambda: "}) {
      EXPECT_NE(dump.find(key), std::string::npos) << key;
    }
  }
}

TEST(DumpScenarioYaml, ExactValuesSurvive) {
  ScenarioParams s;
  s.name = "tricky \"name\": with\ttabs, \\ and\nnewlines, ünïcode, # hash";
  s.description = "";
  s.seed = std::numeric_limits<std::uint64_t>::max();
  s.horizon_s = 1.0 / 3.0;
  s.airframe = RealisticAirframe();
  s.airframe.mass_kg = 0.1 + 0.2;  // 0.30000000000000004
  s.airframe.inertia_kgm2 = Vec3(1e-300, 2.5e-3, 2.5e-3);
  s.plant.model = PlantModel::kDesign;
  s.plant.motor_lag = false;
  s.rates.log_hz = 50.0;
  s.initial.start_on_path = true;
  s.initial.position_m = Vec3(-0.0, 123.456789125, -1e-7);
  HelixParams h;
  h.heading_follows_path = true;
  h.phase_rad = kPi;
  s.trajectory = h;
  StepForceParams step;
  step.start_s = 10.0;
  step.end_s = 12.5;
  step.torque_Nm = Vec3(0.01, -0.02, 0.03);
  PayloadParams payload;
  payload.release_s = 60.0;
  WindParams wind;
  wind.turbulence = TurbulenceModel::kDryden;
  RotorLossParams loss;
  loss.rotor = 3;
  s.disturbances = {PaperRandomYaw(),
                    step,
                    payload,
                    wind,
                    loss,
                    ParameterMismatchParams{},
                    GpsOutageParams{},
                    AccelBiasStepParams{},
                    StepForceParams{}};
  PdParams pd;
  pd.attitude_kd = Vec3(25.2, 25.2, 2.0 / 3.0);
  s.controller = pd;

  const std::string dump = DumpScenarioYaml(s);
  const ScenarioParams r = RoundTrip(s);
  EXPECT_EQ(DumpScenarioYaml(r), dump);
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.seed, s.seed);
  EXPECT_EQ(r.horizon_s, s.horizon_s);
  EXPECT_EQ(r.airframe.name, "realistic");
  EXPECT_EQ(r.airframe.mass_kg, s.airframe.mass_kg);
  EXPECT_EQ(r.airframe.inertia_kgm2, s.airframe.inertia_kgm2);
  EXPECT_EQ(r.airframe.drag_coeff, s.airframe.drag_coeff);
  EXPECT_EQ(r.plant.model, PlantModel::kDesign);
  EXPECT_FALSE(r.plant.motor_lag);
  EXPECT_TRUE(r.initial.start_on_path);
  EXPECT_EQ(r.initial.position_m, s.initial.position_m);
  EXPECT_TRUE(std::signbit(r.initial.position_m[0]));
  EXPECT_TRUE(r.trajectory.Get<HelixParams>().heading_follows_path);
  EXPECT_EQ(r.trajectory.Get<HelixParams>().phase_rad, kPi);
  ASSERT_EQ(r.disturbances.size(), s.disturbances.size());
  for (std::size_t i = 0; i < s.disturbances.size(); ++i) {
    EXPECT_EQ(r.disturbances[i].info().params_type, s.disturbances[i].info().params_type) << i;
  }
  EXPECT_EQ(r.disturbances[0].Get<PaperRandomParams>().yaw_mean_radps2, 0.2);
  EXPECT_EQ(r.disturbances[1].Get<StepForceParams>().end_s, std::optional<double>(12.5));
  EXPECT_EQ(r.disturbances[1].Get<StepForceParams>().torque_Nm, step.torque_Nm);
  EXPECT_EQ(r.disturbances[2].Get<PayloadParams>().release_s, std::optional<double>(60.0));
  EXPECT_EQ(r.disturbances[3].Get<WindParams>().turbulence, TurbulenceModel::kDryden);
  EXPECT_EQ(r.disturbances[4].Get<RotorLossParams>().rotor, 3);
  EXPECT_FALSE(r.disturbances[8].Get<StepForceParams>().end_s.has_value());
  EXPECT_EQ(r.controller.Get<PdParams>().attitude_kd, pd.attitude_kd);
  // Shortest round-trip text, not 17 digits.
  EXPECT_NE(dump.find("mass_kg: 0.30000000000000004\n"), std::string::npos);
  EXPECT_NE(dump.find("  hold_s: 0.1\n"), std::string::npos);
}

TEST(DumpScenarioYaml, EveryTrajectoryKindRoundTrips) {
  for (const KindInfo* kind : TrajectoryKind::Registry().All()) {
    SCOPED_TRACE(kind->name);
    ScenarioParams s;
    s.trajectory = TrajectoryConfig(kind->name);
    const std::string dump = DumpScenarioYaml(s);
    const std::string canonical = kind->listed ? kind->name : "hover";
    EXPECT_EQ(kind->written_name, canonical);
    EXPECT_NE(dump.find("trajectory:\n  type: " + canonical + "\n"), std::string::npos);
    const ScenarioParams r = RoundTrip(s);
    EXPECT_EQ(r.trajectory.info().params_type, s.trajectory.info().params_type);
    EXPECT_EQ(r.trajectory.name(), canonical);
    EXPECT_EQ(DumpScenarioYaml(r), dump);
  }
}

TEST(DumpScenarioYaml, EveryDisturbanceKindRoundTrips) {
  for (const KindInfo* kind : DisturbanceKind::Registry().All()) {
    SCOPED_TRACE(kind->name);
    ScenarioParams s;
    s.disturbances = {DisturbanceConfig(kind->name)};
    const ScenarioParams r = RoundTrip(s);
    ASSERT_EQ(r.disturbances.size(), 1u);
    EXPECT_EQ(r.disturbances[0].info().params_type, s.disturbances[0].info().params_type);
    EXPECT_EQ(r.disturbances[0].name(), kind->written_name);
    EXPECT_EQ(DumpScenarioYaml(r), DumpScenarioYaml(s));
  }
}

TEST(DumpScenarioYaml, EveryControllerRoundTrips) {
  for (const ControllerKind* kind : ControllerKinds()) {
    SCOPED_TRACE(kind->name);
    ScenarioParams s;
    s.controller = ControllerConfig(kind->name);
    const ScenarioParams r = RoundTrip(s);
    EXPECT_EQ(ControllerName(r.controller), kind->name);
    EXPECT_EQ(DumpScenarioYaml(r), DumpScenarioYaml(s));
  }
}

// ---------------------------------------------------------------- name tables

TEST(KindTables, ListedNames) {
  EXPECT_EQ(TrajectoryKind::Registry().ListedNames(),
            (std::vector<std::string>{"helix", "circle", "diamond", "hover", "lemniscate"}));
  EXPECT_EQ(TrajectoryKind::Registry().NameList(),
            "helix, circle, diamond, hover, lemniscate (alias: step)");
  EXPECT_EQ(DisturbanceKind::Registry().ListedNames(),
            (std::vector<std::string>{"paper_random", "paper_random_strong", "paper_random_yaw",
                                      "wind", "step_force", "payload", "rotor_loss",
                                      "parameter_mismatch", "gps_outage", "accel_bias_step"}));
  for (const KindInfo* k : DisturbanceKind::Registry().All()) {
    EXPECT_FALSE(k->description.empty()) << k->name;
  }
  for (const KindInfo* k : TrajectoryKind::Registry().All()) {
    EXPECT_FALSE(k->description.empty()) << k->name;
  }
}

// ---------------------------------------------------------------- sensors, estimation, adaptation

// What a rejected parse threw; `thrown` false when it parsed.
struct Rejection {
  bool thrown = false;
  std::string what, file, key, reason;
  int line = 0;
};

Rejection RejectionOf(std::string_view text, const std::vector<std::string>& overrides = {}) {
  Rejection r;
  try {
    ParseScenario(text, "est.yaml", overrides);
  } catch (const ConfigError& e) {
    r = {true, e.what(), e.file(), e.key(), e.reason(), e.line()};
  }
  return r;
}

bool Parses(std::string_view text) {
  return !RejectionOf(text).thrown;
}

TEST(EstimationSections, AbsentSectionsKeepTheDefaults) {
  const ScenarioParams s = ParseScenario("name: m\n", "m.yaml");
  EXPECT_FALSE(s.sensors.noise_free);
  EXPECT_EQ(s.sensors.gps_latency_s, 0.0);
  EXPECT_FALSE(s.sensors.lidar_enabled);
  EXPECT_EQ(s.estimation.state_source, StateSource::kEstimator);
  EXPECT_TRUE(s.estimation.motor_model);
  EXPECT_EQ(s.estimation.observer.kind, ObserverChoice::kPreset);
  EXPECT_EQ(s.estimation.observer.settings.position_bandwidth_radps, 4.0);
  EXPECT_EQ(s.estimation.position_estimator.input, AccelerationInput::kAccelerometer);
  EXPECT_FALSE(s.paper_mode);
}

TEST(EstimationSections, ParsedIntoTheStruct) {
  const ScenarioParams s = ParseScenario(
      "name: est\n"
      "sensors: {noise_free: true, gps_latency_s: 0.05, lidar_enabled: true}\n"
      "estimation:\n"
      "  state_source: truth\n"
      "  observer: {kind: acceleration, accel_filter_radps: 8}\n"
      "  position_estimator: {input: model, estimate_accel_bias: true}\n"
      "paper_mode: true\n"
      "controller: {name: dlsdf, adaptation: {enabled: true, kappa: 2}}\n",
      "est.yaml");
  const SensorParams sensor_defaults;
  EXPECT_TRUE(s.sensors.noise_free);
  EXPECT_EQ(s.sensors.gps_latency_s, 0.05);
  EXPECT_TRUE(s.sensors.lidar_enabled);
  EXPECT_EQ(s.sensors.lidar_hz, sensor_defaults.lidar_hz);  // the rest keep their defaults
  EXPECT_EQ(s.sensors.gyro_sigma_radps, sensor_defaults.gyro_sigma_radps);
  EXPECT_EQ(s.sensors.gps_sigma_m, sensor_defaults.gps_sigma_m);

  EXPECT_EQ(s.estimation.state_source, StateSource::kTruth);
  EXPECT_TRUE(s.estimation.motor_model);
  EXPECT_EQ(s.estimation.observer.kind, ObserverChoice::kAcceleration);
  EXPECT_EQ(s.estimation.observer.settings.accel_filter_radps, 8.0);
  EXPECT_EQ(s.estimation.observer.settings.position_bandwidth_radps,
            ObserverParams{}.position_bandwidth_radps);
  EXPECT_EQ(s.estimation.observer.settings.discretisation, EsoDiscretisation::kEuler);
  EXPECT_EQ(s.estimation.position_estimator.input, AccelerationInput::kModel);
  EXPECT_TRUE(s.estimation.position_estimator.estimate_accel_bias);
  EXPECT_EQ(s.estimation.position_estimator.accel_sigma_mps2,
            PositionEstimatorParams{}.accel_sigma_mps2);
  EXPECT_TRUE(s.paper_mode);

  ASSERT_TRUE(s.controller.Holds<SlidingModeParams>());
  const auto& smc = s.controller.Get<SlidingModeParams>();
  EXPECT_EQ(smc.reaching, ReachingLaw::kSignedDistance);
  EXPECT_TRUE(smc.adaptation.enabled);
  EXPECT_EQ(smc.adaptation.kappa, 2.0);
  EXPECT_EQ(smc.adaptation.gamma_lambda, SlidingAdaptationParams{}.gamma_lambda);
  EXPECT_EQ(smc.x.k, DlsdfDefaults().x.k);  // the gains keep the §7.5 defaults

  // What the run uses: dlsdf is the proposed controller, so paper mode leaves it alone.
  const ResolvedEstimation r = ResolveEstimation(s);
  EXPECT_EQ(r.observer.kind, ObserverKind::kAcceleration);
  EXPECT_EQ(r.state_source, StateSource::kTruth);
  EXPECT_FALSE(r.paper_mode_applied);
}

TEST(EstimationSections, UnknownObserverKey) {
  const Rejection r = RejectionOf("name: e\nestimation:\n  observer:\n    kindd: eso\n");
  ASSERT_TRUE(r.thrown);
  EXPECT_EQ(r.file, "est.yaml");
  EXPECT_EQ(r.line, 4);
  EXPECT_EQ(r.key, "estimation.observer.kindd");
  EXPECT_EQ(r.reason.rfind("unknown key; valid keys", 0), 0u) << r.what;
  for (const char* key : {"kind", "position_bandwidth_radps", "attitude_bandwidth_radps",
                          "accel_filter_radps", "discretisation"}) {
    EXPECT_NE(r.reason.find(key), std::string::npos) << key << " missing from: " << r.what;
  }
}

TEST(EstimationSections, UnknownStateSourceListsTheNames) {
  const Rejection r = RejectionOf("name: e\nestimation:\n  state_source: gps\n");
  ASSERT_TRUE(r.thrown);
  EXPECT_EQ(r.line, 3);
  EXPECT_EQ(r.key, "estimation.state_source");
  EXPECT_EQ(r.reason, "unknown value 'gps'; valid values: estimator, truth") << r.what;
  const Rejection kind = RejectionOf("name: e\nestimation: {observer: {kind: luenberger}}\n");
  ASSERT_TRUE(kind.thrown);
  EXPECT_EQ(kind.key, "estimation.observer.kind");
  EXPECT_EQ(kind.reason,
            "unknown value 'luenberger'; valid values: preset, none, eso, acceleration")
      << kind.what;
}

TEST(EstimationSections, GpsLatencyOutOfRange) {
  const Rejection r = RejectionOf("name: e\nsensors:\n  gps_latency_s: 2\n");
  ASSERT_TRUE(r.thrown);
  EXPECT_EQ(r.line, 3);
  EXPECT_EQ(r.key, "sensors.gps_latency_s");
  EXPECT_EQ(r.reason, "2 must be in [0, 0.5]") << r.what;
  EXPECT_TRUE(Parses("name: e\nsensors:\n  gps_latency_s: 0.5\n"));
}

// ω_o h ≤ 0.1 for the forward-Euler ESO (spec §10.1): 20 rad/s at 100 Hz is 0.2.
TEST(EstimationSections, PositionBandwidthTooHighForTheOuterRate) {
  const std::string file =
      "name: e\ncontroller: dlsdf\nestimation:\n  observer:\n    position_bandwidth_radps: 20\n";
  const Rejection r = RejectionOf(file);
  ASSERT_TRUE(r.thrown);
  EXPECT_EQ(r.key, "estimation.observer.position_bandwidth_radps") << r.what;
  EXPECT_EQ(r.line, 5) << r.what;
  EXPECT_EQ(r.reason.rfind("20: ", 0), 0u) << r.what;
  EXPECT_NE(r.reason.find("omega*outer_dt_s = 0.2 "), std::string::npos) << r.what;
  // 10 rad/s is exactly the limit; the check follows the observer that actually runs.
  EXPECT_TRUE(
      Parses("name: e\ncontroller: dlsdf\n"
             "estimation: {observer: {position_bandwidth_radps: 10}}\n"));
  EXPECT_TRUE(
      Parses("name: e\ncontroller: dlsdf\n"
             "estimation: {observer: {position_bandwidth_radps: 20, discretisation: "
             "zoh}}\n"));
  EXPECT_TRUE(
      Parses("name: e\ncontroller: dlsdf\n"
             "estimation: {observer: {position_bandwidth_radps: 20, kind: acceleration}}\n"));
  EXPECT_TRUE(
      Parses("name: e\ncontroller: fsmc\n"  // preset: no observer for fsmc
             "estimation: {observer: {position_bandwidth_radps: 20}}\n"));
  EXPECT_TRUE(
      Parses("name: e\ncontroller: dlsdf\nrates: {outer_hz: 250}\n"
             "estimation: {observer: {position_bandwidth_radps: 20}}\n"));
}

TEST(EstimationSections, AdaptationNeedsAnObserver) {
  const std::string file = "name: e\ncontroller: {name: fsmc, adaptation: {enabled: true}}\n";
  const Rejection r = RejectionOf(file);
  ASSERT_TRUE(r.thrown);
  EXPECT_EQ(r.key, "controller.adaptation.enabled") << r.what;
  EXPECT_EQ(r.line, 2);
  EXPECT_NE(r.reason.find("observer"), std::string::npos) << r.what;
  EXPECT_TRUE(Parses(file + "estimation: {observer: {kind: eso}}\n"));
  EXPECT_TRUE(Parses("name: e\ncontroller: {name: dlsdf, adaptation: {enabled: true}}\n"));
  const Rejection none = RejectionOf(
      "name: e\ncontroller: {name: dlsdf, adaptation: {enabled: true}}\n"
      "estimation: {observer: {kind: none}}\n");
  ASSERT_TRUE(none.thrown);
  EXPECT_EQ(none.key, "controller.adaptation.enabled") << none.what;
}

TEST(EstimationSections, AdaptationKMinAboveAChannelGain) {
  const Rejection r = RejectionOf(
      "name: e\ncontroller: {name: dlsdf, x: {k: 0.05}, adaptation: {enabled: true}}\n");
  ASSERT_TRUE(r.thrown);
  EXPECT_EQ(r.key, "controller.x.k") << r.what;
  const Rejection kappa =
      RejectionOf("name: e\ncontroller:\n  name: dlsdf\n  adaptation:\n    kappa: -1\n");
  ASSERT_TRUE(kappa.thrown);
  EXPECT_EQ(kappa.key, "controller.adaptation.kappa") << kappa.what;
  EXPECT_EQ(kappa.line, 5);
}

TEST(EstimationSections, LidarRateMustDivideTheOuterRate) {
  const Rejection r = RejectionOf("name: e\nsensors: {lidar_enabled: true, lidar_hz: 30}\n");
  ASSERT_TRUE(r.thrown);
  EXPECT_EQ(r.key, "sensors.lidar_hz") << r.what;
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.reason.rfind("30 must divide rates.outer_hz = 100", 0), 0u) << r.what;
  EXPECT_TRUE(Parses("name: e\nsensors: {lidar_enabled: true, lidar_hz: 25}\n"));
  EXPECT_TRUE(Parses("name: e\nsensors: {lidar_enabled: false, lidar_hz: 30}\n"));
}

TEST(EstimationSections, OverridesOnTheShippedPaperScenario) {
  const auto path = kScenarioDir / "s1-paper.yaml";
  const ScenarioParams base = LoadScenarioFile(path);
  EXPECT_EQ(base.estimation.observer.kind, ObserverChoice::kPreset);

  const ScenarioParams eso = LoadScenarioFile(path, {"estimation.observer.kind=eso"});
  EXPECT_EQ(eso.estimation.observer.kind, ObserverChoice::kEso);
  EXPECT_EQ(eso.estimation.state_source, StateSource::kEstimator);

  const ScenarioParams s = LoadScenarioFile(
      path,
      {"estimation.observer.kind=acceleration", "estimation.observer.accel_filter_radps=7",
       "estimation.state_source=truth", "estimation.position_estimator.input=model",
       "sensors.gps_latency_s=0.08", "sensors={noise_free: true, lidar_enabled: true}",
       "paper_mode=true", "controller.adaptation.enabled=true", "controller.adaptation.kappa=3"});
  EXPECT_EQ(s.estimation.observer.kind, ObserverChoice::kAcceleration);
  EXPECT_EQ(s.estimation.observer.settings.accel_filter_radps, 7.0);
  EXPECT_EQ(s.estimation.state_source, StateSource::kTruth);
  EXPECT_EQ(s.estimation.position_estimator.input, AccelerationInput::kModel);
  // The later whole-section override replaced the earlier latency.
  EXPECT_EQ(s.sensors.gps_latency_s, 0.0);
  EXPECT_TRUE(s.sensors.noise_free);
  EXPECT_TRUE(s.sensors.lidar_enabled);
  EXPECT_TRUE(s.paper_mode);
  const auto& smc = s.controller.Get<SlidingModeParams>();
  EXPECT_TRUE(smc.adaptation.enabled);
  EXPECT_EQ(smc.adaptation.kappa, 3.0);
  EXPECT_EQ(s.disturbances[0].Get<PaperRandomParams>().start_s, 25.0);  // the file's rest

  EXPECT_EQ(ErrorOf([&] { LoadScenarioFile(path, {"estimation.observer.kind=esx"}); }),
            "--set: estimation.observer.kind: unknown value 'esx'; valid values: preset, none, "
            "eso, acceleration");
  EXPECT_EQ(ErrorOf([&] { LoadScenarioFile(path, {"sensors.gps_latency_s=0.6"}); }),
            "--set: sensors.gps_latency_s: 0.6 must be in [0, 0.5]");
  EXPECT_EQ(
      ErrorOf([&] {
        LoadScenarioFile(path, {"controller.name=fsmc", "controller.adaptation.enabled=true"});
      }).rfind("--set: controller.adaptation.enabled: ", 0),
      0u);
}

TEST(DumpScenarioYaml, SensorsEstimationAndAdaptationRoundTrip) {
  ScenarioParams s;
  SensorParams& sn = s.sensors;
  sn.noise_free = true;
  sn.gyro_sigma_radps = 0.1 + 0.2;
  sn.gyro_bias_radps = Vec3(1e-3, -2e-3, 1.0 / 3.0);
  sn.gyro_bias_walk_radps_per_sqrt_s = 1e-5;
  sn.attitude_sigma_rad = 0.003;
  sn.accel_sigma_mps2 = 0.07;
  sn.accel_bias_mps2 = Vec3(0.05, -0.0, 0.02);
  sn.accel_bias_walk_mps2_per_sqrt_s = 3e-4;
  sn.accel_averaging = false;
  sn.gps_sigma_m = Vec3(0.2, 0.25, 0.3);
  sn.gps_latency_s = 0.08;
  sn.lidar_enabled = true;
  sn.lidar_sigma_m = 0.015;
  sn.lidar_hz = 20.0;

  EstimationParams& e = s.estimation;
  e.state_source = StateSource::kTruth;
  e.motor_model = false;
  PositionEstimatorParams& pe = e.position_estimator;
  pe.input = AccelerationInput::kModel;
  pe.accel_sigma_mps2 = 0.06;
  pe.accel_noise_scale = 2.5;
  pe.gps_sigma_m = Vec3(0.11, 0.12, 0.17);
  pe.altimeter_sigma_m = 0.025;
  pe.initial_velocity_sigma_mps = 0.2;
  pe.estimate_accel_bias = true;
  pe.initial_accel_bias_sigma_mps2 = 0.15;
  pe.accel_bias_walk_mps2_per_sqrt_s = 0.004;
  e.observer.kind = ObserverChoice::kAcceleration;
  e.observer.settings.position_bandwidth_radps = 3.5;
  e.observer.settings.attitude_bandwidth_radps = 25.0;
  e.observer.settings.accel_filter_radps = 6.0;
  e.observer.settings.discretisation = EsoDiscretisation::kZoh;
  s.paper_mode = true;

  SlidingModeParams smc = DlsdfDefaults();
  SlidingAdaptationParams& a = smc.adaptation;
  a.enabled = true;
  a.kappa = 2.5;
  a.k_min_position = 0.2;
  a.k_min_attitude = 0.7;
  a.gamma_lambda = 0.4;
  a.d_ref_position_mps2 = 1.5;
  a.d_ref_attitude_radps2 = 6.0;
  a.freeze_error_m = 0.3;
  a.freeze_before_s = 12.0;
  a.lambda_rate_limit = 0.75;
  s.controller = smc;
  ASSERT_TRUE(s.Validate().empty());

  const std::string dump = DumpScenarioYaml(s);
  for (const char* section :
       {"\nsensors:\n", "\nestimation:\n", "\n  observer:\n", "\n  position_estimator:\n",
        "\n  adaptation:\n", "\npaper_mode: true"}) {
    EXPECT_NE(dump.find(section), std::string::npos) << section;
  }
  const ScenarioParams r = RoundTrip(s);
  EXPECT_EQ(DumpScenarioYaml(r), dump);

  const SensorParams& rs = r.sensors;
  EXPECT_EQ(rs.noise_free, sn.noise_free);
  EXPECT_EQ(rs.gyro_sigma_radps, sn.gyro_sigma_radps);
  EXPECT_EQ(rs.gyro_bias_radps, sn.gyro_bias_radps);
  EXPECT_EQ(rs.gyro_bias_walk_radps_per_sqrt_s, sn.gyro_bias_walk_radps_per_sqrt_s);
  EXPECT_EQ(rs.attitude_sigma_rad, sn.attitude_sigma_rad);
  EXPECT_EQ(rs.accel_sigma_mps2, sn.accel_sigma_mps2);
  EXPECT_EQ(rs.accel_bias_mps2, sn.accel_bias_mps2);
  EXPECT_TRUE(std::signbit(rs.accel_bias_mps2[1]));
  EXPECT_EQ(rs.accel_bias_walk_mps2_per_sqrt_s, sn.accel_bias_walk_mps2_per_sqrt_s);
  EXPECT_EQ(rs.accel_averaging, sn.accel_averaging);
  EXPECT_EQ(rs.gps_sigma_m, sn.gps_sigma_m);
  EXPECT_EQ(rs.gps_latency_s, sn.gps_latency_s);
  EXPECT_EQ(rs.lidar_enabled, sn.lidar_enabled);
  EXPECT_EQ(rs.lidar_sigma_m, sn.lidar_sigma_m);
  EXPECT_EQ(rs.lidar_hz, sn.lidar_hz);

  const EstimationParams& re = r.estimation;
  EXPECT_EQ(re.state_source, e.state_source);
  EXPECT_EQ(re.motor_model, e.motor_model);
  const PositionEstimatorParams& rpe = re.position_estimator;
  EXPECT_EQ(rpe.input, pe.input);
  EXPECT_EQ(rpe.accel_sigma_mps2, pe.accel_sigma_mps2);
  EXPECT_EQ(rpe.accel_noise_scale, pe.accel_noise_scale);
  EXPECT_EQ(rpe.gps_sigma_m, pe.gps_sigma_m);
  EXPECT_EQ(rpe.altimeter_sigma_m, pe.altimeter_sigma_m);
  EXPECT_EQ(rpe.initial_velocity_sigma_mps, pe.initial_velocity_sigma_mps);
  EXPECT_EQ(rpe.estimate_accel_bias, pe.estimate_accel_bias);
  EXPECT_EQ(rpe.initial_accel_bias_sigma_mps2, pe.initial_accel_bias_sigma_mps2);
  EXPECT_EQ(rpe.accel_bias_walk_mps2_per_sqrt_s, pe.accel_bias_walk_mps2_per_sqrt_s);
  EXPECT_EQ(re.observer.kind, e.observer.kind);
  EXPECT_EQ(re.observer.settings.position_bandwidth_radps,
            e.observer.settings.position_bandwidth_radps);
  EXPECT_EQ(re.observer.settings.attitude_bandwidth_radps,
            e.observer.settings.attitude_bandwidth_radps);
  EXPECT_EQ(re.observer.settings.accel_filter_radps, e.observer.settings.accel_filter_radps);
  EXPECT_EQ(re.observer.settings.discretisation, e.observer.settings.discretisation);
  EXPECT_EQ(r.paper_mode, s.paper_mode);

  ASSERT_TRUE(r.controller.Holds<SlidingModeParams>());
  const SlidingAdaptationParams& ra = r.controller.Get<SlidingModeParams>().adaptation;
  EXPECT_EQ(ra.enabled, a.enabled);
  EXPECT_EQ(ra.kappa, a.kappa);
  EXPECT_EQ(ra.k_min_position, a.k_min_position);
  EXPECT_EQ(ra.k_min_attitude, a.k_min_attitude);
  EXPECT_EQ(ra.gamma_lambda, a.gamma_lambda);
  EXPECT_EQ(ra.d_ref_position_mps2, a.d_ref_position_mps2);
  EXPECT_EQ(ra.d_ref_attitude_radps2, a.d_ref_attitude_radps2);
  EXPECT_EQ(ra.freeze_error_m, a.freeze_error_m);
  EXPECT_EQ(ra.freeze_before_s, a.freeze_before_s);
  EXPECT_EQ(ra.lambda_rate_limit, a.lambda_rate_limit);

  // Every other enum value survives too.
  ScenarioParams t;
  t.estimation.observer.kind = ObserverChoice::kNone;
  EXPECT_EQ(RoundTrip(t).estimation.observer.kind, ObserverChoice::kNone);
  t.estimation.observer.kind = ObserverChoice::kEso;
  EXPECT_EQ(RoundTrip(t).estimation.observer.kind, ObserverChoice::kEso);
}

}  // namespace
}  // namespace rotorlab

// ---------------------------------------------------------------- issue 19: layouts, aero, battery

namespace rotorlab {
namespace {

TEST(AirframeGeometry, MatrixFieldReadsAndRoundTrips) {
  const std::string text =
      "name: g\n"
      "airframe:\n"
      "  preset: hummingbird\n"
      "  rotor_layout: explicit\n"
      "  rotor_positions_m: [[0.15, 0.1, 0.01], [0.12, -0.14, 0], [-0.1, -0.11, -0.01], "
      "[-0.13, 0.12, 0.02]]\n"
      "  rotor_directions: [1, -1, 1, -1]\n"
      "aero: {enabled: true, blade_flapping: false}\n"
      "ground_effect: {enabled: true, ground_height_m: 0.5}\n"
      "battery: {enabled: true, cell_count: 3, capacity_mAh: 2100}\n";
  const ScenarioParams s = ParseScenario(text, "g.yaml");
  EXPECT_EQ(s.airframe.name, "hummingbird");
  EXPECT_EQ(s.airframe.rotor_layout, RotorLayout::kExplicit);
  EXPECT_EQ(s.airframe.rotor_positions_m(1, 1), -0.14);
  EXPECT_EQ(s.airframe.rotor_positions_m(3, 2), 0.02);
  EXPECT_TRUE(s.aero.enabled);
  EXPECT_FALSE(s.aero.blade_flapping);
  EXPECT_EQ(s.ground_effect.ground_height_m, 0.5);
  EXPECT_EQ(s.battery.cell_count, 3);
  const std::string dump = DumpScenarioYaml(s);
  EXPECT_NE(dump.find("  rotor_positions_m: [[0.15, 0.1, 0.01], [0.12, -0.14, 0], "
                      "[-0.1, -0.11, -0.01], [-0.13, 0.12, 0.02]]\n"),
            std::string::npos)
      << dump;
  EXPECT_NE(dump.find("\naero:\n  enabled: true\n"), std::string::npos) << dump;
  EXPECT_NE(dump.find("\nground_effect:\n"), std::string::npos) << dump;
  EXPECT_NE(dump.find("  ocv_per_cell_V: [3.27, 3.69"), std::string::npos) << dump;
  EXPECT_EQ(DumpScenarioYaml(RoundTrip(s)), dump);
  // Overrides address rows and entries.
  const ScenarioParams o = ParseScenario(
      text, "g.yaml",
      {"airframe.rotor_positions_m[2]=[-0.1, -0.12, 0]", "airframe.rotor_positions_m.0.2=0"});
  EXPECT_EQ(o.airframe.rotor_positions_m(2, 1), -0.12);
  EXPECT_EQ(o.airframe.rotor_positions_m(0, 2), 0.0);
}

TEST(AirframeGeometry, BadMatricesAndLayoutsNameTheKey) {
  auto error = [](const std::string& airframe_lines) {
    return ErrorOf([&] {
      ParseScenario("name: g\nairframe:\n  rotor_layout: explicit\n" + airframe_lines, "g.yaml");
    });
  };
  EXPECT_EQ(error("  rotor_positions_m: [[1, 0, 0], [0, 1, 0], [-1, 0, 0]]\n"),
            "g.yaml:4: airframe.rotor_positions_m: expected a list of 4 lists of 3 numbers, got a "
            "list of 3");
  EXPECT_EQ(error("  rotor_positions_m: [[1, 0, 0], [0, 1], [-1, 0, 0], [0, -1, 0]]\n"),
            "g.yaml:4: airframe.rotor_positions_m[1]: expected a list of 3 numbers, got a list "
            "of 2");
  EXPECT_EQ(error("  rotor_positions_m: [[1, 0, 0], [0, 1, x], [-1, 0, 0], [0, -1, 0]]\n"),
            "g.yaml:4: airframe.rotor_positions_m[1][2]: expected a number, got 'x'");
  EXPECT_EQ(
      error("  rotor_positions_m: 3\n"),
      "g.yaml:4: airframe.rotor_positions_m: expected a list of 4 lists of 3 numbers, got '3'");
  EXPECT_EQ(ErrorOf([] { ParseScenario("name: g\nairframe: {rotor_layout: hexa}\n", "g.yaml"); }),
            "g.yaml:2: airframe.rotor_layout: unknown value 'hexa'; valid values: plus, x, "
            "explicit");
  // A line of rotors: refused naming the keys, at the positions' line.
  const std::string line =
      error("  rotor_positions_m: [[0.2, 0, 0], [0.1, 0, 0], [-0.1, 0, 0], [-0.2, 0, 0]]\n");
  EXPECT_EQ(line.rfind("g.yaml:4: airframe.rotor_positions_m: ", 0), 0u) << line;
  EXPECT_NE(line.find("allocation matrix is singular"), std::string::npos) << line;
  EXPECT_NE(line.find("rotor_directions"), std::string::npos) << line;
  const std::string same = ErrorOf(
      [] { ParseScenario("name: g\nairframe: {rotor_directions: [1, 1, 1, 1]}\n", "g.yaml"); });
  EXPECT_EQ(
      same.rfind("g.yaml:2: airframe.rotor_directions: [1, 1, 1, 1]: with rotor_layout plus", 0),
      0u)
      << same;
  EXPECT_EQ(ErrorOf([] { ParseScenario("name: g\nbattery: {cell_count: 0}\n", "g.yaml"); }),
            "g.yaml:2: battery.cell_count: 0 must be in [1, 100]");
}

}  // namespace
}  // namespace rotorlab
