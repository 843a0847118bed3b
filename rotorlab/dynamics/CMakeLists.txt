rotorlab_add_module(dynamics
  SOURCES quadrotor_params.cc mixer.cc plant.cc plant_general.cc battery.cc
  DEPS core)
# The general plant (rotor layouts, aerodynamics, ground effect, battery: issue 19) compiles in
# 11 s in release but did not finish in 19 CPU-minutes (3.8 GB) under ASan + UBSan at -O1, which is
# what ran CI's sanitizer stage out of time on 2026-12-18; at -O0 it takes 13 s and 0.5 GB.
rotorlab_sanitizer_compile_fast(plant_general.cc)
