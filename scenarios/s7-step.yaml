# S7 step (docs/model.md §15.1): hold (1, 0, 1) m from the origin, no disturbance, 30 s. The transient
# metrics (settling time, overshoot) are measured on this run, noise-free as docs/model.md §14 says (the
# estimator still runs, on exact readings). Format: docs/scenario-format.md.
name: s7-step
description: "Step to hover at (1, 0, 1) m, no disturbance (docs/model.md §15.1 S7)"
seed: 1
horizon_s: 30
airframe: paper
initial: {start_on_path: false, position_m: [0, 0, 0]}
trajectory: {type: hover, position_m: [1, 0, 1], yaw_rad: 0}
disturbances: []
controller: {name: dlsdf}
sensors: {noise_free: true}   # docs/model.md §15.1: the transient metrics are noise-free
