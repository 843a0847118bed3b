#pragma once
// Scoring one run (spec §14): the metric context a scenario implies, and the named metrics of its
// log. One definition, used by `rotorlab simulate` (summary.json "metrics") and the experiments.
//
// The context follows the scenario:
//   reference kind   hover/step trajectory -> step variants (M5, M6 on x, y, z); else tracking
//   L_ref (SSE%)     helix and circle radius r, diamond half-diagonal R, lemniscate amplitude a,
//                    hover: the step size |p_d - p(0)| (undefined when the run starts on the point)
//   t_d              the earliest start_s of the disturbances and faults (parameter mismatch acts
//                    from t = 0 and has none); settling and overshoot are measured before it
//   DO delay channel payload -> z, rotor loss -> pitch (the step channels of spec §13's closed
//                    forms); otherwise undefined
//   airframe (M3)    the true airframe (the energy the real rotors spend)
//   settling         measurable only when the sensors are noise-free (spec §14 M5; S7 is the
//                    noise-free transient scenario)
//   tracking phase   metrics.tracking_start_s (the *_tracking metrics; the whole run when unset)

#include <optional>
#include <vector>

#include "rotorlab/core/sim_log.h"
#include "rotorlab/metrics/run_metrics.h"
#include "rotorlab/sim/scenario.h"

namespace rotorlab {

RunMetricContext MakeRunMetricContext(const ScenarioParams& scenario);

// The earliest disturbance or fault onset of the scenario, if any.
std::optional<double> DisturbanceOnset(const ScenarioParams& scenario);

// Every metric of MetricTable() for the run's log (nullopt where undefined).
std::vector<NamedMetric> ScoreRun(const ScenarioParams& scenario, const SimLog& log,
                                  const MetricOptions& options = {});

}  // namespace rotorlab
