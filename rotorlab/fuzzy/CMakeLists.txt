# Fuzzy reaching laws of FSMC and SDF-SMC (spec §7.3, §7.4); depends on core only.
rotorlab_add_module(fuzzy
  SOURCES
    fuzzy_sliding_surface.cc
    input_scaling.cc
    fll_export.cc
  DEPS core)
