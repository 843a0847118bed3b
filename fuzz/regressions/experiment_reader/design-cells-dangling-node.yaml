name: design
studies:
  - name: d
    scenarios: [s7-step]
    controllers:
      - {label: a, controller: smc}
      - {label: b, controller: smc, set: [controller.x.k=2]}
    design:
      factors: [{name: gain, levels: [low, high]}]
      cells: {a: [low], b: [high]}
      gain: {from: a, to: b}
