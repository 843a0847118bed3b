// The run metric table (its contract names and shape) and ComputeRunMetrics on synthetic runs;
// MetricOptions / AirframeConstants validation.

#include "rotorlab/metrics/run_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "metrics_test_util.h"
#include "rotorlab/core/types.h"
#include "rotorlab/metrics/control_metrics.h"
#include "rotorlab/metrics/tracking_metrics.h"

namespace rotorlab {
namespace {

using testing::MakeLog;

AirframeConstants Paper() {
  return {2.75, 9.81, 0.0221, 0.00748};
}

bool HasKey(const ValidationIssues& issues, std::string_view key) {
  return std::any_of(issues.begin(), issues.end(), [&](const auto& i) { return i.key == key; });
}

TEST(MetricTable, NamesAreUniqueSnakeCaseWithUnits) {
  std::set<std::string_view> seen;
  for (const MetricInfo& m : MetricTable()) {
    EXPECT_TRUE(seen.insert(m.name).second) << "duplicate " << m.name;
    // snake_case; the only capitals are the symbols U (inputs) and J (joules).
    EXPECT_TRUE(std::all_of(m.name.begin(), m.name.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == 'U' || c == 'J';
    })) << m.name;
    EXPECT_FALSE(m.unit.empty()) << m.name;
    EXPECT_FALSE(m.description.empty()) << m.name;
    // Descriptions go into Markdown tables and CSV headers.
    EXPECT_EQ(m.description.find_first_of("|,\""), std::string_view::npos) << m.name;
  }
  for (const char* contract :
       {"ise_x", "ise_y", "ise_z", "ise_psi", "ise_pos", "chattering_pct",
        "control_energy_excess_pct", "steady_state_error_m", "settling_time_s", "overshoot_pct",
        "pe_delay_s", "do_delay_s", "deviation_count", "remains_deviated", "saturation_fraction",
        "max_tilt_rad"}) {
    EXPECT_TRUE(seen.count(contract)) << contract;
  }
}

// 30 s of hover at (0, 0, 1) with a constant offset, a 50-Hz rotor ripple and a bump of error.
SimLog HoverRun() {
  const AirframeConstants a = Paper();
  const double wh = std::sqrt(a.mass_kg * a.gravity_mps2 / (4.0 * a.thrust_coeff));
  return MakeLog(30.0, 1000.0, [=](double t, SimLog& l) {
    l.Set(LogColumn::kZRef, 1.0);
    l.Set(LogColumn::kZ, 1.0 - 0.02);
    const double x = t >= 17.0 && t < 19.0 ? 0.5 : 0.0;
    l.Set(LogColumn::kX, x);
    for (LogColumn c :
         {LogColumn::kOmega1, LogColumn::kOmega2, LogColumn::kOmega3, LogColumn::kOmega4}) {
      l.Set(c, wh + 5.0 * std::sin(2.0 * kPi * 50.0 * t));
    }
    l.Set(LogColumn::kU1, a.mass_kg * a.gravity_mps2);
    l.Set(LogColumn::kXHat, t < 0.1 ? std::nan("") : x + 0.01);
  });
}

TEST(ComputeRunMetrics, OneValuePerTableRowMatchingTheDirectFunctions) {
  const SimLog log = HoverRun();
  RunMetricContext ctx;
  ctx.airframe = Paper();
  ctx.reference_length_m = 2.0;
  const MetricOptions opt;
  const auto metrics = ComputeRunMetrics(log, ctx, opt);
  ASSERT_EQ(metrics.size(), MetricTable().size());
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    EXPECT_EQ(metrics[i].name, MetricTable()[i].name);
    if (metrics[i].value) {
      EXPECT_TRUE(std::isfinite(*metrics[i].value)) << metrics[i].name;
    }
  }
  EXPECT_DOUBLE_EQ(*FindMetric(metrics, "ise_x"), ComputeErrorStats(log, ErrorSignal::kX)->ise);
  EXPECT_NEAR(*FindMetric(metrics, "ise_x"), 0.25 * 2.0, 1e-3);
  EXPECT_NEAR(*FindMetric(metrics, "ise_z"), 0.02 * 0.02 * 30.0, 1e-12);
  EXPECT_DOUBLE_EQ(*FindMetric(metrics, "chattering_pct"), *ComputeChattering(log, opt));
  EXPECT_NEAR(*FindMetric(metrics, "steady_state_error_m"), 0.02, 1e-12);
  EXPECT_NEAR(*FindMetric(metrics, "steady_state_error_pct"), 1.0, 1e-10);
  EXPECT_NEAR(*FindMetric(metrics, "sse_bias_z_m"), 0.02, 1e-12);
  EXPECT_GT(*FindMetric(metrics, "control_energy_excess_pct"), 0.0);  // ripple costs energy
  EXPECT_NEAR(*FindMetric(metrics, "pe_rms_x_m"), 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(*FindMetric(metrics, "deviation_count"), 1.0);
  EXPECT_NEAR(*FindMetric(metrics, "first_deviation_s"), 17.0, 1e-9);
  EXPECT_NEAR(*FindMetric(metrics, "first_return_s"), 19.0, 1e-9);
  EXPECT_DOUBLE_EQ(*FindMetric(metrics, "remains_deviated"), 0.0);
  EXPECT_NEAR(*FindMetric(metrics, "deviated_time_s"), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(*FindMetric(metrics, "saturation_fraction"), 0.0);
  // Undefined without their context: no onset, no observer channel.
  EXPECT_FALSE(FindMetric(metrics, "ise_pos_after_disturbance"));
  EXPECT_FALSE(FindMetric(metrics, "do_delay_s"));
  EXPECT_FALSE(FindMetric(metrics, "overshoot_pct"));  // every |e_c(0)| < 0.1 m
  EXPECT_FALSE(FindMetric(metrics, "no_such_metric"));

  RunMetricContext bare;  // no airframe, no L_ref
  const auto without = ComputeRunMetrics(log, bare, opt);
  EXPECT_FALSE(FindMetric(without, "control_energy_J"));
  EXPECT_FALSE(FindMetric(without, "ripple_U1_pct"));
  EXPECT_FALSE(FindMetric(without, "steady_state_error_pct"));
  EXPECT_TRUE(FindMetric(without, "input_square_integral"));
}

TEST(ComputeRunMetrics, TrackingPhaseMetricsUseTheirWindow) {
  const SimLog log = HoverRun();
  RunMetricContext ctx;
  ctx.airframe = Paper();
  const MetricOptions opt;
  // Unset: the tracking phase is the whole log, bit for bit the full-run values.
  const auto whole = ComputeRunMetrics(log, ctx, opt);
  EXPECT_EQ(*FindMetric(whole, "ise_pos_tracking"), *FindMetric(whole, "ise_pos"));
  EXPECT_EQ(*FindMetric(whole, "rmse_pos_tracking_m"), *FindMetric(whole, "rmse_pos_m"));
  EXPECT_EQ(*FindMetric(whole, "max_error_tracking_m"), *FindMetric(whole, "max_error_m"));
  EXPECT_EQ(*FindMetric(whole, "chattering_tracking_pct"), *FindMetric(whole, "chattering_pct"));
  EXPECT_EQ(*FindMetric(whole, "control_energy_tracking_J"),
            *FindMetric(whole, "control_energy_J"));
  EXPECT_EQ(*FindMetric(whole, "control_energy_excess_tracking_pct"),
            *FindMetric(whole, "control_energy_excess_pct"));

  // From 20 s: each value is the direct function on [20, T]; the full-run names keep [0, T].
  ctx.tracking_start_s = 20.0;
  const auto phase = ComputeRunMetrics(log, ctx, opt);
  const TimeWindow w{20.0, std::numeric_limits<double>::infinity()};
  const auto norm = *ComputeErrorStats(log, ErrorSignal::kPositionNorm, w);
  EXPECT_EQ(*FindMetric(phase, "ise_pos_tracking"), norm.ise);
  EXPECT_EQ(*FindMetric(phase, "rmse_pos_tracking_m"), norm.rmse);
  EXPECT_EQ(*FindMetric(phase, "max_error_tracking_m"), norm.max_abs);
  EXPECT_EQ(*FindMetric(phase, "chattering_tracking_pct"), *ComputeChattering(log, opt, w));
  const auto energy = *ComputeControlEnergy(log, Paper(), w);
  EXPECT_EQ(*FindMetric(phase, "control_energy_tracking_J"), energy.energy_J);
  EXPECT_EQ(*FindMetric(phase, "control_energy_excess_tracking_pct"), *energy.excess_pct);
  EXPECT_EQ(*FindMetric(phase, "ise_pos"), *FindMetric(whole, "ise_pos"));
  EXPECT_LT(*FindMetric(phase, "ise_pos_tracking"), *FindMetric(phase, "ise_pos"));

  // A phase that starts after the log ends is empty: undefined, not an error.
  ctx.tracking_start_s = 1e4;
  const auto empty = ComputeRunMetrics(log, ctx, opt);
  EXPECT_FALSE(FindMetric(empty, "ise_pos_tracking"));
  EXPECT_FALSE(FindMetric(empty, "chattering_tracking_pct"));
  EXPECT_TRUE(FindMetric(empty, "ise_pos"));
}

TEST(ComputeRunMetrics, StepRunWithDisturbanceOnset) {
  const double tau = 0.8;
  // Steps of 5 m in x and 3 m in z from the origin; a 2-m error in y and a d_x step after 20 s.
  const SimLog log = MakeLog(30.0, 1000.0, [=](double t, SimLog& l) {
    l.Set(LogColumn::kXRef, 5.0);
    l.Set(LogColumn::kZRef, 3.0);
    l.Set(LogColumn::kX, 5.0 * (1.0 - std::exp(-t / tau)));
    l.Set(LogColumn::kZ, 3.0 * (1.0 - std::exp(-t / (2.0 * tau))));
    l.Set(LogColumn::kY, t >= 20.0 ? 2.0 : 0.0);
    l.Set(LogColumn::kDx, t >= 20.0 ? 1.0 : 0.0);
    l.Set(LogColumn::kDhatX, t >= 20.0 ? 1.0 - std::exp(-5.0 * (t - 20.0)) : 0.0);
  });
  RunMetricContext ctx;
  ctx.reference_kind = ReferenceKind::kStep;
  ctx.disturbance_onset_s = 20.0;
  ctx.observer_delay_channel = DisturbanceChannel::kX;
  const auto metrics = ComputeRunMetrics(log, ctx);
  // z is the slower channel: 3-m step, band 0.06 m, tau_z = 1.6 s.
  EXPECT_NEAR(*FindMetric(metrics, "settling_time_s"), 2.0 * tau * std::log(50.0), 1e-5);
  EXPECT_DOUBLE_EQ(*FindMetric(metrics, "overshoot_pct"), 0.0);
  EXPECT_DOUBLE_EQ(*FindMetric(metrics, "overshoot_x_pct"), 0.0);
  EXPECT_FALSE(FindMetric(metrics, "overshoot_y_pct"));  // no step in y
  EXPECT_NEAR(*FindMetric(metrics, "do_delay_s"), std::log(10.0) / 5.0, 1e-3);
  EXPECT_NEAR(*FindMetric(metrics, "ise_pos_after_disturbance"), 4.0 * 10.0, 1e-3);
  EXPECT_DOUBLE_EQ(*FindMetric(metrics, "remains_deviated"), 1.0);
  EXPECT_NEAR(*FindMetric(metrics, "first_deviation_s"), 20.0, 1e-9);
}

TEST(ComputeRunMetrics, EmptyLogIsAllUndefined) {
  RunMetricContext ctx;
  ctx.airframe = Paper();
  ctx.reference_length_m = 1.0;
  ctx.disturbance_onset_s = 5.0;
  ctx.observer_delay_channel = DisturbanceChannel::kZ;
  for (const SimLog& log : {SimLog(8), MakeLog(0.0, 1000.0)}) {
    const auto metrics = ComputeRunMetrics(log, ctx);
    ASSERT_EQ(metrics.size(), MetricTable().size());
    for (const NamedMetric& m : metrics) {
      // One row has a defined tilt, saturation and PE error (all 0); nothing that needs time.
      if (m.name == "max_tilt_rad" || m.name == "saturation_fraction" ||
          m.name.starts_with("pe_rms_")) {
        continue;
      }
      EXPECT_FALSE(m.value) << m.name << " = " << *m.value;
    }
  }
}

TEST(ComputeRunMetrics, RejectsInvalidOptions) {
  MetricOptions opt;
  opt.chattering_window_s = -1.0;
  EXPECT_THROW(ComputeRunMetrics(HoverRun(), {}, opt), std::invalid_argument);
}

TEST(MetricOptions, DefaultsAreTheSpecAndValid) {
  const MetricOptions opt;
  EXPECT_TRUE(opt.Validate().empty());
  // Spec §16.1.
  EXPECT_DOUBLE_EQ(opt.chattering_window_s, 0.2);
  EXPECT_DOUBLE_EQ(opt.steady_state_window_s, 10.0);
  EXPECT_DOUBLE_EQ(opt.settle_floor_m, 0.05);
  EXPECT_DOUBLE_EQ(opt.deviation_threshold_m, 0.2);
  EXPECT_DOUBLE_EQ(opt.return_threshold_m, 0.1);
  EXPECT_DOUBLE_EQ(opt.deviation_dwell_s, 1.0);
  EXPECT_DOUBLE_EQ(opt.deviation_guard_s, 15.0);
  EXPECT_TRUE(Paper().Validate().empty());
}

TEST(MetricOptions, IssuesAreKeyedByField) {
  MetricOptions opt;
  opt.chattering_window_s = 0.0;
  opt.settle_band_fraction = 1.5;
  opt.pe_delay_step_s = std::nan("");
  opt.return_threshold_m = 0.3;  // above the deviation threshold
  opt.do_delay_hold_s = -1.0;
  const ValidationIssues issues = opt.Validate();
  EXPECT_EQ(issues.size(), 5u);
  for (const char* key : {"chattering_window_s", "settle_band_fraction", "pe_delay_step_s",
                          "return_threshold_m", "do_delay_hold_s"}) {
    EXPECT_TRUE(HasKey(issues, key)) << key;
  }
  opt = MetricOptions{};
  opt.pe_delay_step_s = 1e-9;  // 1e9 lags
  EXPECT_TRUE(HasKey(opt.Validate(), "pe_delay_step_s"));
  AirframeConstants a = Paper();
  a.drag_coeff = 0.0;
  a.mass_kg = -1.0;
  EXPECT_TRUE(HasKey(a.Validate(), "drag_coeff"));
  EXPECT_TRUE(HasKey(a.Validate(), "mass_kg"));
}

}  // namespace
}  // namespace rotorlab
