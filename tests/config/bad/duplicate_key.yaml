name: bad
horizon_s: 10
horizon_s: 20
