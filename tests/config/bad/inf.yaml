name: bad
airframe:
  mass_kg: .inf
