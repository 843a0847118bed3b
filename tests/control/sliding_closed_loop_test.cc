// Closed loop: SMC, FSMC and DLSDF-SMC on the default scenario (S0 helix from rest at the origin,
// 1 kHz RK4, 500 Hz inner / 100 Hz outer loop, truth states, motor lag on, no disturbance), 60 s.
// The steady-state error is the RMS of ‖p − p_ref‖ over the last 10 s (spec T-R2: < 1 cm for FSMC
// and DLSDF; < 2 cm for every family).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rotorlab/control/sliding_mode_controller.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

struct ClosedLoopCase {
  const char* name;
  SlidingModeParams (*params)();
  double max_steady_rms_m;
  // M2 chattering bounds [%]: the discontinuous SMC chatters (≈ 9 % in the reference simulation,
  // §16.2 S7), the boundary-layer and fuzzy laws do not.
  double min_chattering_pct, max_chattering_pct;
};

struct RunSummary {
  SimResult result;
  double steady_rms_m = 0.0;
  double max_tilt_rad = 0.0;
  double chattering_pct = 0.0;  // spec §14 M2 over the last 10 s
};

// §14 M2: CH = 100 sqrt(mean_{i,t} (Ω_i − Ω̄_i)²)/mean_{i,t} Ω̄_i, Ω̄ the centred 0.2 s moving
// average of the 1 kHz log; rows [begin, end) are the evaluation window (T_w/2 inside the log).
double ChatteringPercent(const SimLog& log, std::size_t begin, std::size_t end, std::size_t half) {
  const LogColumn cols[] = {LogColumn::kOmega1, LogColumn::kOmega2, LogColumn::kOmega3,
                            LogColumn::kOmega4};
  double sq = 0.0, mean = 0.0;
  std::size_t n = 0;
  for (LogColumn c : cols) {
    const auto w = log.column(c);
    double window = 0.0;
    for (std::size_t j = begin - half; j <= begin + half; ++j) window += w[j];
    for (std::size_t i = begin; i < end; ++i) {
      if (i > begin) window += w[i + half] - w[i - half - 1];
      const double avg = window / static_cast<double>(2 * half + 1);
      sq += (w[i] - avg) * (w[i] - avg);
      mean += avg;
      ++n;
    }
  }
  return 100.0 * std::sqrt(sq / n) / (mean / n);
}

RunSummary RunHelix(const SlidingModeParams& params) {
  ScenarioParams scenario;  // defaults: helix, paper airframe, no disturbance
  scenario.estimation.state_source = StateSource::kTruth;
  scenario.horizon_s = 60.0;
  EXPECT_TRUE(scenario.Validate().empty());
  auto controller = MakeSlidingModeController(params, MakeControllerContext(scenario));
  SimLog log;
  RunSummary out;
  out.result = Simulate(scenario, *controller, log);
  const auto t = log.column(LogColumn::kT);
  double sum = 0.0;
  int n = 0;
  std::size_t first = log.rows();
  for (std::size_t i = 0; i < log.rows(); ++i) {
    out.max_tilt_rad = std::max(out.max_tilt_rad, std::max(std::abs(log.at(i, LogColumn::kPhi)),
                                                           std::abs(log.at(i, LogColumn::kTheta))));
    if (t[i] < scenario.horizon_s - 10.0 - 1e-9) continue;
    const Vec3 p(log.at(i, LogColumn::kX), log.at(i, LogColumn::kY), log.at(i, LogColumn::kZ));
    const Vec3 r(log.at(i, LogColumn::kXRef), log.at(i, LogColumn::kYRef),
                 log.at(i, LogColumn::kZRef));
    sum += (p - r).squaredNorm();
    first = std::min(first, i);
    ++n;
  }
  out.steady_rms_m = std::sqrt(sum / n);
  out.chattering_pct = ChatteringPercent(log, first + 100, log.rows() - 100, 100);
  return out;
}

class SlidingClosedLoop : public ::testing::TestWithParam<ClosedLoopCase> {};

TEST_P(SlidingClosedLoop, TracksTheHelix) {
  const ClosedLoopCase& c = GetParam();
  const RunSummary s = RunHelix(c.params());
  ASSERT_EQ(s.result.status.exit, SimExit::kCompleted) << SimExitName(s.result.status.exit);
  std::printf(
      "[%s] steady-state RMS |p - p_ref| (50-60 s) = %.6f mm, max tilt = %.1f deg, "
      "chattering (M2, 50-60 s) = %.2e %%, saturated inner ticks = %lld\n",
      c.name, 1e3 * s.steady_rms_m, s.max_tilt_rad * 180.0 / kPi, s.chattering_pct,
      static_cast<long long>(s.result.saturated_ticks));
  RecordProperty("steady_rms_mm", std::to_string(1e3 * s.steady_rms_m));
  EXPECT_DOUBLE_EQ(s.result.status.end_time_s, 60.0);
  EXPECT_LT(s.steady_rms_m, c.max_steady_rms_m);
  EXPECT_GE(s.chattering_pct, c.min_chattering_pct);
  EXPECT_LE(s.chattering_pct, c.max_chattering_pct);
  EXPECT_LT(s.max_tilt_rad, 0.5236 + 0.05);  // the mapping keeps the attitude near ≤ 30°
}

INSTANTIATE_TEST_SUITE_P(Families, SlidingClosedLoop,
                         ::testing::Values(ClosedLoopCase{"smc", &SmcDefaults, 0.02, 2.0, 20.0},
                                           ClosedLoopCase{"smc_sat", &SmcSatDefaults, 0.02, 0.0,
                                                          0.1},
                                           ClosedLoopCase{"fsmc", &FsmcDefaults, 0.01, 0.0, 0.1},
                                           ClosedLoopCase{"dlsdf", &DlsdfDefaults, 0.01, 0.0, 0.1}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(SlidingClosedLoopLqr, LqrSurfaceDesignTracksLikeTheDefaults) {
  // The §8 weights reproduce the §7.5 slopes, so the LQR-designed DLSDF-SMC tracks as well.
  SlidingModeParams p = DlsdfDefaults();
  p.surface_from_lqr = true;
  const RunSummary lqr = RunHelix(p);
  const RunSummary plain = RunHelix(DlsdfDefaults());
  ASSERT_EQ(lqr.result.status.exit, SimExit::kCompleted);
  std::printf("[dlsdf, LQR surfaces] steady-state RMS = %.6f mm\n", 1e3 * lqr.steady_rms_m);
  EXPECT_NEAR(lqr.steady_rms_m, plain.steady_rms_m, 0.05 * plain.steady_rms_m + 1e-4);
}

TEST(SlidingClosedLoopExactInverse, ExactInverseMappingTracksToo) {
  // The §6 alternative [U]: exact inverse after tanh saturation, U1 from the setpoint.
  SlidingModeParams p = DlsdfDefaults();
  p.exact_inverse_mapping = true;
  const RunSummary s = RunHelix(p);
  ASSERT_EQ(s.result.status.exit, SimExit::kCompleted);
  std::printf("[dlsdf, exact inverse] steady-state RMS = %.6f mm\n", 1e3 * s.steady_rms_m);
  EXPECT_LT(s.steady_rms_m, 0.01);
}

}  // namespace
}  // namespace rotorlab
