name: bad
trajectory:
  type: helix
  radius_m: .nan
