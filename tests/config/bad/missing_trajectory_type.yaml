name: bad
trajectory:
  radius_m: 2
