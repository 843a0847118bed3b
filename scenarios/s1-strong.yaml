# S1-strong (docs/model.md §15.1): S1 with D1-strong, mu = (1.5, -1.5, -2.0) m/s^2 and sigma = 1.0 m/s^2
# from 25 s (the defaults of type paper_random_strong). Without a disturbance observer no controller
# rejects this bias (docs/model.md §16.2). Format: docs/scenario-format.md.
name: s1-strong
description: "Helix with the D1-strong disturbance from 25 s (docs/model.md §15.1 S1-strong)"
seed: 1
horizon_s: 100
airframe: paper
trajectory: {type: helix, radius_m: 2, z0_m: 1, climb_rate_mps: 0.1}
disturbances:
  - type: paper_random_strong
    start_s: 25
    mean_mps2: [1.5, -1.5, -2.0]
    sigma_mps2: 1.0
controller: {name: dlsdf}
# Score tracking from 10 s on: the path starts 2.24 m from the launch point (docs/metrics.md).
metrics: {tracking_start_s: 10}
