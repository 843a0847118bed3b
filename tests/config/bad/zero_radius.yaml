name: bad
trajectory:
  type: circle
  height_m: 1
  radius_m: 0
