name: bad
disturbances:
  - type: rotor_loss
    rotor: 5
    effectiveness: 0.8
