rotorlab_add_module(trajectory
  SOURCES trajectory_params.cc trajectory_factory.cc
  DEPS core dynamics)
