rotorlab_add_module(dynamics
  SOURCES quadrotor_params.cc mixer.cc plant.cc
  DEPS core)
