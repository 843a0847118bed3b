name: bad
airframe:
  preset: paper
  mass: 3.0
