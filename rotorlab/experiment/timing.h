#pragma once
// The execution-time measurement behind the Table 6 column (issue 16; docs/experiment-output.md
// "timing"; docs/model.md §14 M9): a dedicated pass after the runs, one controller at a time on
// one thread, instead of the in-loop timing of every run (which shares the machine with the other
// runs and the simulation around each call).
//
// For a group: one simulation of its scenario (its first seed) records the controller's inputs
// over the first `record_s` seconds; then, `repetitions` times, a freshly constructed controller
// is fed exactly those inputs in order (so it computes exactly what it computed in the loop) and
// every call after the first `warmup_calls` is timed with steady_clock. Reported: the median and
// the p99 over every timed call of every repetition (median ≤ p99 by construction), the mean, the
// range of the repetitions' own medians (how stable the number is), and the timer's own cost per
// reading pair (included in every per-call time).
//
// Several groups are measured together in rounds (MeasureControllerReplays): round r replays
// repetition r of every group in turn, so a change of the machine's load or clock during the pass
// falls on every controller alike instead of on the ones measured while it lasted, and the
// ranking of the medians does not depend on the order the groups are listed in.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rotorlab/sim/scenario.h"

namespace rotorlab {

struct ReplayTimingOptions {
  double record_s = 20.0;  // simulated seconds of inputs recorded (at most the horizon)
  int repetitions = 15;
  int warmup_calls = 100;  // per repetition, not timed
};

struct ReplayTiming {
  std::size_t calls_per_repetition = 0;  // timed calls in each repetition
  int repetitions = 0;
  double median_us = 0.0;
  double p99_us = 0.0;
  double mean_us = 0.0;
  double repetition_median_min_us = 0.0;
  double repetition_median_max_us = 0.0;
  double timer_overhead_us = 0.0;  // median of back-to-back steady_clock pairs
};

// Throws std::invalid_argument for options out of range (record_s <= 0, repetitions < 1,
// warmup_calls < 0). A run that diverges before record_s replays the calls it made.
ReplayTiming MeasureControllerReplay(const ScenarioParams& scenario,
                                     const ReplayTimingOptions& options = {});

// The same for several scenarios, measured in interleaved rounds (above); one result per
// scenario, in order. Memory: every scenario's recorded inputs at once (about 5 MB per scenario
// at the defaults).
std::vector<ReplayTiming> MeasureControllerReplays(
    const std::vector<const ScenarioParams*>& scenarios, const ReplayTimingOptions& options = {});

}  // namespace rotorlab
