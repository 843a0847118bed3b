name: bad
disturbances:
  - type: paper_random
  - type: hurricane
    start_s: 3
