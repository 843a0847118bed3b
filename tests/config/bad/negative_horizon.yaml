name: bad
horizon_s: -5
