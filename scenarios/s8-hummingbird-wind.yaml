# S8 Hummingbird in wind: the S2 helix flown by RotorPy's AscTec Hummingbird (0.5 kg, x layout,
# the `hummingbird` preset) with the plant's aerodynamics on: from 25 s a 3 m/s mean wind along x,
# a 1-cosine gust of 4 m/s along y at 40 s for 3 s, and light Dryden turbulence, all acting through
# frame drag, rotor drag and translational lift (the wind's own linear drag is off).
# Every controller flies it with its default gains (seed 1: dlsdf's steady-state error 0.06 m,
# stsmc's 0.03 m; the ones without disturbance estimation, smc, fsmc, lqr, pd, se3, stay 0.5-1.05 m
# downwind, as the paper's narrative has it), except pid, whose default thrust floor (12 % of the
# rotors' total) is above this airframe's hover thrust (thrust-to-weight 10): run it with
# `--set controller.min_thrust_frac=0.02`. Format: docs/scenario-format.md.
name: s8-hummingbird-wind
description: "Hummingbird (aero on) on the helix in a 3 m/s wind with a gust and Dryden turbulence from 25 s"
seed: 1
horizon_s: 100
airframe: hummingbird
aero: {enabled: true}
trajectory: {type: helix, radius_m: 2, z0_m: 1, climb_rate_mps: 0.1}
disturbances:
  - type: wind
    start_s: 25
    mean_wind_mps: [3, 0, 0]
    drag_coeff_Nspm: [0, 0, 0]
    gust_amplitude_mps: 4
    gust_direction: [0, 1, 0]
    gust_start_s: 40
    gust_duration_s: 3
    turbulence: dryden
    turbulence_w20_mps: 3.9
controller: {name: dlsdf}
