rotorlab_add_test(test_core SOURCES rng_test.cc rotation_test.cc validation_test.cc sim_log_test.cc
                  DEPS core LABELS unit)
