name: bad
horizon_s: 1e999
