# S1 paper (docs/model.md §15.1): the paper's experiment. Helix, and from t = 25 s the D1 "paper random"
# disturbance: a_d = mu + n(t), n Gaussian (sigma 0.4 m/s^2) held 0.1 s and low-passed (tau 0.3 s),
# applied as a force m a_d on x, y and z (docs/model.md §13). Format: docs/scenario-format.md.
name: s1-paper
description: "Helix with the D1 paper-random disturbance from 25 s (docs/model.md §15.1 S1)"
seed: 1
horizon_s: 100
airframe: paper
trajectory: {type: helix, radius_m: 2, z0_m: 1, climb_rate_mps: 0.1}
disturbances:
  - type: paper_random
    start_s: 25
    mean_mps2: [0.5, -0.4, -0.6]
    sigma_mps2: 0.4
    hold_s: 0.1
    filter_tau_s: 0.3
controller: {name: dlsdf}
# Score tracking from 10 s on: the path starts 2.24 m from the launch point (docs/metrics.md).
metrics: {tracking_start_s: 10}
