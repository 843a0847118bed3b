rotorlab_add_test(test_sim SOURCES simulator_test.cc scenario_test.cc DEPS sim LABELS unit)
# Counting operator new needs its own binary: the replacement is global.
rotorlab_add_test(test_sim_no_alloc SOURCES no_alloc_test.cc DEPS sim
                  LIBS rotorlab_test_allocation_counter LABELS unit)
