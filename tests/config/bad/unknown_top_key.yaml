# A misspelt top-level key.
name: bad
horizon_s: 10
horizn_s: 20
