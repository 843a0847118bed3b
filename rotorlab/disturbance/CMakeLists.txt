rotorlab_add_module(disturbance
  SOURCES disturbance_params.cc disturbance_factory.cc
  DEPS core dynamics)
