# S9 Crazyflie circle: the S5 circle (1 m radius here, at 1 m, 25 s per lap) flown by a Bitcraze
# Crazyflie 2.x (30 g, x layout, 72-ms motors; the `crazyflie` preset) with its rotor drag on
# (aero), and from 25 s the D1 paper-random disturbance (accelerations, so forces scale with the
# mass). Every controller flies it with its default gains except lqr, whose attitude weights are
# the paper airframe's: they set the attitude bandwidth through b = l/J (3.8 for the paper, 3080
# here), lambda = (b^2 q / 4)^(1/4), and 283 rad/s does not survive the 72-ms motors. The paper's
# lambda = 10 and 4 rad/s here: `--set controller.attitude_q=[0.0042,0.0042,4.8e-7]`.
# Format: docs/scenario-format.md.
name: s9-crazyflie-circle
description: "Crazyflie (aero on) on a 1-m circle with the D1 paper-random disturbance from 25 s"
seed: 1
horizon_s: 100
airframe: crazyflie
aero: {enabled: true}
trajectory: {type: circle, radius_m: 1, height_m: 1}
disturbances:
  - {type: paper_random, start_s: 25, mean_mps2: [0.5, -0.4, -0.6], sigma_mps2: 0.4}
controller: {name: dlsdf}
