# Edge module: YAML scenario files <-> ScenarioParams. Debian's yaml-cpp 0.7 exports the target
# `yaml-cpp` (no namespace).
rotorlab_add_module(config
  SOURCES config_error.cc kinds.cc scenario_reader.cc scenario_writer.cc
  DEPS core dynamics trajectory disturbance control sim
  PUBLIC_LIBS yaml-cpp)
