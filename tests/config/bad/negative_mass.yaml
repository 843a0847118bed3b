name: bad
seed: 2
airframe:
  preset: paper
  mass_kg: -1
