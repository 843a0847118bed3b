name: bad
airframe:
  mass_kg: "2.5"
