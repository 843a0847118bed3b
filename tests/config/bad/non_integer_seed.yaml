name: bad
seed: 1.5
