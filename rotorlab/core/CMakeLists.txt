rotorlab_add_module(core
  SOURCES rng.cc sim_log.cc validation.cc
  PUBLIC_LIBS Eigen3::Eigen fmt::fmt)
