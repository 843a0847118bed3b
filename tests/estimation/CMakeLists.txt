# Position estimator and disturbance observers (spec §9, §10): T-E1..T-E5 and the params.
rotorlab_add_test(test_estimation
  SOURCES position_estimator_test.cc linear_eso_test.cc acceleration_observer_test.cc
          observer_bank_test.cc estimation_params_test.cc
  DEPS estimation LABELS unit)
# Predict/Correct/Update allocate nothing; replaces global operator new, hence its own binary.
rotorlab_add_test(test_estimation_no_alloc SOURCES no_alloc_test.cc DEPS estimation
                  LIBS rotorlab_test_allocation_counter LABELS unit)
