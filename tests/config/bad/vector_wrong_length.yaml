name: bad
trajectory: {type: helix,
  center_m: [0, 0]}
