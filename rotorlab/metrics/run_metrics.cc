#include "rotorlab/metrics/run_metrics.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "rotorlab/metrics/control_metrics.h"
#include "rotorlab/metrics/deviation.h"
#include "rotorlab/metrics/estimation_metrics.h"
#include "rotorlab/metrics/signal_ops.h"
#include "rotorlab/metrics/tracking_metrics.h"

namespace rotorlab {
namespace {

// Keep in step with the table in docs/metrics.md (tests/metrics/metrics_doc_test.cc).
constexpr std::array kTable = {
    // M1
    MetricInfo{"ise_x", "m^2*s", "integral of e_x^2"},
    MetricInfo{"ise_y", "m^2*s", "integral of e_y^2"},
    MetricInfo{"ise_z", "m^2*s", "integral of e_z^2"},
    MetricInfo{"ise_psi", "rad^2*s", "integral of e_psi^2 (wrapped)"},
    MetricInfo{"ise_pos", "m^2*s", "ISE_pos = ise_x + ise_y + ise_z"},
    MetricInfo{"ise_pos_after_disturbance", "m^2*s",
               "ISE_pos from the disturbance onset t_d to the end"},
    MetricInfo{"iae_x", "m*s", "integral of abs(e_x)"},
    MetricInfo{"iae_y", "m*s", "integral of abs(e_y)"},
    MetricInfo{"iae_z", "m*s", "integral of abs(e_z)"},
    MetricInfo{"iae_psi", "rad*s", "integral of abs(e_psi)"},
    MetricInfo{"iae_pos", "m*s", "integral of norm(e_p)"},
    MetricInfo{"itae_pos", "m*s^2", "integral of t norm(e_p)"},
    MetricInfo{"rmse_x_m", "m", "RMS of e_x"},
    MetricInfo{"rmse_y_m", "m", "RMS of e_y"},
    MetricInfo{"rmse_z_m", "m", "RMS of e_z"},
    MetricInfo{"rmse_psi_rad", "rad", "RMS of e_psi"},
    MetricInfo{"rmse_pos_m", "m", "RMS of norm(e_p)"},
    MetricInfo{"max_error_x_m", "m", "max abs(e_x)"},
    MetricInfo{"max_error_y_m", "m", "max abs(e_y)"},
    MetricInfo{"max_error_z_m", "m", "max abs(e_z)"},
    MetricInfo{"max_error_psi_rad", "rad", "max abs(e_psi)"},
    MetricInfo{"max_error_m", "m", "max norm(e_p)"},
    // M2
    MetricInfo{"chattering_pct", "%", "rotor-speed ripple about the 0.2-s moving average"},
    MetricInfo{"ripple_U1_pct", "%", "RMS ripple of U1 over m g"},
    MetricInfo{"ripple_U2_pct", "%", "RMS ripple of U2 over m g"},
    MetricInfo{"ripple_U3_pct", "%", "RMS ripple of U3 over m g"},
    MetricInfo{"ripple_U4_pct", "%", "RMS ripple of U4 over (K_d/K_t) m g"},
    MetricInfo{"tv_U1", "N/s", "total variation of U1 per second"},
    MetricInfo{"tv_U2", "N/s", "total variation of U2 per second"},
    MetricInfo{"tv_U3", "N/s", "total variation of U3 per second"},
    MetricInfo{"tv_U4", "N*m/s", "total variation of U4 per second"},
    // M3
    MetricInfo{"control_energy_J", "J", "integral of sum K_d abs(Omega_i)^3"},
    MetricInfo{"control_energy_ref_J", "J",
               "the same for ideal tracking with T_ref = m norm(a_ref + g e3)"},
    MetricInfo{"control_energy_excess_pct", "%", "CIE% = 100 (E - E_ref) / E_ref"},
    MetricInfo{"input_square_integral", "mixed", "integral of sum U_j^2 (raw)"},
    // M4
    MetricInfo{"steady_state_error_m", "m", "RMS of norm(e_p) over the last T_ss"},
    MetricInfo{"steady_state_error_pct", "%", "100 steady_state_error_m / L_ref"},
    MetricInfo{"sse_bias_x_m", "m", "mean e_x over the last T_ss"},
    MetricInfo{"sse_bias_y_m", "m", "mean e_y over the last T_ss"},
    MetricInfo{"sse_bias_z_m", "m", "mean e_z over the last T_ss"},
    MetricInfo{"sse_bias_psi_rad", "rad", "mean e_psi over the last T_ss"},
    // M5, M6
    MetricInfo{"settling_time_s", "s", "2% settling time (step kind: the slowest axis)"},
    MetricInfo{"overshoot_pct", "%", "largest overshoot of the three axes"},
    MetricInfo{"overshoot_x_pct", "%", "overshoot of x"},
    MetricInfo{"overshoot_y_pct", "%", "overshoot of y"},
    MetricInfo{"overshoot_z_pct", "%", "overshoot of z"},
    // M7
    MetricInfo{"pe_delay_s", "s", "lag of x_hat behind x"},
    MetricInfo{"pe_delay_rms_m", "m", "RMS of x_hat(t) - x(t - pe_delay_s)"},
    MetricInfo{"pe_rms_x_m", "m", "RMS of x_hat - x"},
    MetricInfo{"pe_rms_y_m", "m", "RMS of y_hat - y"},
    MetricInfo{"pe_rms_z_m", "m", "RMS of z_hat - z"},
    MetricInfo{"pe_rms_vx_mps", "m/s", "RMS of vx_hat - vx"},
    MetricInfo{"pe_rms_vy_mps", "m/s", "RMS of vy_hat - vy"},
    MetricInfo{"pe_rms_vz_mps", "m/s", "RMS of vz_hat - vz"},
    MetricInfo{"do_delay_s", "s", "time for dhat to settle within 10% of a disturbance step"},
    MetricInfo{"do_rms_x_mps2", "m/s^2", "RMS of dhat_x - d_x"},
    MetricInfo{"do_rms_y_mps2", "m/s^2", "RMS of dhat_y - d_y"},
    MetricInfo{"do_rms_z_mps2", "m/s^2", "RMS of dhat_z - d_z"},
    MetricInfo{"do_rms_phi_radps2", "rad/s^2", "RMS of dhat_phi - d_phi"},
    MetricInfo{"do_rms_theta_radps2", "rad/s^2", "RMS of dhat_theta - d_theta"},
    MetricInfo{"do_rms_psi_radps2", "rad/s^2", "RMS of dhat_psi - d_psi"},
    // M8
    MetricInfo{"deviation_count", "1", "number of deviation intervals after t_guard"},
    MetricInfo{"first_deviation_s", "s", "start of the first deviation"},
    MetricInfo{"first_return_s", "s", "return of the first deviation"},
    MetricInfo{"remains_deviated", "1", "1 when the last deviation has no return (else 0)"},
    MetricInfo{"deviated_time_s", "s", "total time inside deviation intervals"},
    // Extras
    MetricInfo{"saturation_fraction", "1", "fraction of log rows with a clipped rotor"},
    MetricInfo{"max_tilt_rad", "rad", "max acos(cos phi cos theta)"},
    // The tracking phase [metrics.tracking_start_s, T] (the whole run when unset)
    MetricInfo{"ise_pos_tracking", "m^2*s", "ISE_pos over the tracking phase"},
    MetricInfo{"rmse_pos_tracking_m", "m", "RMS of norm(e_p) over the tracking phase"},
    MetricInfo{"max_error_tracking_m", "m", "max norm(e_p) over the tracking phase"},
    MetricInfo{"chattering_tracking_pct", "%", "chattering_pct over the tracking phase"},
    MetricInfo{"control_energy_tracking_J", "J", "control_energy_J over the tracking phase"},
    MetricInfo{"control_energy_excess_tracking_pct", "%",
               "control_energy_excess_pct over the tracking phase"},
};

class MetricSink {
 public:
  MetricSink() {
    values_.reserve(kTable.size());
    for (const MetricInfo& info : kTable) values_.push_back({info.name, std::nullopt});
  }
  void Set(std::string_view name, std::optional<double> value) {
    for (NamedMetric& m : values_) {
      if (m.name == name) {
        m.value = value && std::isfinite(*value) ? value : std::nullopt;
        return;
      }
    }
    throw std::logic_error("metric not in MetricTable(): " + std::string(name));
  }
  std::vector<NamedMetric> Release() { return std::move(values_); }

 private:
  std::vector<NamedMetric> values_;
};

template <class T, class F>
std::optional<double> Map(const std::optional<T>& v, F f) {
  return v ? std::optional<double>(f(*v)) : std::nullopt;
}

std::optional<double> MaxOfDefined(std::initializer_list<std::optional<double>> values) {
  std::optional<double> out;
  for (const auto& v : values) {
    if (v) out = std::max(out.value_or(*v), *v);
  }
  return out;
}

// The table names of one error signal's M1 statistics (empty: not reported).
struct ErrorStatNames {
  ErrorSignal signal;
  std::string_view ise, iae, itae, rmse, max_abs;
};

void AddTracking(const SimLog& log, const RunMetricContext& context, MetricSink& sink) {
  constexpr std::array<ErrorStatNames, 5> kSignals = {{
      {ErrorSignal::kX, "ise_x", "iae_x", "", "rmse_x_m", "max_error_x_m"},
      {ErrorSignal::kY, "ise_y", "iae_y", "", "rmse_y_m", "max_error_y_m"},
      {ErrorSignal::kZ, "ise_z", "iae_z", "", "rmse_z_m", "max_error_z_m"},
      {ErrorSignal::kPsi, "ise_psi", "iae_psi", "", "rmse_psi_rad", "max_error_psi_rad"},
      {ErrorSignal::kPositionNorm, "ise_pos", "iae_pos", "itae_pos", "rmse_pos_m", "max_error_m"},
  }};
  const auto stats = ComputeAllErrorStats(log);
  for (const ErrorStatNames& n : kSignals) {
    const auto& s = stats[static_cast<std::size_t>(n.signal)];
    sink.Set(n.ise, Map(s, [](const ErrorStats& v) { return v.ise; }));
    sink.Set(n.iae, Map(s, [](const ErrorStats& v) { return v.iae; }));
    if (!n.itae.empty()) sink.Set(n.itae, Map(s, [](const ErrorStats& v) { return v.itae; }));
    sink.Set(n.rmse, Map(s, [](const ErrorStats& v) { return v.rmse; }));
    sink.Set(n.max_abs, Map(s, [](const ErrorStats& v) { return v.max_abs; }));
  }
  if (context.disturbance_onset_s) {
    const auto after =
        ComputeErrorStats(log, ErrorSignal::kPositionNorm,
                          {*context.disturbance_onset_s, std::numeric_limits<double>::infinity()});
    sink.Set("ise_pos_after_disturbance", Map(after, [](const ErrorStats& v) { return v.ise; }));
  }
}

void AddControl(const SimLog& log, const RunMetricContext& context, const MetricOptions& options,
                MetricSink& sink) {
  sink.Set("chattering_pct", ComputeChattering(log, options));
  const bool airframe_ok = context.airframe && context.airframe->Validate().empty();
  if (airframe_ok) {
    const PerInput ripple =
        ComputeInputRipple(log, DefaultRippleScales(*context.airframe), options);
    const auto energy = ComputeControlEnergy(log, *context.airframe);
    sink.Set("ripple_U1_pct", ripple[0]);
    sink.Set("ripple_U2_pct", ripple[1]);
    sink.Set("ripple_U3_pct", ripple[2]);
    sink.Set("ripple_U4_pct", ripple[3]);
    sink.Set("control_energy_J", Map(energy, [](const ControlEnergy& e) { return e.energy_J; }));
    sink.Set("control_energy_ref_J",
             Map(energy, [](const ControlEnergy& e) { return e.reference_energy_J; }));
    sink.Set("control_energy_excess_pct", energy ? energy->excess_pct : std::nullopt);
  }
  sink.Set("input_square_integral", ComputeInputSquareIntegral(log));
  const PerInput tv = ComputeTotalVariation(log);
  sink.Set("tv_U1", tv[0]);
  sink.Set("tv_U2", tv[1]);
  sink.Set("tv_U3", tv[2]);
  sink.Set("tv_U4", tv[3]);
  sink.Set("saturation_fraction", ComputeSaturationFraction(log));
  sink.Set("max_tilt_rad", ComputeMaxTilt(log));
}

void AddSteadyStateAndTransient(const SimLog& log, const RunMetricContext& context,
                                const MetricOptions& options, MetricSink& sink) {
  const auto sse = ComputeSteadyStateError(log, options, context.reference_length_m);
  sink.Set("steady_state_error_m", Map(sse, [](const SteadyStateError& s) { return s.rms_m; }));
  sink.Set("steady_state_error_pct", sse ? sse->pct : std::nullopt);
  sink.Set("sse_bias_x_m", Map(sse, [](const SteadyStateError& s) { return s.bias_x_m; }));
  sink.Set("sse_bias_y_m", Map(sse, [](const SteadyStateError& s) { return s.bias_y_m; }));
  sink.Set("sse_bias_z_m", Map(sse, [](const SteadyStateError& s) { return s.bias_z_m; }));
  sink.Set("sse_bias_psi_rad", Map(sse, [](const SteadyStateError& s) { return s.bias_psi_rad; }));

  // Spec §14 M5: the transient is judged on [0, t_d), before the disturbance starts; half a sample
  // before t_d excludes the row at t_d itself.
  TimeWindow transient;
  if (context.disturbance_onset_s) {
    transient.end_s = *context.disturbance_onset_s - 0.5 * SampleInterval(log).value_or(0.0);
  }
  constexpr std::array kChannels = {ErrorChannel::kX, ErrorChannel::kY, ErrorChannel::kZ};
  std::array<std::optional<double>, 3> overshoot;
  if (context.reference_kind == ReferenceKind::kStep) {
    std::optional<double> settling = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
      const auto ts = ComputeStepSettlingTime(log, kChannels[c], options, transient);
      settling = ts && settling ? std::optional<double>(std::max(*settling, *ts)) : std::nullopt;
      overshoot[c] = ComputeStepOvershoot(log, kChannels[c], options, transient);
    }
    sink.Set("settling_time_s", context.settling_measurable ? settling : std::nullopt);
  } else {
    sink.Set("settling_time_s", context.settling_measurable
                                    ? ComputeTrackingSettlingTime(log, options, transient)
                                    : std::nullopt);
    for (std::size_t c = 0; c < 3; ++c) {
      overshoot[c] = ComputeTrackingOvershoot(log, kChannels[c], options, transient);
    }
  }
  sink.Set("overshoot_x_pct", overshoot[0]);
  sink.Set("overshoot_y_pct", overshoot[1]);
  sink.Set("overshoot_z_pct", overshoot[2]);
  sink.Set("overshoot_pct", MaxOfDefined({overshoot[0], overshoot[1], overshoot[2]}));
}

void AddEstimation(const SimLog& log, const RunMetricContext& context, const MetricOptions& options,
                   MetricSink& sink) {
  const auto delay = EstimatePositionDelay(log, Axis::kX, options);
  sink.Set("pe_delay_s", Map(delay, [](const PositionDelay& d) { return d.delay_s; }));
  sink.Set("pe_delay_rms_m", Map(delay, [](const PositionDelay& d) { return d.rms_m; }));
  const PositionEstimateRms rms = ComputePositionEstimateRms(log);
  sink.Set("pe_rms_x_m", rms.position_m[0]);
  sink.Set("pe_rms_y_m", rms.position_m[1]);
  sink.Set("pe_rms_z_m", rms.position_m[2]);
  sink.Set("pe_rms_vx_mps", rms.velocity_mps[0]);
  sink.Set("pe_rms_vy_mps", rms.velocity_mps[1]);
  sink.Set("pe_rms_vz_mps", rms.velocity_mps[2]);
  if (context.disturbance_onset_s && context.observer_delay_channel) {
    sink.Set("do_delay_s", ComputeObserverDelay(log, *context.observer_delay_channel,
                                                *context.disturbance_onset_s, options));
  }
  constexpr std::array<std::pair<DisturbanceChannel, std::string_view>, 6> kChannels = {{
      {DisturbanceChannel::kX, "do_rms_x_mps2"},
      {DisturbanceChannel::kY, "do_rms_y_mps2"},
      {DisturbanceChannel::kZ, "do_rms_z_mps2"},
      {DisturbanceChannel::kPhi, "do_rms_phi_radps2"},
      {DisturbanceChannel::kTheta, "do_rms_theta_radps2"},
      {DisturbanceChannel::kPsi, "do_rms_psi_radps2"},
  }};
  for (const auto& [channel, name] : kChannels) sink.Set(name, ComputeObserverRms(log, channel));
}

// The time-integrated and extreme metrics again over the tracking phase (docs/metrics.md).
void AddTrackingPhase(const SimLog& log, const RunMetricContext& context,
                      const MetricOptions& options, MetricSink& sink) {
  TimeWindow phase;
  if (context.tracking_start_s) phase.begin_s = *context.tracking_start_s;
  const auto norm = ComputeErrorStats(log, ErrorSignal::kPositionNorm, phase);
  sink.Set("ise_pos_tracking", Map(norm, [](const ErrorStats& v) { return v.ise; }));
  sink.Set("rmse_pos_tracking_m", Map(norm, [](const ErrorStats& v) { return v.rmse; }));
  sink.Set("max_error_tracking_m", Map(norm, [](const ErrorStats& v) { return v.max_abs; }));
  sink.Set("chattering_tracking_pct", ComputeChattering(log, options, phase));
  if (context.airframe && context.airframe->Validate().empty()) {
    const auto energy = ComputeControlEnergy(log, *context.airframe, phase);
    sink.Set("control_energy_tracking_J",
             Map(energy, [](const ControlEnergy& e) { return e.energy_J; }));
    sink.Set("control_energy_excess_tracking_pct", energy ? energy->excess_pct : std::nullopt);
  }
}

void AddDeviation(const SimLog& log, const MetricOptions& options, MetricSink& sink) {
  const auto intervals = DetectDeviations(log, options);
  if (!intervals) return;
  const double t_end = log.column(LogColumn::kT).back();
  double deviated = 0.0;
  for (const DeviationInterval& d : *intervals) deviated += d.return_s.value_or(t_end) - d.start_s;
  sink.Set("deviation_count", static_cast<double>(intervals->size()));
  if (!intervals->empty()) {
    sink.Set("first_deviation_s", intervals->front().start_s);
    sink.Set("first_return_s", intervals->front().return_s);
  }
  sink.Set("remains_deviated", RemainsDeviated(*intervals) ? 1.0 : 0.0);
  sink.Set("deviated_time_s", deviated);
}

}  // namespace

std::span<const MetricInfo> MetricTable() {
  return kTable;
}

std::vector<NamedMetric> ComputeRunMetrics(const SimLog& log, const RunMetricContext& context,
                                           const MetricOptions& options) {
  const ValidationIssues issues = options.Validate();
  if (!issues.empty()) {
    std::vector<std::string> lines;
    for (const auto& issue : issues) lines.push_back(FormatIssue(issue));
    throw std::invalid_argument(fmt::format("invalid metric options: {}", fmt::join(lines, "; ")));
  }
  MetricSink sink;
  AddTracking(log, context, sink);
  AddControl(log, context, options, sink);
  AddSteadyStateAndTransient(log, context, options, sink);
  AddEstimation(log, context, options, sink);
  AddDeviation(log, options, sink);
  AddTrackingPhase(log, context, options, sink);
  return sink.Release();
}

std::optional<double> FindMetric(std::span<const NamedMetric> metrics, std::string_view name) {
  for (const NamedMetric& m : metrics) {
    if (m.name == name) return m.value;
  }
  return std::nullopt;
}

}  // namespace rotorlab
