name: bad
trajectory:
  type: spiral
