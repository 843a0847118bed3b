# S4 rotor loss (docs/model.md §15.1, D4 of §13): rotor 1 (+x_B) keeps 80 % of its thrust and drag from
# 50 s on. Format: docs/scenario-format.md.
name: s4-rotor-loss
description: "Helix, rotor 1 effectiveness 0.8 from 50 s (docs/model.md §15.1 S4)"
seed: 1
horizon_s: 100
airframe: paper
trajectory: {type: helix, radius_m: 2, z0_m: 1, climb_rate_mps: 0.1}
disturbances:
  - type: rotor_loss
    rotor: 1
    effectiveness: 0.8
    start_s: 50
controller: {name: dlsdf}
# Score tracking from 10 s on: the path starts 2.24 m from the launch point (docs/metrics.md).
metrics: {tracking_start_s: 10}
