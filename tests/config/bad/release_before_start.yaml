name: bad
disturbances:
  - type: payload
    start_s: 40
    release_s: 10
