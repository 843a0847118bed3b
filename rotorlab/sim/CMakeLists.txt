rotorlab_add_module(sim
  SOURCES scenario.cc simulator.cc
  DEPS core dynamics trajectory disturbance sensors estimation control)
