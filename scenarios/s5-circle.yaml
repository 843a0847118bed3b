# S5 circle (docs/model.md §15.1): a horizontal circle (r = 2 m at 1 m, 25 s per lap) with the D1
# paper-random disturbance from 25 s. Format: docs/scenario-format.md.
name: s5-circle
description: "Circle with the D1 paper-random disturbance from 25 s (docs/model.md §15.1 S5)"
seed: 1
horizon_s: 100
airframe: paper
trajectory: {type: circle, radius_m: 2, height_m: 1}
disturbances:
  - {type: paper_random, start_s: 25, mean_mps2: [0.5, -0.4, -0.6], sigma_mps2: 0.4}
controller: {name: dlsdf}
# Score tracking from 10 s on: the path starts 2.24 m from the launch point (docs/metrics.md).
metrics: {tracking_start_s: 10}
