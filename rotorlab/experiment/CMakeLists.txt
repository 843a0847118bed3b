# Experiments (spec §14, §15): how a scenario's run is scored. Depends on sim and metrics.
rotorlab_add_module(experiment
  SOURCES run_scoring.cc
  DEPS core trajectory disturbance sim metrics)
