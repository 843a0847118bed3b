rotorlab_add_module(disturbance
  SOURCES
    disturbance_params.cc
    disturbance_registry.cc
    paper_random_disturbance.cc
    wind_disturbance.cc
    dryden_turbulence.cc
    step_force_disturbance.cc
    payload_disturbance.cc
    rotor_loss_disturbance.cc
    sensor_fault_disturbances.cc
    parameter_mismatch.cc
  DEPS core dynamics)
