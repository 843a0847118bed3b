name: bad
disturbances:
  type: wind
