# Trajectories (spec §4): analytic derivatives vs finite differences, closed forms, validation,
# factory, Clone(), reference lengths (§14 M4) and the feasibility check.
rotorlab_add_test(test_trajectory
  SOURCES derivatives_test.cc closed_form_test.cc params_test.cc feasibility_test.cc
  DEPS trajectory LABELS unit)
# Sample() allocates nothing; replaces global operator new, hence its own binary.
rotorlab_add_test(test_trajectory_no_alloc
  SOURCES sample_alloc_test.cc
  DEPS trajectory LIBS rotorlab_test_allocation_counter LABELS unit)
