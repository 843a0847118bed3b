name: bad
disturbances:
  - type: wind
    mean_mps2: [1, 0, 0]
