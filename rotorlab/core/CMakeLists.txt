# The version header (installed as rotorlab/version.h) is generated into the build tree.
configure_file(version.h.in "${PROJECT_BINARY_DIR}/generated/rotorlab/version.h" @ONLY)
rotorlab_add_module(core
  SOURCES kinds.cc params.cc rng.cc sim_log.cc validation.cc version.cc
  PUBLIC_LIBS Eigen3::Eigen fmt::fmt)
target_include_directories(rotorlab_core PUBLIC "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>")
