// The sensors, the position estimator and the disturbance observers in the closed loop (spec §5,
// §9-§11): the closed-form observer targets in hover (T-E6, spec §13), the estimator's
// normalised innovation squared on a stationary run (T-E2 in the loop), the order of operations
// and the state-source switch.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/control/sliding_mode_params.h"
#include "rotorlab/core/sim_log.h"
#include "rotorlab/sim/scenario.h"
#include "rotorlab/sim/simulator.h"

namespace rotorlab {
namespace {

// Hover at (0, 0, 1) m, started on the point, C-DLSDF with the LESO, noise-free sensors.
ScenarioParams HoverWithObserver(double horizon_s = 30.0) {
  ScenarioParams s;
  s.name = "hover-observer";
  s.horizon_s = horizon_s;
  s.trajectory = HoverParams{Vec3(0.0, 0.0, 1.0), 0.0, 0.0, 1.0};
  s.initial.start_on_path = true;
  s.controller = DlsdfDefaults();
  s.sensors.noise_free = true;
  s.rates.log_hz = 100.0;
  return s;
}

SimLog RunClosedLoop(const ScenarioParams& s, SimResult* result = nullptr) {
  EXPECT_TRUE(s.Validate().empty());
  auto controller = MakeScenarioController(s);
  SimLog log;
  const SimResult r = Simulate(s, *controller, log);
  EXPECT_EQ(r.status.exit, SimExit::kCompleted);
  if (result) *result = r;
  return log;
}

double MeanOver(const SimLog& log, LogColumn c, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    const double t = log.at(i, LogColumn::kT);
    if (t < t0 || t > t1) continue;
    sum += log.at(i, c);
    ++n;
  }
  EXPECT_GT(n, 0);
  return sum / n;
}

double MaxAbsOver(const SimLog& log, LogColumn c, double t0, double t1) {
  double m = 0.0;
  for (std::size_t i = 0; i < log.rows(); ++i) {
    const double t = log.at(i, LogColumn::kT);
    if (t >= t0 && t <= t1) m = std::max(m, std::abs(log.at(i, c)));
  }
  return m;
}

// Relative agreement within `fraction` of the target.
void ExpectWithin(double value, double target, double fraction, const char* what) {
  EXPECT_NEAR(value, target, fraction * std::abs(target)) << what;
}

TEST(ObserverClosedForm, PayloadGivesMinusGDeltaMOverM) {
  ScenarioParams s = HoverWithObserver();
  s.disturbances = {PayloadParams{0.2, 5.0, std::nullopt}};
  const SimLog log = RunClosedLoop(s);
  const double g = s.airframe.gravity_mps2, m = s.airframe.mass_kg;
  const double target = -g * 0.2 / m;  // −0.7135 m/s² (spec §13)
  EXPECT_NEAR(target, -0.7135, 5e-5);
  ExpectWithin(MeanOver(log, LogColumn::kDhatZ, 25.0, 30.0), target, 0.02, "dhat_z");
  ExpectWithin(MeanOver(log, LogColumn::kDz, 25.0, 30.0), target, 0.02, "true d_z");
  // Before the payload the observer reads nothing, and the compensated loop holds the point.
  EXPECT_LT(MaxAbsOver(log, LogColumn::kDhatZ, 1.0, 4.9), 1e-3);
  EXPECT_NEAR(MeanOver(log, LogColumn::kZ, 25.0, 30.0), 1.0, 1e-3);
}

TEST(ObserverClosedForm, PayloadWithTheAccelerationObserver) {
  ScenarioParams s = HoverWithObserver();
  s.estimation.observer.kind = ObserverChoice::kAcceleration;
  s.disturbances = {PayloadParams{0.2, 5.0, std::nullopt}};
  const SimLog log = RunClosedLoop(s);
  ExpectWithin(MeanOver(log, LogColumn::kDhatZ, 25.0, 30.0), -0.7135, 0.02, "dhat_z (variant B)");
}

TEST(ObserverClosedForm, RotorLossTargets) {
  ScenarioParams s = HoverWithObserver();
  s.disturbances = {RotorLossParams{1, 0.8, 5.0}};
  const SimLog log = RunClosedLoop(s);
  // Spec §13: all actual thrusts return to mg/4, so K_t Ω1² = mg/(4η).
  const QuadrotorParams& a = s.airframe;
  const double eta = 0.8, mg = a.mass_kg * a.gravity_mps2;
  const double d_theta = a.arm_length_m * (1.0 - eta) * mg / (4.0 * eta * a.inertia_kgm2.y());
  const double c_tau = a.drag_coeff / a.thrust_coeff;
  const double d_psi = c_tau * (1.0 - eta) * mg / (4.0 * eta * a.inertia_kgm2.z());
  const double d_z = a.gravity_mps2 * (0.25 - 1.0 / (4.0 * eta));
  EXPECT_NEAR(d_theta, 6.465, 5e-4);
  EXPECT_NEAR(d_psi, 4.756, 5e-4);
  EXPECT_NEAR(d_z, -0.613, 5e-4);
  ExpectWithin(MeanOver(log, LogColumn::kDhatTheta, 25.0, 30.0), d_theta, 0.02, "dhat_theta");
  ExpectWithin(MeanOver(log, LogColumn::kDhatPsi, 25.0, 30.0), d_psi, 0.02, "dhat_psi");
  ExpectWithin(MeanOver(log, LogColumn::kDhatZ, 25.0, 30.0), d_z, 0.02, "dhat_z");
  EXPECT_LT(std::abs(MeanOver(log, LogColumn::kDhatPhi, 25.0, 30.0)), 0.02 * d_theta);
  // The estimates are those of the logged true channel disturbance.
  ExpectWithin(MeanOver(log, LogColumn::kDTheta, 25.0, 30.0), d_theta, 0.02, "true d_theta");
  ExpectWithin(MeanOver(log, LogColumn::kDPsi, 25.0, 30.0), d_psi, 0.02, "true d_psi");
}

// Without an observer the estimate columns are zero and the payload shows as a height error.
TEST(ObserverClosedForm, NoObserverMeansNoEstimate) {
  ScenarioParams s = HoverWithObserver();
  s.estimation.observer.kind = ObserverChoice::kNone;
  s.disturbances = {PayloadParams{0.2, 5.0, std::nullopt}};
  const SimLog log = RunClosedLoop(s);
  for (LogColumn c : {LogColumn::kDhatX, LogColumn::kDhatY, LogColumn::kDhatZ, LogColumn::kDhatPhi,
                      LogColumn::kDhatTheta, LogColumn::kDhatPsi}) {
    EXPECT_EQ(MaxAbsOver(log, c, 0.0, 30.0), 0.0) << ColumnName(c);
  }
  EXPECT_LT(MeanOver(log, LogColumn::kZ, 25.0, 30.0), 1.0 - 0.05);
}

// A vehicle hovering at rest on the true state (so the estimator's input is stationary).
ScenarioParams StationaryHover(const char* name, double horizon_s) {
  ScenarioParams s;
  s.name = name;
  s.horizon_s = horizon_s;
  s.trajectory = HoverParams{Vec3::Zero(), 0.0, 0.0, 1.0};
  s.estimation.state_source = StateSource::kTruth;
  s.rates.log_hz = 10.0;
  return s;
}

struct NisTotal {
  double sum = 0.0;  // Σ ν²/S over the fixes after the first 2 s (P converges within a few)
  int n = 0;         // fixes counted, all axes
  Vec3 final_p_hat = Vec3::Zero();
};

NisTotal RunAndSumNis(const ScenarioParams& s) {
  EXPECT_TRUE(s.Validate().empty());
  auto controller = MakeScenarioController(s);
  SimLog log(LogCapacity(s));
  Simulation sim(s, *controller);
  NisTotal total;
  std::array<double, 3> last_time{-1.0, -1.0, -1.0};
  while (sim.Tick(log)) {
    for (int axis = 0; axis < 3; ++axis) {
      const AxisInnovation& inn = sim.estimator().last_innovation(axis);
      if (!inn.valid || inn.time_s == last_time[axis]) continue;
      last_time[axis] = inn.time_s;
      if (inn.time_s < 2.0) continue;
      total.sum += inn.nis();
      ++total.n;
    }
  }
  total.final_p_hat = sim.estimator().p_W();
  return total;
}

// A stationary vehicle and a filter whose model matches the sensors exactly (AHRS noise-free so
// no attitude leakage, q_a = σ_a²): each innovation ν²/S is χ²(1), so the sum over N fixes is
// χ²(N), mean N, standard deviation √(2N).
TEST(PositionEstimatorInTheLoop, NormalisedInnovationSquaredInsideChiSquareBounds) {
  ScenarioParams s = StationaryHover("stationary", 62.0);
  s.sensors.attitude_sigma_rad = 0.0;
  s.estimation.position_estimator.accel_noise_scale = 1.0;
  const NisTotal nis = RunAndSumNis(s);
  ASSERT_EQ(nis.n, 3 * 600);  // 60 s of 10-Hz fixes on three axes
  const double sd = std::sqrt(2.0 * nis.n);
  // 3.29 σ: the two-sided 99.9 % interval of the (here nearly normal) χ²(1800).
  EXPECT_GT(nis.sum, nis.n - 3.29 * sd);
  EXPECT_LT(nis.sum, nis.n + 3.29 * sd);
  // The vehicle did not move, so the estimate stays within a few σ of the truth.
  EXPECT_LT(nis.final_p_hat.norm(), 0.2);
}

// The same statistic exposes a mistuned filter: one that trusts the GPS 3× too much (σ 0.03 m
// against the sensor's 0.10/0.10/0.15 m) has a mean NIS far above the χ² bound.
TEST(PositionEstimatorInTheLoop, NormalisedInnovationSquaredFlagsAMistunedFilter) {
  ScenarioParams s = StationaryHover("stationary-mistuned", 32.0);
  s.estimation.position_estimator.gps_sigma_m = Vec3::Constant(0.03);
  const NisTotal nis = RunAndSumNis(s);
  ASSERT_EQ(nis.n, 3 * 300);
  EXPECT_GT(nis.sum, nis.n + 3.29 * std::sqrt(2.0 * nis.n));
  EXPECT_GT(nis.sum / nis.n, 3.0);
}

// With the estimator as state source and noise-free sensors the controller's view equals the
// truth at every outer tick (the PE is exact for the accelerometer's piecewise-constant input up
// to the held acceleration), so the closed loop tracks like the truth-state loop.
TEST(StateSource, NoiseFreeEstimatorTracksLikeTruth) {
  ScenarioParams s;
  s.name = "helix-estimator";
  s.horizon_s = 40.0;
  s.controller = DlsdfDefaults();
  s.sensors.noise_free = true;
  s.rates.log_hz = 100.0;
  const SimLog est = RunClosedLoop(s);
  s.estimation.state_source = StateSource::kTruth;
  const SimLog truth = RunClosedLoop(s);
  double max_diff = 0.0;
  for (std::size_t i = 0; i < est.rows(); ++i) {
    if (est.at(i, LogColumn::kT) < 20.0) continue;
    for (LogColumn c : {LogColumn::kX, LogColumn::kY, LogColumn::kZ}) {
      max_diff = std::max(max_diff, std::abs(est.at(i, c) - truth.at(i, c)));
    }
  }
  EXPECT_LT(max_diff, 0.01);
  // The logged estimate follows the truth closely.
  EXPECT_EQ(est.at(0, LogColumn::kXHat), est.at(0, LogColumn::kX));  // p̂ = the noise-free fix
  double pe_err = 0.0;
  for (std::size_t i = 0; i < est.rows(); ++i) {
    pe_err = std::max(pe_err, std::abs(est.at(i, LogColumn::kXHat) - est.at(i, LogColumn::kX)));
  }
  EXPECT_LT(pe_err, 0.02);
}

// The estimator and GPS columns: the first fix at t = 0 initialises the estimate; GPS columns hold
// the last fix between fixes; with latency the estimate is nan until the first fix arrives.
TEST(EstimatorLog, GpsColumnsHoldTheLastFixAndLatencyDelaysTheFirst) {
  ScenarioParams s;
  s.name = "gps-columns";
  s.horizon_s = 1.0;
  s.trajectory = HoverParams{Vec3::Zero(), 0.0, 0.0, 1.0};
  s.rates.log_hz = 1000.0;
  const SimLog log = RunClosedLoop(s);
  EXPECT_TRUE(std::isfinite(log.at(0, LogColumn::kXHat)));
  EXPECT_EQ(log.at(0, LogColumn::kGpsX), log.at(0, LogColumn::kXHat));  // p̂ = first fix
  for (std::size_t i = 1; i < 100; ++i) {
    EXPECT_EQ(log.at(i, LogColumn::kGpsX), log.at(0, LogColumn::kGpsX));  // held for 100 ms
  }
  EXPECT_NE(log.at(100, LogColumn::kGpsX), log.at(0, LogColumn::kGpsX));  // the next fix

  s.sensors.gps_latency_s = 0.05;
  const SimLog late = RunClosedLoop(s);
  EXPECT_TRUE(std::isnan(late.at(0, LogColumn::kXHat)));
  EXPECT_TRUE(std::isnan(late.at(49, LogColumn::kGpsX)));
  EXPECT_TRUE(std::isfinite(late.at(50, LogColumn::kGpsX)));
  EXPECT_TRUE(std::isfinite(late.at(50, LogColumn::kXHat)));
}

// Paper mode gives the baselines the truth and no motor lag, and leaves dlsdf alone (spec §15.2).
TEST(PaperMode, AppliesToTheBaselinesOnly) {
  ScenarioParams s;
  s.paper_mode = true;
  s.controller = FsmcDefaults();
  ResolvedEstimation r = ResolveEstimation(s);
  EXPECT_EQ(r.state_source, StateSource::kTruth);
  EXPECT_FALSE(r.plant_motor_lag);
  EXPECT_FALSE(r.motor_model);
  EXPECT_EQ(r.observer.kind, ObserverKind::kNone);
  EXPECT_TRUE(r.paper_mode_applied);
  EXPECT_FALSE(ResolvedPlantOptions(s).motor_lag);

  s.controller = DlsdfDefaults();
  r = ResolveEstimation(s);
  EXPECT_EQ(r.state_source, StateSource::kEstimator);
  EXPECT_TRUE(r.plant_motor_lag);
  EXPECT_EQ(r.observer.kind, ObserverKind::kEso);
  EXPECT_FALSE(r.paper_mode_applied);

  s.paper_mode = false;
  s.controller = SmcDefaults();
  r = ResolveEstimation(s);
  EXPECT_EQ(r.state_source, StateSource::kEstimator);
  EXPECT_EQ(r.observer.kind, ObserverKind::kNone);    // C-SMC: PE, no DO
  s.estimation.observer.kind = ObserverChoice::kEso;  // ablation: SMC + DO
  EXPECT_EQ(ResolveEstimation(s).observer.kind, ObserverKind::kEso);
}

TEST(ScenarioValidation, AdaptationNeedsAnObserver) {
  ScenarioParams s;
  SlidingModeParams p = FsmcDefaults();
  p.adaptation.enabled = true;
  s.controller = p;
  const ValidationIssues issues = s.Validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "controller.adaptation.enabled");
  s.estimation.observer.kind = ObserverChoice::kEso;
  EXPECT_TRUE(s.Validate().empty());
}

TEST(ScenarioValidation, ObserverBandwidthTooHighForTheLoopRate) {
  ScenarioParams s;
  s.controller = DlsdfDefaults();
  s.estimation.observer.settings.position_bandwidth_radps = 20.0;  // ω_o h = 0.2 at 100 Hz
  const ValidationIssues issues = s.Validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "estimation.observer.position_bandwidth_radps");
  s.estimation.observer.settings.discretisation = EsoDiscretisation::kZoh;
  EXPECT_TRUE(s.Validate().empty());
  // The same bandwidth is fine when no observer runs (preset for fsmc: none).
  s.estimation.observer.settings.discretisation = EsoDiscretisation::kEuler;
  s.controller = FsmcDefaults();
  EXPECT_TRUE(s.Validate().empty());
}

}  // namespace
}  // namespace rotorlab
