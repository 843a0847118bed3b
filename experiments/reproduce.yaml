# reproduce: the paper's experiments (spec §15-§16), as `rotorlab experiment reproduce` runs them.
# Format: docs/experiment-format.md. Every study runs on the same ten seeds, and every controller of
# a (scenario, seed) sees the identical disturbance and noise realisation, so the report's paired
# differences against the baseline (C-SMC, the paper's reference) are differences of controllers
# alone. A group that several studies list (S1 x dlsdf, say) runs once.
name: reproduce
description: "The paper's comparison, its robustness runs and the ablations (spec 15-16)"
seeds: {first: 1, count: 10}
baseline: smc

studies:
  # Spec §15.2-§15.3: the fair comparison. The three presets C-SMC, C-FSMC, C-DLSDF with the same
  # sensors, position estimator and motor lag; the narrative to reproduce is "SMC and FSMC deviate
  # after the disturbance at 25 s, DLSDF-SMC with its disturbance observer does not".
  - name: paper-comparison
    title: "S1: the three presets, same sensors, estimator and motor lag (spec 15.2-15.3)"
    scenarios: [s1-paper]
    controllers: [smc, fsmc, dlsdf]

  # Spec §15.2 "paper mode": one reading of the paper's comparison (Q1), with C-SMC and C-FSMC on
  # the true state and without motor lag. Paper mode leaves dlsdf alone, so its group is the one of
  # paper-comparison.
  - name: paper-mode
    title: "S1 in paper mode: SMC and FSMC on true states without motor lag (spec 15.2, Q1)"
    scenarios: [s1-paper]
    controllers:
      - {label: smc-paper, controller: smc, set: [paper_mode=true]}
      - {label: fsmc-paper, controller: fsmc, set: [paper_mode=true]}
      - dlsdf

  # Spec §15.1 S5-S6, §16.2 "the same ordering every time": the ranking must not be an artefact of
  # the helix.
  - name: trajectories
    title: "S5 circle and S6 diamond with the D1 disturbance (spec 15.1)"
    scenarios: [s5-circle, s6-diamond]
    controllers: [smc, fsmc, dlsdf]

  # Spec §15.1 S7, §16.2: settling time and overshoot of a step, noise-free (the scenario turns the
  # sensor noise off).
  - name: transient
    title: "S7 step: settling time and overshoot, noise-free (spec 15.1, 16.2)"
    scenarios: [s7-step]
    controllers: [smc, fsmc, dlsdf]

  # Spec §15.1, §16.2 "Other runs": the strong D1 bias, wind with a gust, a payload, a rotor loss.
  - name: robustness
    title: "S1-strong, S2 wind, S3 payload, S4 rotor loss (spec 15.1, 16.2)"
    scenarios: [s1-strong, s2-wind, s3-payload, s4-rotor-loss]
    controllers: [smc, fsmc, dlsdf]

  # Spec §15.2 "Ablations: any reaching term x DO on/off x PE/truth x adaptation": which part of
  # C-DLSDF does the work. dlsdf-no-do and fsmc-do/smc-do separate the reaching law from the LESO;
  # dlsdf-truth removes the position estimator; dlsdf-adapt turns on the §11.3 adaptation;
  # dlsdf-accel-do swaps the LESO for the acceleration-based observer (spec §10, Variant B).
  - name: ablations
    title: "S1 ablations: observer, reaching law, state source, adaptation (spec 15.2)"
    scenarios: [s1-paper]
    controllers:
      - dlsdf
      - {label: dlsdf-no-do, controller: dlsdf, set: [estimation.observer.kind=none]}
      - {label: fsmc-do, controller: fsmc, set: [estimation.observer.kind=eso]}
      - {label: smc-do, controller: smc, set: [estimation.observer.kind=eso]}
      - {label: dlsdf-truth, controller: dlsdf, set: [estimation.state_source=truth]}
      - {label: dlsdf-adapt, controller: dlsdf, set: [controller.adaptation.enabled=true]}
      - {label: dlsdf-accel-do, controller: dlsdf, set: [estimation.observer.kind=acceleration]}

  # Not in the paper: the standard controllers a reader would compare against, each with and
  # without the same LESO, so that "the observer helps any controller" and "DLSDF beats PID with an
  # observer" can be told apart. dlsdf is the reference row.
  - name: baselines
    title: "S1: PD, PID, LQR, SE(3), super-twisting, with and without the LESO (baselines)"
    scenarios: [s1-paper]
    controllers:
      - pd
      - pid
      - lqr
      - se3
      - stsmc
      - {label: pid-do, controller: pid, set: [estimation.observer.kind=eso]}
      - {label: lqr-do, controller: lqr, set: [estimation.observer.kind=eso]}
      - {label: se3-do, controller: se3, set: [estimation.observer.kind=eso]}
      - {label: stsmc-do, controller: stsmc, set: [estimation.observer.kind=eso]}
      - dlsdf

  # Issue 19: a plant that makes its own disturbances. The fair comparison again, with the rotor
  # and frame aerodynamics on (frame drag, rotor drag and induced inflow, translational lift; the
  # paper airframe's coefficients are the Hummingbird's scaled to it, docs/conventions.md): does
  # the paper's ordering survive drag that grows with the helix's own speed? The disturbance and
  # sensor noise are S1's (the same seeds, the same streams), so the groups pair with
  # paper-comparison's.
  - name: aerodynamics
    title: "S1 with the plant's aerodynamics on: frame drag, rotor drag, translational lift (issue 19)"
    scenarios:
      - {builtin: s1-paper, label: s1-aero, set: [name=s1-aero, aero.enabled=true]}
    controllers: [smc, fsmc, dlsdf]
