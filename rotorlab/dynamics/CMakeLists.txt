rotorlab_add_module(dynamics
  SOURCES quadrotor_params.cc mixer.cc plant.cc plant_general.cc battery.cc
  DEPS core)
