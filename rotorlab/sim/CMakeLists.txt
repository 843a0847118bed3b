rotorlab_add_module(sim
  SOURCES gain_check.cc scenario.cc simulator.cc
  DEPS core dynamics trajectory disturbance sensors estimation control)
