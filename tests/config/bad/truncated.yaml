name: bad
trajectory: {type: helix, radius_m: 2
