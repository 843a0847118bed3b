name: bad
initial:
  start_on_path: false
  position_m: 3
