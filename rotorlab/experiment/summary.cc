#include "rotorlab/experiment/summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <span>
#include <stdexcept>
#include <utility>

#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab {
namespace {

enum class Direction { kLower, kHigher, kNone };

struct MetricDirection {
  std::string_view name;
  Direction direction;
};

// One explicit decision per MetricTable() row (summary_test checks that none is missing, so a new
// metric must be decided here). kNone is for values that are not scores:
//   control_energy_ref_J     the energy of ideal tracking, a reference for CIE%, not the
//                            controller's doing;
//   sse_bias_*               signed means: the best value is 0, so neither lower nor higher is
//                            better (steady_state_error_m scores the magnitude);
//   first_deviation_s,       instants on the log clock, defined only for runs that deviate and
//   first_return_s           set by when the disturbance strikes; deviation_count and
//                            deviated_time_s score the deviations.
// Everything else is an error, a ripple, an effort, a delay, a duration or a count: lower is
// better.
constexpr std::array kDirections = {
    // M1
    MetricDirection{"ise_x", Direction::kLower},
    MetricDirection{"ise_y", Direction::kLower},
    MetricDirection{"ise_z", Direction::kLower},
    MetricDirection{"ise_psi", Direction::kLower},
    MetricDirection{"ise_pos", Direction::kLower},
    MetricDirection{"ise_pos_after_disturbance", Direction::kLower},
    MetricDirection{"iae_x", Direction::kLower},
    MetricDirection{"iae_y", Direction::kLower},
    MetricDirection{"iae_z", Direction::kLower},
    MetricDirection{"iae_psi", Direction::kLower},
    MetricDirection{"iae_pos", Direction::kLower},
    MetricDirection{"itae_pos", Direction::kLower},
    MetricDirection{"rmse_x_m", Direction::kLower},
    MetricDirection{"rmse_y_m", Direction::kLower},
    MetricDirection{"rmse_z_m", Direction::kLower},
    MetricDirection{"rmse_psi_rad", Direction::kLower},
    MetricDirection{"rmse_pos_m", Direction::kLower},
    MetricDirection{"max_error_x_m", Direction::kLower},
    MetricDirection{"max_error_y_m", Direction::kLower},
    MetricDirection{"max_error_z_m", Direction::kLower},
    MetricDirection{"max_error_psi_rad", Direction::kLower},
    MetricDirection{"max_error_m", Direction::kLower},
    // M2
    MetricDirection{"chattering_pct", Direction::kLower},
    MetricDirection{"ripple_U1_pct", Direction::kLower},
    MetricDirection{"ripple_U2_pct", Direction::kLower},
    MetricDirection{"ripple_U3_pct", Direction::kLower},
    MetricDirection{"ripple_U4_pct", Direction::kLower},
    MetricDirection{"tv_U1", Direction::kLower},
    MetricDirection{"tv_U2", Direction::kLower},
    MetricDirection{"tv_U3", Direction::kLower},
    MetricDirection{"tv_U4", Direction::kLower},
    // M3
    MetricDirection{"control_energy_J", Direction::kLower},
    MetricDirection{"control_energy_ref_J", Direction::kNone},
    MetricDirection{"control_energy_excess_pct", Direction::kLower},
    MetricDirection{"input_square_integral", Direction::kLower},
    // M4
    MetricDirection{"steady_state_error_m", Direction::kLower},
    MetricDirection{"steady_state_error_pct", Direction::kLower},
    MetricDirection{"sse_bias_x_m", Direction::kNone},
    MetricDirection{"sse_bias_y_m", Direction::kNone},
    MetricDirection{"sse_bias_z_m", Direction::kNone},
    MetricDirection{"sse_bias_psi_rad", Direction::kNone},
    // M5, M6
    MetricDirection{"settling_time_s", Direction::kLower},
    MetricDirection{"overshoot_pct", Direction::kLower},
    MetricDirection{"overshoot_x_pct", Direction::kLower},
    MetricDirection{"overshoot_y_pct", Direction::kLower},
    MetricDirection{"overshoot_z_pct", Direction::kLower},
    // M7
    MetricDirection{"pe_delay_s", Direction::kLower},
    MetricDirection{"pe_delay_rms_m", Direction::kLower},
    MetricDirection{"pe_rms_x_m", Direction::kLower},
    MetricDirection{"pe_rms_y_m", Direction::kLower},
    MetricDirection{"pe_rms_z_m", Direction::kLower},
    MetricDirection{"pe_rms_vx_mps", Direction::kLower},
    MetricDirection{"pe_rms_vy_mps", Direction::kLower},
    MetricDirection{"pe_rms_vz_mps", Direction::kLower},
    MetricDirection{"do_delay_s", Direction::kLower},
    MetricDirection{"do_rms_x_mps2", Direction::kLower},
    MetricDirection{"do_rms_y_mps2", Direction::kLower},
    MetricDirection{"do_rms_z_mps2", Direction::kLower},
    MetricDirection{"do_rms_phi_radps2", Direction::kLower},
    MetricDirection{"do_rms_theta_radps2", Direction::kLower},
    MetricDirection{"do_rms_psi_radps2", Direction::kLower},
    // M8
    MetricDirection{"deviation_count", Direction::kLower},
    MetricDirection{"first_deviation_s", Direction::kNone},
    MetricDirection{"first_return_s", Direction::kNone},
    MetricDirection{"remains_deviated", Direction::kLower},
    MetricDirection{"deviated_time_s", Direction::kLower},
    // Extras
    MetricDirection{"saturation_fraction", Direction::kLower},
    MetricDirection{"max_tilt_rad", Direction::kLower},
    // Tracking phase
    MetricDirection{"ise_pos_tracking", Direction::kLower},
    MetricDirection{"rmse_pos_tracking_m", Direction::kLower},
    MetricDirection{"max_error_tracking_m", Direction::kLower},
    MetricDirection{"chattering_tracking_pct", Direction::kLower},
    MetricDirection{"control_energy_tracking_J", Direction::kLower},
    MetricDirection{"control_energy_excess_tracking_pct", Direction::kLower},
};

// The record's value of table row `row`; records follow table order (runner.h), so the direct
// index is the common case and the name search only guards against a record built otherwise.
std::optional<double> ValueOf(const RunRecord& record, std::size_t row, std::string_view name) {
  if (row < record.metrics.size() && record.metrics[row].name == name) {
    return record.metrics[row].value;
  }
  return FindMetric(record.metrics, name);
}

using GroupKey = std::pair<std::string_view, std::string_view>;

// One group's records by seed position (nullptr where the run is missing), and its metric values
// by table row then seed position (nullopt where missing, diverged or undefined): the paired
// comparison needs them aligned by seed, whatever the order of `records`.
struct GroupRuns {
  std::vector<const RunRecord*> by_seed;
  std::vector<std::vector<std::optional<double>>> values;
  std::vector<std::size_t> undefined;
};

GroupRuns CollectValues(std::vector<const RunRecord*> by_seed) {
  const std::span<const MetricInfo> table = MetricTable();
  GroupRuns g;
  g.by_seed = std::move(by_seed);
  g.values.assign(table.size(), std::vector<std::optional<double>>(g.by_seed.size()));
  g.undefined.assign(table.size(), 0);
  for (std::size_t s = 0; s < g.by_seed.size(); ++s) {
    const RunRecord* r = g.by_seed[s];
    // A diverged run's metrics describe a truncated log: it is a failure, not a sample.
    if (r == nullptr || r->diverged()) continue;
    for (std::size_t m = 0; m < table.size(); ++m) {
      g.values[m][s] = ValueOf(*r, m, table[m].name);
      if (!g.values[m][s]) ++g.undefined[m];
    }
  }
  return g;
}

}  // namespace

std::optional<Better> MetricBetter(std::string_view metric) {
  for (const MetricDirection& d : kDirections) {
    if (d.name != metric) continue;
    switch (d.direction) {
      case Direction::kLower:
        return Better::kLower;
      case Direction::kHigher:
        return Better::kHigher;
      case Direction::kNone:
        return std::nullopt;
    }
  }
  return std::nullopt;
}

ExperimentSummary SummarizeExperiment(const ExperimentPlan& plan,
                                      const std::vector<RunRecord>& records) {
  std::map<std::uint64_t, std::size_t> seed_pos;
  for (std::size_t i = 0; i < plan.seeds.size(); ++i) seed_pos.emplace(plan.seeds[i], i);
  SamplePairing by_seed;
  by_seed.samples = plan.seeds.size();
  by_seed.slot = [&seed_pos](const RunRecord& r) -> std::optional<std::size_t> {
    const auto s = seed_pos.find(r.seed);
    if (s == seed_pos.end()) return std::nullopt;
    return s->second;
  };
  return SummarizeExperiment(plan, records, by_seed);
}

ExperimentSummary SummarizeExperiment(const ExperimentPlan& plan,
                                      const std::vector<RunRecord>& records,
                                      const SamplePairing& pairing) {
  std::map<GroupKey, std::size_t> group_pos;
  for (std::size_t i = 0; i < plan.groups.size(); ++i) {
    group_pos.emplace(GroupKey{plan.groups[i].scenario, plan.groups[i].controller}, i);
  }

  // A record outside the plan or a second record of one run means the caller mixed results of
  // different plans (or resumed wrongly): summarising them would silently pair the wrong runs.
  std::vector<std::vector<const RunRecord*>> slots(
      plan.groups.size(), std::vector<const RunRecord*>(pairing.samples, nullptr));
  for (const RunRecord& r : records) {
    const auto g = group_pos.find(GroupKey{r.scenario, r.controller});
    const std::optional<std::size_t> s = pairing.slot(r);
    if (g == group_pos.end() || !s || *s >= pairing.samples) {
      throw std::invalid_argument(
          fmt::format("SummarizeExperiment: record {} ({} / {}, seed {}) is not in the plan",
                      r.index, r.scenario, r.controller, r.seed));
    }
    const RunRecord*& slot = slots[g->second][*s];
    if (slot != nullptr) {
      throw std::invalid_argument(
          fmt::format("SummarizeExperiment: two records for {} / {}, seed {}", r.scenario,
                      r.controller, r.seed));
    }
    slot = &r;
  }

  std::vector<GroupRuns> runs;
  runs.reserve(plan.groups.size());
  for (auto& by_seed : slots) runs.push_back(CollectValues(std::move(by_seed)));

  const std::span<const MetricInfo> table = MetricTable();
  ExperimentSummary out;
  out.baseline = plan.baseline;
  out.runs_planned = plan.groups.size() * pairing.samples;
  out.runs_done = records.size();
  out.groups.reserve(plan.groups.size());
  for (std::size_t gi = 0; gi < plan.groups.size(); ++gi) {
    const RunGroup& group = plan.groups[gi];
    const GroupRuns& g = runs[gi];
    GroupSummary gs;
    gs.scenario = group.scenario;
    gs.controller = group.controller;

    double mean_us_sum = 0.0;
    double wall_sum = 0.0;
    for (const RunRecord* r : g.by_seed) {
      if (r == nullptr) continue;
      ++gs.runs;
      if (r->diverged()) ++gs.failures;
      // Timing counts every run that executed: a diverged run's controller calls were as real.
      mean_us_sum += r->timing.mean_us;
      gs.compute_p99_us = std::max(gs.compute_p99_us, r->timing.p99_us);
      wall_sum += r->wall_time_s;
    }
    if (gs.runs > 0) {
      const double n = static_cast<double>(gs.runs);
      gs.failure_rate = static_cast<double>(gs.failures) / n;
      gs.compute_mean_us = mean_us_sum / n;
      gs.wall_time_mean_s = wall_sum / n;
    }

    const GroupRuns* base = nullptr;
    if (plan.baseline && group.controller != *plan.baseline) {
      const auto b = group_pos.find(GroupKey{group.scenario, *plan.baseline});
      if (b != group_pos.end()) base = &runs[b->second];
    }

    gs.metrics.reserve(table.size());
    for (std::size_t m = 0; m < table.size(); ++m) {
      // A metric without a direction still gets statistics and differences (their means are
      // meaningful); worst, cvar90 and win_rate then follow the lower-is-better default and a
      // writer should show them only where MetricBetter has a value.
      const Better better = MetricBetter(table[m].name).value_or(Better::kLower);
      MetricSummary ms;
      ms.metric = table[m].name;
      ms.undefined = g.undefined[m];
      std::vector<double> defined;
      defined.reserve(g.values[m].size());
      for (const std::optional<double>& v : g.values[m]) {
        if (v) defined.push_back(*v);
      }
      ms.stats = Summarize(defined, better);
      if (base != nullptr) ms.vs_baseline = ComparePaired(g.values[m], base->values[m], better);
      gs.metrics.push_back(std::move(ms));
    }
    out.groups.push_back(std::move(gs));
  }
  out.findings = ComputeFindings(
      plan,
      [&](std::size_t g, std::size_t row) {
        return std::span<const std::optional<double>>(runs[g].values[row]);
      },
      pairing.samples);
  return out;
}

const GroupSummary* FindGroup(const ExperimentSummary& summary, std::string_view scenario,
                              std::string_view controller) {
  for (const GroupSummary& g : summary.groups) {
    if (g.scenario == scenario && g.controller == controller) return &g;
  }
  return nullptr;
}

const MetricSummary* FindMetricSummary(const GroupSummary& group, std::string_view metric) {
  for (const MetricSummary& m : group.metrics) {
    if (m.metric == metric) return &m;
  }
  return nullptr;
}

}  // namespace rotorlab
