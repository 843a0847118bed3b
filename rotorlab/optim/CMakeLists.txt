# Box-constrained minimisers over a batch objective (issue 7): pigeon-inspired optimisation and
# NLopt's derivative-free methods. Depends on core only (the seeded Rng); no simulation here.
# Debian's libnlopt-dev ships NLoptConfig.cmake with the target NLopt::nlopt (C API; nlopt.h).
find_package(NLopt 2.6 REQUIRED CONFIG)
rotorlab_add_module(optim
  SOURCES box_minimizer.cc pigeon_inspired.cc nlopt_minimizer.cc minimizer_registry.cc
  DEPS core
  PUBLIC_LIBS NLopt::nlopt)
