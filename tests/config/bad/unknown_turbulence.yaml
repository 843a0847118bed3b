name: bad
disturbances:
  - type: wind
    turbulence: strong
