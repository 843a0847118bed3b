# S2 wind (docs/model.md §15.1, D2 of §13): drag force F_w = C_w (v_w - v), C_w = diag(0.25, 0.25, 0.35)
# N s/m, with a mean wind of (3, 0, 0) m/s from 25 s and a 1-cosine gust along y of amplitude
# 4 m/s starting at 40 s and lasting 3 s. No turbulence. Format: docs/scenario-format.md.
name: s2-wind
description: "Helix in a 3 m/s wind from 25 s with a 4 m/s gust in y at 40 s (docs/model.md §15.1 S2)"
seed: 1
horizon_s: 100
airframe: paper
trajectory: {type: helix, radius_m: 2, z0_m: 1, climb_rate_mps: 0.1}
disturbances:
  - type: wind
    start_s: 25
    mean_wind_mps: [3, 0, 0]
    drag_coeff_Nspm: [0.25, 0.25, 0.35]
    gust_amplitude_mps: 4
    gust_direction: [0, 1, 0]
    gust_start_s: 40
    gust_duration_s: 3
    turbulence: none
controller: {name: dlsdf}
# Score tracking from 10 s on: the path starts 2.24 m from the launch point (docs/metrics.md).
metrics: {tracking_start_s: 10}
