# S6 diamond (docs/model.md §15.1, §4.3): vertices (+-2, 0, 1), (0, +-2, 1), 5 s per edge with septic
# smooth-steps, and the D1 paper-random disturbance from 25 s. Format: docs/scenario-format.md.
name: s6-diamond
description: "Diamond with the D1 paper-random disturbance from 25 s (docs/model.md §15.1 S6)"
seed: 1
horizon_s: 100
airframe: paper
trajectory: {type: diamond, half_diagonal_m: 2, height_m: 1, edge_time_s: 5}
disturbances:
  - {type: paper_random, start_s: 25, mean_mps2: [0.5, -0.4, -0.6], sigma_mps2: 0.4}
controller: {name: dlsdf}
# Score tracking from 10 s on: the path starts 2.24 m from the launch point (docs/metrics.md).
metrics: {tracking_start_s: 10}
