// Regression invariants T-R1 ... T-R5 (spec §17.5) on the shipped scenario files with fixed seeds,
// plus the estimator's accuracy on the helix (spec §9 "measured performance"). Generous tolerances:
// these guard the qualitative outcomes of spec §15.3, not bit-exact numbers.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "rotorlab/config/scenario_reader.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/metrics/control_metrics.h"
#include "rotorlab/metrics/deviation.h"
#include "rotorlab/metrics/estimation_metrics.h"
#include "rotorlab/metrics/tracking_metrics.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

ScenarioParams Load(const std::string& name) {
  return LoadScenarioFile("scenarios/" + name + ".yaml");  // tests run from the repository root
}

struct Preset {
  const char* name;
  SlidingModeParams (*defaults)();
};
constexpr Preset kPresets[] = {
    {"smc", SmcDefaults}, {"fsmc", FsmcDefaults}, {"dlsdf", DlsdfDefaults}};

SimLog RunScenario(const ScenarioParams& s, SimResult* result = nullptr) {
  EXPECT_TRUE(s.Validate().empty()) << s.name;
  auto controller = MakeScenarioController(s);
  SimLog log;
  const SimResult r = Simulate(s, *controller, log);
  if (result) *result = r;
  return log;
}

double SteadyStateErrorM(const SimLog& log) {
  const auto sse = ComputeSteadyStateError(log, MetricOptions{});
  EXPECT_TRUE(sse.has_value());
  return sse ? sse->rms_m : 1e9;
}

// T-R1: S7 step, noise-free: no divergence, settling < 10 s, OS < 10 %, final error < 1 cm.
TEST(RegressionTR1, StepSettlesForEveryPreset) {
  for (const Preset& preset : kPresets) {
    ScenarioParams s = Load("s7-step");
    ASSERT_TRUE(s.sensors.noise_free) << "S7 is the noise-free transient scenario";
    s.controller = preset.defaults();
    SimResult r;
    const SimLog log = RunScenario(s, &r);
    ASSERT_EQ(r.status.exit, SimExit::kCompleted) << preset.name;
    const MetricOptions options;
    const auto ts = ComputeStepSettlingTime(log, ErrorChannel::kX, options);
    const auto tz = ComputeStepSettlingTime(log, ErrorChannel::kZ, options);
    ASSERT_TRUE(ts && tz) << preset.name;
    EXPECT_LT(*ts, 10.0) << preset.name;
    EXPECT_LT(*tz, 10.0) << preset.name;
    const auto os_x = ComputeStepOvershoot(log, ErrorChannel::kX, options);
    const auto os_z = ComputeStepOvershoot(log, ErrorChannel::kZ, options);
    ASSERT_TRUE(os_x && os_z) << preset.name;
    EXPECT_LT(*os_x, 10.0) << preset.name;
    EXPECT_LT(*os_z, 10.0) << preset.name;
    const std::size_t last = log.rows() - 1;
    const double ex = log.at(last, LogColumn::kXRef) - log.at(last, LogColumn::kX);
    const double ez = log.at(last, LogColumn::kZRef) - log.at(last, LogColumn::kZ);
    EXPECT_LT(std::hypot(ex, ez), 0.01) << preset.name;
    std::printf("[T-R1 %s] t_s x %.2f s z %.2f s, OS x %.2f %% z %.2f %%\n", preset.name, *ts, *tz,
                *os_x, *os_z);
  }
}

// T-R2: S0 noise-free with the true state: SSE < 1 cm for C-FSMC and C-DLSDF.
TEST(RegressionTR2, NominalHelixWithTruthTracksToACentimetre) {
  for (const Preset& preset : {kPresets[1], kPresets[2]}) {
    ScenarioParams s = Load("s0-nominal");
    s.controller = preset.defaults();
    s.sensors.noise_free = true;
    s.estimation.state_source = StateSource::kTruth;
    SimResult r;
    const SimLog log = RunScenario(s, &r);
    ASSERT_EQ(r.status.exit, SimExit::kCompleted) << preset.name;
    EXPECT_LT(SteadyStateErrorM(log), 0.01) << preset.name;
  }
}

// T-R3: S1 with the fair presets (PE for all, motor lag on): C-DLSDF has no deviation and SSE <
// 0.15 m; C-FSMC (no DO) has SSE > 2× C-DLSDF; CH(C-SMC) > 5 CH(C-FSMC).
TEST(RegressionTR3, PaperOrderingOnS1) {
  double sse[3], ch[3];
  std::vector<DeviationInterval> deviations[3];
  for (int i = 0; i < 3; ++i) {
    ScenarioParams s = Load("s1-paper");
    s.controller = kPresets[i].defaults();
    SimResult r;
    const SimLog log = RunScenario(s, &r);
    ASSERT_EQ(r.status.exit, SimExit::kCompleted) << kPresets[i].name;
    sse[i] = SteadyStateErrorM(log);
    const auto c = ComputeChattering(log, MetricOptions{});
    ASSERT_TRUE(c.has_value());
    ch[i] = *c;
    const auto dev = DetectDeviations(log, MetricOptions{});
    ASSERT_TRUE(dev.has_value());
    deviations[i] = *dev;
    std::printf("[T-R3 %s] SSE %.3f m, chattering %.2f %%, %zu deviation(s)\n", kPresets[i].name,
                sse[i], ch[i], deviations[i].size());
  }
  EXPECT_TRUE(deviations[2].empty());
  EXPECT_LT(sse[2], 0.15);
  EXPECT_GT(sse[1], 2.0 * sse[2]);
  EXPECT_GT(ch[0], 5.0 * ch[1]);
}

// T-R4: with equal DO settings the SDF and FSMC reaching laws give closed-loop ISE_pos within 5 %.
TEST(RegressionTR4, SignedDistanceAndFuzzyAgreeWithTheSameObserver) {
  double ise[2];
  for (int i = 0; i < 2; ++i) {
    ScenarioParams s = Load("s1-paper");
    s.controller = kPresets[i + 1].defaults();
    s.estimation.observer.kind = ObserverChoice::kEso;
    const SimLog log = RunScenario(s);
    const auto stats = ComputeErrorStats(log, ErrorSignal::kPositionNorm);
    ASSERT_TRUE(stats.has_value());
    ise[i] = stats->ise;
  }
  std::printf("[T-R4] ISE_pos fsmc %.4f, dlsdf %.4f m^2 s\n", ise[0], ise[1]);
  EXPECT_NEAR(ise[1], ise[0], 0.05 * ise[0]);
}

// T-R5: nothing diverges for inner-loop periods of 1, 2 and 4 ms, motor lag on or off, on S1 with
// every preset. At 4 ms the 100-Hz outer loop is not a whole number of inner ticks, so that case
// runs the outer loop at 50 Hz, and the attitude ESO (ω_o h = 0.12 > 0.1) with the exact ZOH
// discretisation.
TEST(RegressionTR5, NoDivergenceAcrossInnerRatesAndMotorLag) {
  for (double inner_hz : {1000.0, 500.0, 250.0}) {
    for (bool lag : {true, false}) {
      for (const Preset& preset : kPresets) {
        ScenarioParams s = Load("s1-paper");
        s.horizon_s = 40.0;
        s.rates.log_hz = 100.0;
        s.rates.inner_hz = inner_hz;
        if (inner_hz == 250.0) {
          s.rates.outer_hz = 50.0;
          s.estimation.observer.settings.discretisation = EsoDiscretisation::kZoh;
        }
        s.plant.motor_lag = lag;
        s.controller = preset.defaults();
        SimResult r;
        const SimLog log = RunScenario(s, &r);
        EXPECT_EQ(r.status.exit, SimExit::kCompleted)
            << preset.name << " inner " << inner_hz << " Hz, lag " << lag << ": "
            << DivergenceReasonName(r.status.reason) << " at " << r.status.end_time_s << " s";
        EXPECT_LT(SteadyStateErrorM(log), 1.0) << preset.name << " inner " << inner_hz;
      }
    }
  }
}

// Spec §9 "measured performance" on the helix with default noise: RMS position error
// 0.025/0.027/0.038 m, velocity ≈ 0.012 m/s. Allow twice that.
TEST(EstimatorAccuracy, HelixRmsErrorsNearTheSpecFigures) {
  ScenarioParams s = Load("s0-nominal");
  s.controller = DlsdfDefaults();
  const SimLog log = RunScenario(s);
  const PositionEstimateRms rms = ComputePositionEstimateRms(log);
  const double spec_p[3] = {0.025, 0.027, 0.038};
  for (int a = 0; a < 3; ++a) {
    ASSERT_TRUE(rms.position_m[a] && rms.velocity_mps[a]);
    std::printf("[PE] axis %d: RMS p %.4f m, v %.4f m/s\n", a, *rms.position_m[a],
                *rms.velocity_mps[a]);
    EXPECT_LT(*rms.position_m[a], 2.0 * spec_p[a]) << a;
    EXPECT_LT(*rms.velocity_mps[a], 0.05) << a;
  }
}

}  // namespace
}  // namespace rotorlab
