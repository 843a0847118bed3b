# xcheck-hummingbird-wind: the setup of the RotorPy reference flight
# (../shared/reference/rotorpy/README.md), for `rotorlab replay` with its commands
# (docs/replay.md): RotorPy's AscTec Hummingbird (the `hummingbird` preset, x layout, rotors
# numbered as RotorPy's so that Omega1..4 are the same rotors) with its aerodynamics on (frame drag,
# rotor drag and induced inflow, translational lift; no flapping), ground effect off, a constant
# wind of (3, -1, 0.5) m/s from t = 0 as the only disturbance (its own linear drag off, so the wind
# acts through the aerodynamics alone; `--set disturbances.0.mean_wind_mps=[...]` changes it), no
# gust, no turbulence, at rest and level at (0, 0, 10) m with every rotor at hover speed, 4 s at
# the 1-kHz physics step the commands are held over. The controller is used only by `simulate`
# (a hover at the start point in the same wind); `replay` ignores it.
name: xcheck-hummingbird-wind
description: "RotorPy cross-check: Hummingbird, aero on, constant wind (3, -1, 0.5) m/s, 4 s open loop"
seed: 1
horizon_s: 4
airframe: hummingbird
aero: {enabled: true}
ground_effect: {enabled: false}
plant: {model: full, motor_lag: true}
rates: {physics_hz: 1000, inner_hz: 500, outer_hz: 100, gps_hz: 10, log_hz: 1000}
initial: {start_on_path: false, position_m: [0, 0, 10], velocity_mps: [0, 0, 0], euler_rad: [0, 0, 0]}
trajectory: {type: hover, position_m: [0, 0, 10]}
disturbances:
  - type: wind
    start_s: 0
    mean_wind_mps: [3.0, -1.0, 0.5]
    drag_coeff_Nspm: [0, 0, 0]
    gust_amplitude_mps: 0
    turbulence: none
controller: {name: dlsdf}
