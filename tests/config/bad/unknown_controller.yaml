name: bad
controller:
  name: smcx
