name: bad
airframe:
  inertia_kgm2: [0.01, 0.01, 0.5]
