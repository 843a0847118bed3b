name: tuned
seeds: [1, 2]
studies:
  - name: t
    scenarios: [s7-step]
    controllers: [smc, {label: smc-tuned, controller: smc}]
    tuning:
      objective: "mean(rmse_pos_tracking_m)/0.05 + mean(chattering_tracking_pct)"
      method: pio
      budget: 40
      optimizer_seed: 1
      seeds: [101, 102]
      params:
        smc-tuned: &p [controller.x.lambda=0.2:3, controller.x.k=0.1:3]
