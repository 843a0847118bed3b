// Flies a hover step through rotorlab's step API with this program's own control law: the
// command comes from here, not from a registered controller. Prints the final position error.
#include <rotorlab/rotorlab.h>

#include <cstdio>

#include "custom_pd.h"

int main() {
  rotorlab::ScenarioParams scenario;
  scenario.name = "step-hover";
  scenario.horizon_s = 10.0;
  // From rest at the origin to a hover 1 m up and 1 m forward, with sensor noise and the
  // estimator in the loop (the defaults), and no disturbance.
  scenario.trajectory = rotorlab::HoverParams{rotorlab::Vec3(1.0, 0.0, 1.0), 0.0, 0.0, 1.0};
  if (const rotorlab::ValidationIssues issues = scenario.Validate(); !issues.empty()) {
    std::fprintf(stderr, "step_hover: %s\n", rotorlab::FormatIssue(issues.front()).c_str());
    return 2;
  }

  rotorlab::Simulation sim(scenario);
  const custom::CustomPdParams gains;
  rotorlab::Observation obs = sim.Reset(/*seed=*/1);
  while (!sim.done()) {
    obs = sim.Step(custom::CustomPdLaw(gains, scenario.airframe, obs.control));
  }
  const double error = (obs.truth.p_W - obs.control.ref.p_W).norm();
  std::printf("step_hover: rotorlab %s, %s at t = %.3f s, final position error %.4f m\n",
              rotorlab::VersionString().c_str(), rotorlab::SimExitName(sim.status().exit),
              sim.status().end_time_s, error);
  return sim.status().exit == rotorlab::SimExit::kCompleted && error < 0.05 ? 0 : 1;
}
