// Every shipped scenario S0-S7 (spec §15.1) runs with each paper preset C-SMC, C-FSMC, C-DLSDF
// (spec §15.2), in the fair setup and in paper mode: no run diverges, and C-DLSDF (PE + LESO) ends
// every scenario within 0.2 m (spec §16.2 reports 0.05-0.13 m).

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/experiment/run_scoring.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

constexpr const char* kScenarios[] = {"s0-nominal", "s1-paper",   "s1-strong",
                                      "s2-wind",    "s3-payload", "s4-rotor-loss",
                                      "s5-circle",  "s6-diamond", "s7-step"};

struct Preset {
  const char* name;
  SlidingModeParams (*defaults)();
};
constexpr Preset kPresets[] = {
    {"smc", SmcDefaults}, {"fsmc", FsmcDefaults}, {"dlsdf", DlsdfDefaults}};

class ScenarioPresets : public ::testing::TestWithParam<bool> {};

TEST_P(ScenarioPresets, EveryScenarioRunsWithEveryPreset) {
  const bool paper_mode = GetParam();
  for (const char* name : kScenarios) {
    for (const Preset& preset : kPresets) {
      ScenarioParams s = LoadScenarioFile(std::string("scenarios/") + name + ".yaml");
      s.controller = preset.defaults();
      s.paper_mode = paper_mode;
      s.rates.log_hz = 100.0;  // enough for SSE; keeps the test light
      ASSERT_TRUE(s.Validate().empty()) << name << " " << preset.name;
      auto controller = MakeScenarioController(s);
      SimLog log;
      const SimResult r = Simulate(s, *controller, log);
      ASSERT_EQ(r.status.exit, SimExit::kCompleted)
          << name << " " << preset.name << ": " << DivergenceReasonName(r.status.reason);
      const auto sse = FindMetric(ScoreRun(s, log), "steady_state_error_m");
      ASSERT_TRUE(sse) << name << " " << preset.name;
      std::printf("[%s%s %s] SSE %.3f m\n", paper_mode ? "paper " : "", name, preset.name, *sse);
      if (std::string(preset.name) == "dlsdf") {
        EXPECT_LT(*sse, 0.2) << name;
      }
    }
  }
}

// The baselines with the estimator and the observer (spec §15.2 ablations): on S3 (0.2 kg payload
// from 40 s) every baseline completes with and without the LESO, and the observer removes most of
// the payload's steady-state error (none of them has an integrator on position except pid).
TEST(BaselinesWithObserver, LesoReducesThePayloadErrorOfEveryBaseline) {
  for (const char* name : {"pd", "pid", "lqr", "se3", "stsmc"}) {
    double sse[2];
    for (int with_observer = 0; with_observer < 2; ++with_observer) {
      ScenarioParams s =
          LoadScenarioFile("scenarios/s3-payload.yaml", {std::string("controller=") + name});
      s.estimation.observer.kind = with_observer ? ObserverChoice::kEso : ObserverChoice::kNone;
      s.rates.log_hz = 100.0;
      ASSERT_TRUE(s.Validate().empty()) << name;
      auto controller = MakeScenarioController(s);
      SimLog log;
      const SimResult r = Simulate(s, *controller, log);
      ASSERT_EQ(r.status.exit, SimExit::kCompleted) << name << " observer " << with_observer;
      const auto value = FindMetric(ScoreRun(s, log), "steady_state_error_m");
      ASSERT_TRUE(value) << name;
      sse[with_observer] = *value;
    }
    std::printf("[S3 %s] SSE without DO %.3f m, with LESO %.3f m\n", name, sse[0], sse[1]);
    EXPECT_LT(sse[1], 0.1) << name;
    EXPECT_LE(sse[1], sse[0] + 0.005) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(FairAndPaperMode, ScenarioPresets, ::testing::Values(false, true));

}  // namespace
}  // namespace rotorlab
