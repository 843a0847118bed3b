#pragma once
// Statistics across seeds (issue "paired experiments"): plain sample statistics of one metric for
// one scenario x controller, and paired differences against a baseline controller on the same
// seeds. Pure functions; no I/O.
//
// Conventions (docs/experiment-format.md repeats them):
//   mean, sd        sample mean and sample standard deviation (n − 1); sd = 0 for n = 1
//   ci95            mean ± t_{0.975, n−1} sd/√n (Student t); undefined (nullopt) for n < 2
//   median          middle value, mean of the two middle values for even n
//   worst           the largest value when lower is better, the smallest when higher is better
//   cvar90          conditional value at risk at 0.9: the mean of the worst ceil(0.1 n) values
//                   (n = 1..10 → the single worst value)
//   paired diff     d_i = candidate_i − baseline_i over the seeds where both are defined; mean,
//                   sd and its 95 % t interval as above
//   win rate        fraction of those seeds where the candidate is strictly better
//                   (ties count half)

#include <cstddef>
#include <optional>
#include <span>

namespace rotorlab {

enum class Better { kLower, kHigher };

struct SampleStats {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;
  std::optional<double> ci95_low;
  std::optional<double> ci95_high;
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  double worst = 0.0;
  double cvar90 = 0.0;
};

// nullopt for an empty sample. Values must be finite.
std::optional<SampleStats> Summarize(std::span<const double> values,
                                     Better better = Better::kLower);

struct PairedComparison {
  std::size_t n = 0;  // pairs used
  double mean_diff = 0.0;
  double sd_diff = 0.0;
  std::optional<double> ci95_low;
  std::optional<double> ci95_high;
  double win_rate = 0.0;
};

// candidate[i] and baseline[i] belong to the same seed; nullopt entries are skipped pairwise.
// nullopt when no pair is complete. Throws std::invalid_argument when the sizes differ.
std::optional<PairedComparison> ComparePaired(std::span<const std::optional<double>> candidate,
                                              std::span<const std::optional<double>> baseline,
                                              Better better = Better::kLower);

// t_{p, dof}: the p-quantile of Student's t with `dof` degrees of freedom (dof ≥ 1).
double StudentTQuantile(double p, double dof);

}  // namespace rotorlab
