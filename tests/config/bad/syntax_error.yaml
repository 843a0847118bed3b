name: bad
horizon_s: 10
  seed: 3
