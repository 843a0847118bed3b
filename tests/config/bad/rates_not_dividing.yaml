name: bad
rates:
  physics_hz: 1000
  inner_hz: 300
  outer_hz: 100
