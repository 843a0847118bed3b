# Position estimator (spec §9) and disturbance observers (spec §10). Depends on core only.
rotorlab_add_module(estimation
  SOURCES
    estimation_params.cc
    position_estimator.cc
    linear_eso.cc
    acceleration_observer.cc
    disturbance_observer_bank.cc
  DEPS core)
