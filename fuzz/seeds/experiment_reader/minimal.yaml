name: tiny
seeds: {first: 3, count: 2}
set: [horizon_s=2]
scenarios: [s1-paper, {builtin: s7-step, label: step, set: ["airframe.mass_kg=1.2"]}]
controllers:
  - smc
  - {label: pd-soft, controller: pd, set: [controller.position_p=[1, 1, 2]]}
baseline: smc
