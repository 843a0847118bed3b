#include "rotorlab/io/tuning_writer.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <iterator>

namespace rotorlab::io {
namespace {

// Shortest round-trip form, as in metrics.csv.
std::string RoundTrip(double v) {
  return fmt::format("{}", v);
}

std::string Field(std::optional<double> v) {
  return v ? RoundTrip(*v) : std::string();
}

std::string Short(std::optional<double> v) {
  return v ? fmt::format("{:.4g}", *v) : "–";
}

std::string JoinSeeds(std::span<const std::uint64_t> seeds) {
  return fmt::format("{}", fmt::join(seeds, ", "));
}

}  // namespace

std::string FormatHistoryCsv(std::span<const TuningParam> params, const Objective& objective,
                             const std::vector<TuningEvaluation>& history) {
  // fmt::format_to rather than `"," + text`: GCC 12 warns (-Wrestrict) on the latter.
  std::string out = "evaluation,iteration";
  auto it = std::back_inserter(out);
  for (const TuningParam& p : params) fmt::format_to(it, ",{}", p.key);
  out += ",objective,best_so_far,failed,failure,diverged_runs";
  for (const ObjectiveTerm& t : objective.terms()) fmt::format_to(it, ",{}", t.Label());
  out += '\n';
  for (const TuningEvaluation& e : history) {
    fmt::format_to(it, "{},{}", e.index + 1, e.iteration);
    for (const double v : e.x) fmt::format_to(it, ",{}", v);
    fmt::format_to(it, ",{},{},{},{},{}", e.score.objective, e.best_so_far, e.score.failed ? 1 : 0,
                   e.score.failure, e.score.diverged);
    for (std::size_t t = 0; t < objective.terms().size(); ++t) {
      if (e.score.failed) {
        out += ',';
      } else {
        fmt::format_to(it, ",{}", e.score.terms[t]);
      }
    }
    out += '\n';
  }
  return out;
}

std::string FormatHoldoutCsv(const Objective& objective, const HoldoutComparison& comparison) {
  std::string out = "quantity,before,after,change_pct\n";
  for (const HoldoutRow& row : HoldoutRows(objective, comparison)) {
    out += fmt::format("{},{},{},{}\n", row.quantity, Field(row.before), Field(row.after),
                       Field(ChangePct(row.before, row.after)));
  }
  return out;
}

std::string FormatHoldoutMarkdown(const Objective& objective, const HoldoutComparison& comparison,
                                  const HoldoutReportInfo& info) {
  const CandidateScore& b = comparison.before.score;
  const CandidateScore& a = comparison.after.score;
  std::string out = fmt::format("# Tuning result: {}\n\n", info.controller);
  out += fmt::format(
      "Tuned with `{}` (optimizer seed {}, {} evaluations) on seeds {}; compared below on the "
      "held-out seeds {}, which the tuning never saw.\n\n",
      info.method, info.optimizer_seed, info.evaluations, JoinSeeds(info.tuning_seeds),
      JoinSeeds(comparison.seeds));
  out += fmt::format("Objective `{}` on the held-out seeds: **{} before, {} after",
                     objective.text(), b.failed ? "failed" : Short(b.objective),
                     a.failed ? "failed" : Short(a.objective));
  if (!a.failed && !b.failed) {
    const std::optional<double> change = ChangePct(b.objective, a.objective);
    if (change) out += fmt::format(" ({:+.1f} %)", *change);
  }
  out += "**.";
  std::size_t better = 0, compared = 0;
  for (std::size_t i = 0; i < comparison.seeds.size(); ++i) {
    const auto& bs = comparison.before.seed_objective[i];
    const auto& as = comparison.after.seed_objective[i];
    if (!as) continue;
    ++compared;
    better += (!bs || *as < *bs) ? 1 : 0;
  }
  out += fmt::format(" The tuned gains are better on {} of the {} held-out seeds{}.\n\n", better,
                     comparison.seeds.size(),
                     compared < comparison.seeds.size() ? " (the others failed after tuning)" : "");

  out += "## Tuned values\n\n| override |\n|---|\n";
  for (const std::string& o : info.tuned_overrides) out += fmt::format("| `{}` |\n", o);
  out += "\n## Before and after on the held-out seeds\n\n";
  out += "| quantity | before | after | change |\n|---|---:|---:|---:|\n";
  for (const HoldoutRow& row : HoldoutRows(objective, comparison)) {
    const std::optional<double> change = ChangePct(row.before, row.after);
    out += fmt::format("| {} | {} | {} | {} |\n", row.quantity, Short(row.before), Short(row.after),
                       change ? fmt::format("{:+.1f} %", *change) : "–");
  }
  out += fmt::format(
      "\nA failed candidate scores {:g} × (1 + the fraction of failed runs); `failed` and "
      "`diverged_runs` say whether that happened. Files: history.csv (every evaluation), "
      "holdout.csv (this table), tuned.yaml (the controller), experiment.yaml (this comparison "
      "for `rotorlab run`). Format: docs/tuning.md.\n",
      kFailurePenalty);
  return out;
}

}  // namespace rotorlab::io
