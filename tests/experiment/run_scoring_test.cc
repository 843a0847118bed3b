// The metric context a scenario implies (experiment/run_scoring.h) and the scored metrics of a run.

#include "rotorlab/experiment/run_scoring.h"

#include <gtest/gtest.h>

#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

TEST(RunMetricContext, HelixIsTrackingWithTheRadius) {
  ScenarioParams s;
  HelixParams h;
  h.radius_m = 3.5;
  s.trajectory = h;
  const RunMetricContext c = MakeRunMetricContext(s);
  EXPECT_EQ(c.reference_kind, ReferenceKind::kTracking);
  ASSERT_TRUE(c.reference_length_m);
  EXPECT_EQ(*c.reference_length_m, 3.5);
  EXPECT_FALSE(c.disturbance_onset_s);
  EXPECT_FALSE(c.observer_delay_channel);
  ASSERT_TRUE(c.airframe);
  EXPECT_EQ(c.airframe->mass_kg, s.airframe.mass_kg);
  EXPECT_EQ(c.airframe->drag_coeff, s.airframe.drag_coeff);
}

TEST(RunMetricContext, ReferenceLengthOfEachTrajectory) {
  ScenarioParams s;
  DiamondParams d;
  d.half_diagonal_m = 1.25;
  s.trajectory = d;
  EXPECT_EQ(*MakeRunMetricContext(s).reference_length_m, 1.25);
  CircleParams c;
  c.radius_m = 0.75;
  s.trajectory = c;
  EXPECT_EQ(*MakeRunMetricContext(s).reference_length_m, 0.75);
  LemniscateParams l;
  l.amplitude_m = 1.5;
  s.trajectory = l;
  EXPECT_EQ(*MakeRunMetricContext(s).reference_length_m, 1.5);
}

TEST(RunMetricContext, HoverIsAStepOfTheDistanceToThePoint) {
  ScenarioParams s;
  s.trajectory = HoverParams{Vec3(3.0, 0.0, 4.0), 0.0, 0.0, 1.0};
  s.initial.position_m = Vec3::Zero();
  RunMetricContext c = MakeRunMetricContext(s);
  EXPECT_EQ(c.reference_kind, ReferenceKind::kStep);
  EXPECT_DOUBLE_EQ(*c.reference_length_m, 5.0);
  s.initial.start_on_path = true;  // no step: SSE% undefined
  c = MakeRunMetricContext(s);
  EXPECT_FALSE(c.reference_length_m);
}

TEST(RunMetricContext, OnsetIsTheEarliestStartAndTheDelayChannelFollowsTheStep) {
  ScenarioParams s;
  s.disturbances = {PayloadParams{0.2, 40.0, std::nullopt}};
  RunMetricContext c = MakeRunMetricContext(s);
  EXPECT_EQ(*c.disturbance_onset_s, 40.0);
  EXPECT_EQ(*c.observer_delay_channel, DisturbanceChannel::kZ);
  s.disturbances = {RotorLossParams{1, 0.8, 50.0}};
  EXPECT_EQ(*MakeRunMetricContext(s).observer_delay_channel, DisturbanceChannel::kTheta);
  s.disturbances = {RotorLossParams{1, 0.8, 50.0}, PaperRandomParams{}, ParameterMismatchParams{}};
  c = MakeRunMetricContext(s);
  EXPECT_EQ(*c.disturbance_onset_s, 25.0);  // the paper-random default start
  EXPECT_FALSE(c.observer_delay_channel);   // several disturbances: no single step
  s.disturbances = {ParameterMismatchParams{}};
  EXPECT_FALSE(MakeRunMetricContext(s).disturbance_onset_s);
}

// A payload step in hover scored end to end: the DO delay on z is near the ESO closed form
// 5.322/ω_o (spec §10.4) and the steady-state error is small.
TEST(ScoreRun, PayloadStepObserverDelayNearTheClosedForm) {
  ScenarioParams s;
  s.name = "payload-hover";
  s.horizon_s = 20.0;
  s.trajectory = HoverParams{Vec3(0.0, 0.0, 1.0), 0.0, 0.0, 1.0};
  s.initial.start_on_path = true;
  s.controller = DlsdfDefaults();
  s.sensors.noise_free = true;
  s.disturbances = {PayloadParams{0.2, 5.0, std::nullopt}};
  auto controller = MakeScenarioController(s);
  SimLog log;
  Simulate(s, *controller, log);
  const auto metrics = ScoreRun(s, log);
  EXPECT_EQ(metrics.size(), MetricTable().size());
  const auto delay = FindMetric(metrics, "do_delay_s");
  ASSERT_TRUE(delay);
  // Closed form for the ESO alone; in the loop the plant responds too, so allow 25 %.
  const double closed_form = 5.322 / s.estimation.observer.settings.position_bandwidth_radps;
  EXPECT_NEAR(*delay, closed_form, 0.25 * closed_form);
  const auto sse = FindMetric(metrics, "steady_state_error_m");
  ASSERT_TRUE(sse);
  EXPECT_LT(*sse, 0.005);
}

}  // namespace
}  // namespace rotorlab
