name: bad
horizon_s: long
