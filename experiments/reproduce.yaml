# reproduce: the paper's experiments (docs/model.md §15-§16), as `rotorlab experiment reproduce` runs them.
# Format: docs/experiment-format.md. Every study runs on the same ten seeds, and every controller of
# a (scenario, seed) sees the identical disturbance and noise realisation, so the report's paired
# differences against the baseline (C-SMC, the paper's reference) are differences of controllers
# alone. A group that several studies list (S1 x dlsdf, say) runs once.
name: reproduce
description: "The paper's comparison, its robustness runs and the ablations (docs/model.md §15–§16)"
seeds: {first: 1, count: 10}
baseline: smc

studies:
  # docs/model.md §15.2-§15.3: the paper's comparison as the paper sets it up. The three presets
  # C-SMC, C-FSMC, C-DLSDF: the same sensors, position estimator and motor lag, but only C-DLSDF
  # has the disturbance observer (the presets' `estimation.observer.kind: preset`). The narrative
  # to reproduce is "SMC and FSMC deviate after the disturbance at 25 s, DLSDF-SMC with its
  # observer does not"; the comparability table under the title shows the observer differs.
  - name: paper-comparison
    title: "S1: the paper's three presets (C-SMC and C-FSMC without a disturbance observer, C-DLSDF with the LESO; the same sensors, estimator and motor lag)"
    scenarios: [s1-paper]
    controllers: [smc, fsmc, dlsdf]

  # The comparison on equal terms: the three reaching laws with the same LESO, estimator and motor
  # model, so that what differs is the reaching law alone.
  - name: fair-comparison
    title: "S1: SMC, FSMC and DLSDF-SMC with the same LESO, position estimator and motor model"
    scenarios: [s1-paper]
    controllers:
      - {label: smc-do, controller: smc, set: [estimation.observer.kind=eso]}
      - {label: fsmc-do, controller: fsmc, set: [estimation.observer.kind=eso]}
      - dlsdf

  # The comparison with every controller tuned on equal terms: SMC, FSMC, DLSDF-SMC,
  # super-twisting and PID, each with the same LESO, estimator and motor model, each tuned by the
  # search of `rotorlab tune` (pigeon-inspired optimisation) with the same objective, budget and
  # optimizer seed on the training seeds 101-103 (never seeds of this experiment), six position-
  # loop gains each; then compared on this experiment's seeds, which the search never saw. The
  # tuned gains are written to DIR/tuned/. Budget: 40 evaluations x 3 seeds x 5 controllers = 600
  # S1 runs, about a third of `make run` on two cores.
  - name: tuned-comparison
    title: "S1: SMC, FSMC, DLSDF-SMC, super-twisting and PID, each with the LESO and each tuned with the same budget and objective, on held-out seeds"
    scenarios: [s1-paper]
    controllers:
      - {label: smc-tuned, controller: smc, set: [estimation.observer.kind=eso]}
      - {label: fsmc-tuned, controller: fsmc, set: [estimation.observer.kind=eso]}
      - {label: dlsdf-tuned, controller: dlsdf, set: [estimation.observer.kind=eso]}
      - {label: stsmc-tuned, controller: stsmc, set: [estimation.observer.kind=eso]}
      - {label: pid-tuned, controller: pid, set: [estimation.observer.kind=eso]}
    tuning:
      objective: "mean(rmse_pos_tracking_m)/0.05 + mean(chattering_tracking_pct)"
      method: pio
      budget: 40
      optimizer_seed: 1
      seeds: [101, 102, 103]
      params:
        smc-tuned: &sliding [controller.x.lambda=0.2:3, controller.y.lambda=0.2:3, controller.z.lambda=0.2:3,
                             controller.x.k=0.1:3, controller.y.k=0.1:3, controller.z.k=0.1:3]
        fsmc-tuned: *sliding
        dlsdf-tuned: *sliding
        stsmc-tuned: [controller.position_lambda.0=0.2:3, controller.position_lambda.1=0.2:3,
                      controller.position_lambda.2=0.2:3, controller.position_lipschitz.0=0.1:5,
                      controller.position_lipschitz.1=0.1:5, controller.position_lipschitz.2=0.1:5]
        pid-tuned: [controller.position_p.0=0.3:3, controller.position_p.1=0.3:3,
                    controller.position_p.2=0.3:3, controller.velocity_p.0=0.5:8,
                    controller.velocity_p.1=0.5:8, controller.velocity_p.2=0.5:8]

  # docs/model.md §15.2 "paper mode": one reading of the paper's comparison (Q1), with C-SMC and C-FSMC on
  # the true state and without motor lag. Paper mode leaves dlsdf alone, so its group is the one of
  # paper-comparison.
  - name: paper-mode
    title: "S1 in paper mode: SMC and FSMC on true states without motor lag (docs/model.md §15.2, Q1)"
    scenarios: [s1-paper]
    controllers:
      - smc
      - {label: smc-paper, controller: smc, set: [paper_mode=true]}
      - fsmc
      - {label: fsmc-paper, controller: fsmc, set: [paper_mode=true]}
      - dlsdf

  # docs/model.md §15.1 S5-S6, §16.2 "the same ordering every time": the ranking must not be an artefact of
  # the helix.
  - name: trajectories
    title: "S5 circle and S6 diamond with the D1 disturbance (docs/model.md §15.1)"
    scenarios: [s5-circle, s6-diamond]
    controllers: [smc, fsmc, dlsdf]

  # docs/model.md §15.1 S7, §16.2: settling time and overshoot of a step, noise-free (the scenario turns the
  # sensor noise off).
  - name: transient
    title: "S7 step: settling time and overshoot, noise-free (docs/model.md §15.1, 16.2)"
    scenarios: [s7-step]
    controllers: [smc, fsmc, dlsdf]

  # docs/model.md §15.1, §16.2 "Other runs": the strong D1 bias, wind with a gust, a payload, a rotor loss.
  - name: robustness
    title: "S1-strong, S2 wind, S3 payload, S4 rotor loss (docs/model.md §15.1, 16.2)"
    scenarios: [s1-strong, s2-wind, s3-payload, s4-rotor-loss]
    controllers: [smc, fsmc, dlsdf]

  # docs/model.md §15.2 "Ablations": where DLSDF-SMC's gain comes from, as a full factorial design
  # reaching law {sign, 7x7, single-dimension} x observer {none, LESO} on S1 (all six cells). The
  # findings give each factor's main effect and split the gain from C-SMC to C-DLSDF into the
  # share of the reaching law and the share of the observer (docs/experiment-format.md).
  - name: ablations
    title: "S1 ablations: reaching law x disturbance observer, a 3 x 2 factorial design"
    scenarios: [s1-paper]
    controllers:
      - smc
      - fsmc
      - {label: dlsdf-no-do, controller: dlsdf, set: [estimation.observer.kind=none]}
      - smc-do
      - fsmc-do
      - dlsdf
    design:
      factors:
        - {name: reaching_law, levels: [sign, 7x7, single-dimension]}
        - {name: observer, levels: [none, LESO]}
      cells:
        smc: [sign, none]
        fsmc: [7x7, none]
        dlsdf-no-do: [single-dimension, none]
        smc-do: [sign, LESO]
        fsmc-do: [7x7, LESO]
        dlsdf: [single-dimension, LESO]
      gain: {from: smc, to: dlsdf}

  # The other parts of C-DLSDF, one at a time: dlsdf-truth removes the position estimator,
  # dlsdf-adapt turns on the §11.3 adaptation, dlsdf-accel-do swaps the LESO for the
  # acceleration-based observer (docs/model.md §10.2, variant B).
  - name: dlsdf-variants
    title: "S1: DLSDF-SMC with the true state, with the gain adaptation, with the acceleration-based observer"
    scenarios: [s1-paper]
    controllers:
      - dlsdf
      - {label: dlsdf-truth, controller: dlsdf, set: [estimation.state_source=truth]}
      - {label: dlsdf-adapt, controller: dlsdf, set: [controller.adaptation.enabled=true]}
      - {label: dlsdf-accel-do, controller: dlsdf, set: [estimation.observer.kind=acceleration]}

  # The accelerometer model (docs/model.md §3): the paper's point sample at 100 Hz against the
  # integrating accelerometer the other studies use (the mean specific force over each period). A
  # point sample aliases a sign-law SMC's loop-synchronous chattering into a bias of the estimate.
  - name: sensing
    title: "S1: the accelerometer point-sampled (the paper) or averaging over its period (the default), for SMC and DLSDF-SMC"
    scenarios: [s1-paper]
    controllers:
      - smc
      - {label: smc-accel-point, controller: smc, set: [sensors.accel_averaging=false]}
      - dlsdf
      - {label: dlsdf-accel-point, controller: dlsdf, set: [sensors.accel_averaging=false]}
    design:
      factors:
        - {name: controller, levels: [smc, dlsdf]}
        - {name: accelerometer, levels: [averaging, point]}
      cells:
        smc: [smc, averaging]
        smc-accel-point: [smc, point]
        dlsdf: [dlsdf, averaging]
        dlsdf-accel-point: [dlsdf, point]

  # The airframe (docs/model.md §2.1): Table 3's rotor coefficients give a hover speed of
  # 17.5 rad/s (167 rpm), about 30 times too slow for a 2.75-kg vehicle; the `realistic` preset
  # keeps the body and gives the rotors K_t = 2.7e-5, K_d = 4.3e-7 (500 rad/s) and a rotor inertia.
  - name: airframe
    title: "S1: the three presets on the paper's airframe and on the physically realistic one"
    scenarios: [s1-paper]
    controllers:
      - smc
      - fsmc
      - dlsdf
      - {label: smc-realistic, controller: smc, set: [airframe=realistic]}
      - {label: fsmc-realistic, controller: fsmc, set: [airframe=realistic]}
      - {label: dlsdf-realistic, controller: dlsdf, set: [airframe=realistic]}
    design:
      factors:
        - {name: controller, levels: [smc, fsmc, dlsdf]}
        - {name: airframe, levels: [paper, realistic]}
      cells:
        smc: [smc, paper]
        fsmc: [fsmc, paper]
        dlsdf: [dlsdf, paper]
        smc-realistic: [smc, realistic]
        fsmc-realistic: [fsmc, realistic]
        dlsdf-realistic: [dlsdf, realistic]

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

  # Issue 19: a plant that makes its own disturbances. The paper's presets again (those of
  # paper-comparison: only dlsdf has the observer), with the rotor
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
