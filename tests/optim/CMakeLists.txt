# The minimisers on closed-form test functions: convergence, determinism by seed, bounds.
rotorlab_add_test(test_optim SOURCES pigeon_inspired_test.cc nlopt_minimizer_test.cc
                  DEPS optim LABELS unit)
