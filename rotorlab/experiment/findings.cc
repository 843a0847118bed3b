#include "rotorlab/experiment/findings.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "rotorlab/experiment/summary.h"
#include "rotorlab/metrics/run_metrics.h"

namespace rotorlab {
namespace {

// The tracking-phase values stand in for their full-run counterparts (docs/metrics.md "Tracking
// phase"): the take-off from the origin is not tracking.
constexpr std::array<std::string_view, 8> kHeadline = {
    "steady_state_error_m", "rmse_pos_tracking_m",     "ise_pos_after_disturbance",
    "deviated_time_s",      "chattering_tracking_pct", "control_energy_excess_tracking_pct",
    "settling_time_s",      "overshoot_pct",
};

std::size_t MetricRow(std::string_view name) {
  const std::span<const MetricInfo> table = MetricTable();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].name == name) return i;
  }
  throw std::logic_error("findings: unknown headline metric");
}

// Mean, sd and the t interval of one sample of per-seed differences, with the sd = 0 cases made
// exact (statistics.h's MeanAndSd already returns sd = 0 and the value itself for identical
// values).
void FillStatistics(Finding& f, const std::vector<double>& diffs, Better better) {
  f.n = diffs.size();
  const std::optional<SampleStats> s = Summarize(diffs, better);
  f.mean_diff = s->mean;
  f.sd_diff = s->sd;
  const bool same =
      std::all_of(diffs.begin(), diffs.end(), [&](double d) { return d == diffs[0]; });
  if (f.n >= 2) {
    if (same) {
      f.mean_diff = diffs[0];
      f.sd_diff = 0.0;
      f.ci95_low = diffs[0];
      f.ci95_high = diffs[0];
      f.constant = diffs[0] != 0.0;
    } else {
      f.ci95_low = s->ci95_low;
      f.ci95_high = s->ci95_high;
    }
  }
  f.identical = same && diffs[0] == 0.0;
  for (const double d : diffs) {
    if (d == 0.0) {
      ++f.ties;
    } else if (better == Better::kLower ? d < 0.0 : d > 0.0) {
      ++f.wins_a;
    } else {
      ++f.wins_b;
    }
  }
  f.win_rate = (static_cast<double>(f.wins_a) + 0.5 * static_cast<double>(f.ties)) /
               static_cast<double>(f.n);
  f.verdict = Verdict::kNoDifference;
  if (f.ci95_low && f.ci95_high && !f.identical) {
    const bool below = *f.ci95_high < 0.0;
    const bool above = *f.ci95_low > 0.0;
    if (below || above) {
      const bool a_lower = below;
      f.verdict = (a_lower == (better == Better::kLower)) ? Verdict::kABetter : Verdict::kBBetter;
    }
  }
}

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// The per-seed value table of one study, scenario and metric: values[c][s] for controller c of
// the study (its order) and seed position s.
struct StudyValues {
  std::vector<std::span<const std::optional<double>>> by_controller;
  std::size_t seeds = 0;
};

class StudyFindings {
 public:
  StudyFindings(const ExperimentPlan& plan, const ExperimentStudy& study,
                const GroupMetricValues& values, std::size_t samples, std::vector<Finding>& out)
      : plan_(plan), study_(study), values_(values), samples_(samples), out_(out) {}

  void Compute() {
    for (std::size_t si = 0; si < study_.scenarios.size(); ++si) {
      const bool step = IsStep(si);
      for (const std::string_view metric : kHeadline) {
        if (!step && IsStepMetric(metric)) continue;
        const StudyValues v = Values(si, metric);
        if (v.by_controller.empty()) continue;
        const Better better = MetricBetter(metric).value_or(Better::kLower);
        Pairs(si, metric, v, better);
      }
      if (study_.design) {
        for (const std::string_view metric : kHeadline) {
          if (!step && IsStepMetric(metric)) continue;
          const StudyValues v = Values(si, metric);
          if (v.by_controller.empty()) continue;
          const Better better = MetricBetter(metric).value_or(Better::kLower);
          MainEffects(si, metric, v, better);
          Attribution(si, metric, v, better);
        }
      }
    }
  }

 private:
  // A step scenario (a hover reference) is judged on its transient as well; on a tracking scenario
  // settling and overshoot describe the take-off, not the tracking, and are left out.
  bool IsStep(std::size_t scenario) const {
    for (std::size_t c = 0; c < study_.controllers.size(); ++c) {
      const std::optional<std::size_t> g = Group(scenario, c);
      if (!g) continue;
      const std::size_t run = *g * plan_.seeds.size();
      return run < plan_.runs.size() && plan_.runs[run].params.trajectory.Holds<HoverParams>();
    }
    return false;
  }
  static bool IsStepMetric(std::string_view metric) {
    return metric == "settling_time_s" || metric == "overshoot_pct";
  }

  // The group of (scenario, controller) in the plan, if it has one.
  std::optional<std::size_t> Group(std::size_t scenario, std::size_t controller) const {
    for (std::size_t g = 0; g < plan_.groups.size(); ++g) {
      if (plan_.groups[g].scenario == study_.scenarios[scenario] &&
          plan_.groups[g].controller == study_.controllers[controller]) {
        return g;
      }
    }
    return std::nullopt;
  }

  // A controller without a group on this scenario gets an empty span: no value on any seed.
  StudyValues Values(std::size_t scenario, std::string_view metric) const {
    StudyValues out;
    const std::size_t row = MetricRow(metric);
    out.seeds = samples_;
    for (std::size_t c = 0; c < study_.controllers.size(); ++c) {
      const std::optional<std::size_t> g = Group(scenario, c);
      out.by_controller.push_back(g ? values_(*g, row) : empty_);
    }
    return out;
  }

  static bool Has(std::span<const std::optional<double>> v, std::size_t s) {
    return s < v.size() && v[s].has_value();
  }

  Finding Base(FindingKind kind, std::size_t scenario, std::string_view metric) const {
    Finding f;
    f.kind = kind;
    f.study = study_.name;
    f.scenario = study_.scenarios[scenario];
    f.metric = metric;
    return f;
  }

  void Pairs(std::size_t si, std::string_view metric, const StudyValues& v, Better better) {
    const std::size_t nc = study_.controllers.size();
    for (std::size_t i = 0; i < nc; ++i) {
      for (std::size_t j = i + 1; j < nc; ++j) {
        std::vector<double> diffs, as, bs;
        for (std::size_t s = 0; s < v.seeds; ++s) {
          if (!Has(v.by_controller[i], s) || !Has(v.by_controller[j], s)) continue;
          const double a = *v.by_controller[i][s];
          const double b = *v.by_controller[j][s];
          diffs.push_back(a - b);
          as.push_back(a);
          bs.push_back(b);
        }
        if (diffs.empty()) continue;
        Finding f = Base(FindingKind::kPair, si, metric);
        f.a = study_.controllers[i];
        f.b = study_.controllers[j];
        f.mean_a = Mean(as);
        f.mean_b = Mean(bs);
        FillStatistics(f, diffs, better);
        out_.push_back(std::move(f));
      }
    }
  }

  // The controller index of the cell with these levels.
  std::optional<std::size_t> Cell(const std::vector<std::size_t>& levels) const {
    const FactorialDesign& d = *study_.design;
    for (std::size_t c = 0; c < d.cells.size(); ++c) {
      if (d.cells[c] == levels) return c;
    }
    return std::nullopt;
  }

  std::size_t ControllerIndex(const std::string& label) const {
    const auto it = std::find(study_.controllers.begin(), study_.controllers.end(), label);
    if (it == study_.controllers.end()) throw std::logic_error("findings: unknown cell label");
    return static_cast<std::size_t>(it - study_.controllers.begin());
  }

  void MainEffects(std::size_t si, std::string_view metric, const StudyValues& v, Better better) {
    const FactorialDesign& d = *study_.design;
    for (std::size_t f = 0; f < d.factors.size(); ++f) {
      const std::size_t nl = d.factors[f].levels.size();
      for (std::size_t lb = 0; lb < nl; ++lb) {
        for (std::size_t la = lb + 1; la < nl; ++la) {
          // Cells at level la paired with the cell at level lb and the same other levels.
          std::vector<std::pair<std::size_t, std::size_t>> pairs;
          for (std::size_t c = 0; c < d.cells.size(); ++c) {
            if (d.cells[c][f] != la) continue;
            std::vector<std::size_t> other = d.cells[c];
            other[f] = lb;
            if (const auto o = Cell(other)) pairs.emplace_back(c, *o);
          }
          if (pairs.empty()) continue;
          std::vector<double> diffs, as, bs;
          for (std::size_t s = 0; s < v.seeds; ++s) {
            double sum = 0.0, sum_a = 0.0, sum_b = 0.0;
            bool complete = true;
            for (const auto& [ca, cb] : pairs) {
              if (!Has(v.by_controller[ca], s) || !Has(v.by_controller[cb], s)) {
                complete = false;
                break;
              }
              const double a = *v.by_controller[ca][s];
              const double b = *v.by_controller[cb][s];
              sum += a - b;
              sum_a += a;
              sum_b += b;
            }
            if (!complete) continue;
            const double k = static_cast<double>(pairs.size());
            diffs.push_back(sum / k);
            as.push_back(sum_a / k);
            bs.push_back(sum_b / k);
          }
          if (diffs.empty()) continue;
          Finding e = Base(FindingKind::kMainEffect, si, metric);
          e.factor = d.factors[f].name;
          e.a = d.factors[f].levels[la];
          e.b = d.factors[f].levels[lb];
          e.mean_a = Mean(as);
          e.mean_b = Mean(bs);
          FillStatistics(e, diffs, better);
          out_.push_back(std::move(e));
        }
      }
    }
  }

  void Attribution(std::size_t si, std::string_view metric, const StudyValues& v, Better better) {
    const FactorialDesign& d = *study_.design;
    if (!d.gain_from || !d.gain_to) return;
    const std::size_t from = ControllerIndex(*d.gain_from);
    const std::size_t to = ControllerIndex(*d.gain_to);
    const std::vector<std::size_t>& r = d.cells[from];
    const std::vector<std::size_t>& t = d.cells[to];
    std::vector<std::size_t> differing;
    for (std::size_t f = 0; f < d.factors.size(); ++f) {
      if (r[f] != t[f]) differing.push_back(f);
    }
    const std::size_t k = differing.size();
    if (k == 0) return;
    // The corner cells v(S), S a bit mask over `differing`.
    std::vector<std::size_t> corner(std::size_t{1} << k);
    for (std::size_t mask = 0; mask < corner.size(); ++mask) {
      std::vector<std::size_t> levels = r;
      for (std::size_t i = 0; i < k; ++i) {
        if (mask & (std::size_t{1} << i)) levels[differing[i]] = t[differing[i]];
      }
      const auto c = Cell(levels);
      if (!c) return;  // the reader requires a full factorial; kept total for hand-built plans
      corner[mask] = *c;
    }
    // Shapley weights |S|! (k - |S| - 1)! / k!.
    const auto factorial = [](std::size_t n) {
      double f = 1.0;
      for (std::size_t i = 2; i <= n; ++i) f *= static_cast<double>(i);
      return f;
    };
    std::vector<std::vector<double>> phi(k);
    std::vector<double> gain, interaction, ys_from, ys_to;
    for (std::size_t s = 0; s < v.seeds; ++s) {
      std::vector<double> val(corner.size());
      bool complete = true;
      for (std::size_t mask = 0; mask < corner.size() && complete; ++mask) {
        const auto y = v.by_controller[corner[mask]];
        complete = Has(y, s);
        if (complete) val[mask] = *y[s];
      }
      if (!complete) continue;
      for (std::size_t i = 0; i < k; ++i) {
        const std::size_t bit = std::size_t{1} << i;
        double sum = 0.0;
        for (std::size_t mask = 0; mask < corner.size(); ++mask) {
          if (mask & bit) continue;
          const auto size = static_cast<std::size_t>(std::popcount(mask));
          const double w = factorial(size) * factorial(k - size - 1) / factorial(k);
          sum += w * (val[mask | bit] - val[mask]);
        }
        phi[i].push_back(sum);
      }
      gain.push_back(val.back() - val.front());
      ys_to.push_back(val.back());
      ys_from.push_back(val.front());
      if (k == 2) interaction.push_back(val[3] - val[1] - val[2] + val[0]);
    }
    if (gain.empty()) return;

    Finding g = Base(FindingKind::kGain, si, metric);
    g.a = *d.gain_to;
    g.b = *d.gain_from;
    g.mean_a = Mean(ys_to);
    g.mean_b = Mean(ys_from);
    FillStatistics(g, gain, better);
    const double mean_gain = g.mean_diff;
    out_.push_back(g);
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t f = differing[i];
      Finding e = Base(FindingKind::kAttribution, si, metric);
      e.factor = d.factors[f].name;
      e.a = d.factors[f].levels[t[f]];
      e.b = d.factors[f].levels[r[f]];
      e.mean_a = g.mean_a;
      e.mean_b = g.mean_b;
      FillStatistics(e, phi[i], better);
      if (mean_gain != 0.0) e.share_pct = 100.0 * e.mean_diff / mean_gain;
      out_.push_back(std::move(e));
    }
    if (k == 2) {
      Finding e = Base(FindingKind::kInteraction, si, metric);
      e.factor = d.factors[differing[0]].name + " x " + d.factors[differing[1]].name;
      e.a = *d.gain_to;
      e.b = *d.gain_from;
      e.mean_a = g.mean_a;
      e.mean_b = g.mean_b;
      FillStatistics(e, interaction, better);
      out_.push_back(std::move(e));
    }
  }

  const ExperimentPlan& plan_;
  const ExperimentStudy& study_;
  const GroupMetricValues& values_;
  std::size_t samples_;  // the length of every value span: seeds (grid points × seeds pooled)
  std::vector<Finding>& out_;
  std::span<const std::optional<double>> empty_;
};

}  // namespace

std::span<const std::string_view> HeadlineMetrics() {
  return kHeadline;
}

std::string_view FindingKindName(FindingKind kind) {
  switch (kind) {
    case FindingKind::kPair:
      return "pair";
    case FindingKind::kMainEffect:
      return "main_effect";
    case FindingKind::kAttribution:
      return "attribution";
    case FindingKind::kInteraction:
      return "interaction";
    case FindingKind::kGain:
      return "gain";
  }
  return "pair";
}

std::string_view VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kABetter:
      return "a better";
    case Verdict::kBBetter:
      return "b better";
    case Verdict::kNoDifference:
      return "no detectable difference";
  }
  return "no detectable difference";
}

std::vector<Finding> ComputeFindings(const ExperimentPlan& plan, const GroupMetricValues& values,
                                     std::optional<std::size_t> samples) {
  std::vector<Finding> out;
  const std::size_t n = samples.value_or(plan.seeds.size());
  for (const ExperimentStudy& study : plan.studies)
    StudyFindings(plan, study, values, n, out).Compute();
  return out;
}

double FindingStrength(const Finding& f) {
  const double scale = std::max(std::abs(f.mean_a), std::abs(f.mean_b));
  return scale > 0.0 ? std::abs(f.mean_diff) / scale : 0.0;
}

}  // namespace rotorlab
