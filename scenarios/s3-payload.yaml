# S3 payload (docs/model.md §15.1, D3 of §13): 0.2 kg is added to the vehicle at 40 s and kept to the end.
# The controller keeps the nominal mass, so it sees d_z = -g dm/m = -0.7135 m/s^2 in hover.
# Format: docs/scenario-format.md.
name: s3-payload
description: "Helix, 0.2 kg payload picked up at 40 s (docs/model.md §15.1 S3)"
seed: 1
horizon_s: 100
airframe: paper
trajectory: {type: helix, radius_m: 2, z0_m: 1, climb_rate_mps: 0.1}
disturbances:
  - type: payload
    added_mass_kg: 0.2
    start_s: 40
    release_s: null          # never released
controller: {name: dlsdf}
# Score tracking from 10 s on: the path starts 2.24 m from the launch point (docs/metrics.md).
metrics: {tracking_start_s: 10}
