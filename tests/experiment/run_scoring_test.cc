// The metric context a scenario implies (experiment/run_scoring.h) and the scored metrics of a run.

#include "rotorlab/experiment/run_scoring.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/experiment/runner.h"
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

// Settling is a noise-free measurement (spec §14 M5): defined on the noise-free step, undefined for
// the same step with sensor noise.
TEST(ScoreRun, SettlingOnlyForNoiseFreeRuns) {
  ScenarioParams s;
  s.name = "step";
  s.horizon_s = 15.0;
  s.trajectory = HoverParams{Vec3(1.0, 0.0, 1.0), 0.0, 0.0, 1.0};
  s.controller = DlsdfDefaults();
  s.rates.log_hz = 100.0;
  s.sensors.noise_free = true;
  auto run = [](const ScenarioParams& p) {
    auto c = MakeScenarioController(p);
    SimLog log;
    Simulate(p, *c, log);
    return FindMetric(ScoreRun(p, log), "settling_time_s");
  };
  const auto clean = run(s);
  ASSERT_TRUE(clean);
  EXPECT_GT(*clean, 1.0);
  EXPECT_LT(*clean, 10.0);
  s.sensors.noise_free = false;
  EXPECT_FALSE(run(s));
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

namespace rotorlab {
namespace {

// Paired seeding: two controllers on the same scenario and seed see the identical disturbance and
// sensor-noise realisation. D1 is a state-independent force, so the true d_x, d_y, d_z agree to
// rounding, and the GPS noise (fix − true position at the fix time) is the same draw.
TEST(PairedSeeding, SameSeedSameDisturbanceAndNoiseWhateverTheController) {
  ScenarioParams base;
  base.name = "paired";
  base.horizon_s = 40.0;
  base.rates.log_hz = 100.0;
  base.disturbances = {PaperRandomParams{}};
  base.seed = 7;
  RunSpec a{0, "paired", "smc", base}, b{1, "paired", "dlsdf", base};  // base.seed = 7
  a.params.controller = SmcDefaults();
  b.params.controller = DlsdfDefaults();
  SimLog log_a, log_b;
  const RunRecord ra = ExecuteRun(a, log_a), rb = ExecuteRun(b, log_b);
  ASSERT_EQ(ra.exit, SimExit::kCompleted);
  ASSERT_EQ(rb.exit, SimExit::kCompleted);
  ASSERT_EQ(log_a.rows(), log_b.rows());
  double max_d = 0.0, max_x = 0.0, max_d_after = 0.0;
  for (std::size_t i = 0; i < log_a.rows(); ++i) {
    for (LogColumn c : {LogColumn::kDx, LogColumn::kDy, LogColumn::kDz}) {
      max_d = std::max(max_d, std::abs(log_a.at(i, c) - log_b.at(i, c)));
      if (log_a.at(i, LogColumn::kT) > 26.0)
        max_d_after = std::max(max_d_after, std::abs(log_a.at(i, c)));
    }
    max_x = std::max(max_x, std::abs(log_a.at(i, LogColumn::kX) - log_b.at(i, LogColumn::kX)));
  }
  EXPECT_LT(max_d, 1e-9);
  EXPECT_GT(max_d_after, 0.3);  // the disturbance is really there
  EXPECT_GT(max_x, 1e-3);       // and the two controllers really flew differently
  // GPS noise: at t = 0 both vehicles are at the same place, so the first fixes agree exactly; on
  // later fixes the noise (gps − true position at the measurement instant, here the fix time since
  // the latency is 0 and fixes fall on log rows) is the same draw.
  // (The final row at T is logged before a fix at T would be sampled, so it is left out.)
  for (std::size_t i = 0; i + 1 < log_a.rows(); i += 10) {  // every 0.1 s = every fix
    for (auto [g, p] :
         {std::pair{LogColumn::kGpsX, LogColumn::kX}, std::pair{LogColumn::kGpsY, LogColumn::kY},
          std::pair{LogColumn::kGpsZ, LogColumn::kZ}}) {
      const double noise_a = log_a.at(i, g) - log_a.at(i, p);
      const double noise_b = log_b.at(i, g) - log_b.at(i, p);
      ASSERT_NEAR(noise_a, noise_b, 1e-9) << "row " << i;
    }
  }
  // A different seed gives a different realisation.
  RunSpec c = b;
  c.params.seed = 8;
  SimLog log_c;
  ExecuteRun(c, log_c);
  double diff = 0.0;
  for (std::size_t i = 0; i < log_c.rows(); ++i) {
    diff = std::max(diff, std::abs(log_c.at(i, LogColumn::kDx) - log_b.at(i, LogColumn::kDx)));
  }
  EXPECT_GT(diff, 0.1);
}

// ---- the runner's hooks (RunnerOptions::make_controller, on_error; the Python module's) ----

// A controller that throws on its 50th call: a failing run.
class ThrowingController : public Controller {
  Command DoCompute(const ControlInput&) override {
    if (++calls_ == 50) throw std::runtime_error("controller gave up");
    Command c;
    c.thrust_N = 27.0;
    return c;
  }
  void DoReset() override { calls_ = 0; }
  std::unique_ptr<Controller> DoClone() const override {
    return std::make_unique<ThrowingController>(*this);
  }
  std::string_view DoName() const override { return "throwing"; }
  int calls_ = 0;
};

ExperimentPlan HookPlan() {
  ExperimentPlan plan;
  plan.name = "hooks";
  plan.seeds = {1, 2, 3};
  ScenarioParams base;
  base.horizon_s = 1.0;
  base.controller = ControllerConfig("pd");
  for (const char* label : {"pd", "throwing"}) {
    plan.groups.push_back({"s", label});
    for (std::uint64_t seed : plan.seeds) {
      AddRun(plan, "s", label, base, seed);
    }
  }
  return plan;
}

TEST(Runner, ControllerFactoryAndErrorsKeepTheOtherRuns) {
  const ExperimentPlan plan = HookPlan();
  for (int jobs : {1, 2, 3}) {
    SCOPED_TRACE(jobs);
    RunnerOptions options;
    options.jobs = jobs;
    std::atomic<int> made{0};
    options.make_controller = [&](const RunSpec& run) -> std::unique_ptr<Controller> {
      ++made;
      if (run.controller == "throwing") return std::make_unique<ThrowingController>();
      return MakeScenarioController(run.params);
    };
    std::vector<std::size_t> failed;
    options.on_error = [&](const RunSpec& run, const std::exception_ptr& error) {
      try {
        std::rethrow_exception(error);
      } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "controller gave up");
      }
      failed.push_back(run.index);
    };
    std::size_t done = 0;
    const auto records =
        RunPlan(plan, options, {}, [&](const RunRecord&, const SimLog&) { ++done; });
    EXPECT_EQ(made.load(), 6);
    std::sort(failed.begin(), failed.end());
    EXPECT_EQ(failed, (std::vector<std::size_t>{3, 4, 5}));
    ASSERT_EQ(records.size(), 3u);
    EXPECT_EQ(done, 3u);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(records[i].index, i);
  }
  // Without on_error the first failure stops the pool and is rethrown.
  RunnerOptions stop;
  stop.jobs = 1;
  stop.make_controller = [](const RunSpec& run) -> std::unique_ptr<Controller> {
    if (run.controller == "throwing") return std::make_unique<ThrowingController>();
    return MakeScenarioController(run.params);
  };
  EXPECT_THROW(RunPlan(plan, stop, {}, {}), std::runtime_error);
}

TEST(Runner, RefusesMoreThanTheMaximumOfJobs) {
  RunnerOptions options;
  options.jobs = kMaxJobs + 1;
  EXPECT_THROW(RunPlan(HookPlan(), options, {}, {}), std::invalid_argument);
}

// Issue 18: a worker thread that cannot be started (here: an address-space limit too small for
// the stacks, set in a child process) used to reach std::terminate with the started threads still
// joinable. Now the started threads finish their runs, every finished run reaches the callback,
// and RunPlan throws ThreadStartError.
TEST(Runner, AThreadThatCannotStartStopsThePoolWithoutTerminate) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "an address-space limit cannot be combined with AddressSanitizer";
#endif
  ExperimentPlan plan;
  plan.name = "many";
  ScenarioParams base;
  base.horizon_s = 0.05;
  base.controller = ControllerConfig("pd");
  plan.groups.push_back({"s", "pd"});
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    plan.seeds.push_back(seed);
    AddRun(plan, "s", "pd", base, seed);
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The address space in use now, plus 64 MB: room for a few 8-MB stacks, not for 400.
    unsigned long pages = 0;
    std::FILE* statm = std::fopen("/proc/self/statm", "r");
    if (statm == nullptr || std::fscanf(statm, "%lu", &pages) != 1) _exit(3);
    std::fclose(statm);
    const rlim_t limit = pages * static_cast<rlim_t>(sysconf(_SC_PAGE_SIZE)) + (64u << 20);
    const rlimit as{limit, limit};
    if (setrlimit(RLIMIT_AS, &as) != 0) _exit(3);
    RunnerOptions options;
    options.jobs = 400;
    std::size_t done = 0;
    try {
      RunPlan(plan, options, {}, [&](const RunRecord&, const SimLog&) { ++done; });
    } catch (const ThreadStartError& e) {
      const bool named = std::string(e.what()).find("cannot start worker thread") == 0;
      _exit(named && done <= 400 ? 0 : 4);
    } catch (...) {
      _exit(5);
    }
    _exit(6);  // every thread started: the limit did not bite
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: no limit set, 4: wrong message or count, 5: another "
                                       "exception, 6: no thread failed to start";
}

}  // namespace
}  // namespace rotorlab
