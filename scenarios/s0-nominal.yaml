# S0 nominal (docs/model.md §15.1): the default helix with no disturbance.
# Sensor noise on (the defaults of docs/model.md §3), the controller's preset state source and observer.
# Format: docs/scenario-format.md.
name: s0-nominal
description: "Helix, no disturbance (docs/model.md §15.1 S0)"
seed: 1
horizon_s: 100
airframe: paper              # Table 3 of the paper (docs/model.md §2.1)
plant: {model: full, motor_lag: true}
rates: {physics_hz: 1000, inner_hz: 500, outer_hz: 100, gps_hz: 10, log_hz: 1000}
initial: {start_on_path: false, position_m: [0, 0, 0]}   # e(0) = (2, 0, 1) m (docs/model.md §4)
trajectory:
  type: helix                # r = 2 m, 25 s per turn (omega = 2 pi / 25, the default), climb 0.1 m/s
  radius_m: 2
  z0_m: 1
  climb_rate_mps: 0.1
disturbances: []
controller: {name: dlsdf}
# Score tracking from 10 s on: the path starts 2.24 m from the launch point (docs/metrics.md).
metrics: {tracking_start_s: 10}
