name: studies
seeds: [1, 2]
studies:
  - name: a
    title: "A study"
    scenarios: [s0-nominal]
    controllers: [smc, fsmc]
  - name: b
    scenarios: [{file: missing.yaml}]
    controllers: [{file: tuned.yaml}]
