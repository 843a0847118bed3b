rotorlab_add_test(test_sim SOURCES simulator_test.cc scenario_test.cc step_api_test.cc DEPS sim
                  LIBS rotorlab_test_sim_runs LABELS unit)
# Sensors, estimator and observers in the closed loop (T-E6, NIS, state source, paper mode).
rotorlab_add_test(test_sim_estimation SOURCES observer_closed_loop_test.cc DEPS sim LABELS unit)
# Counting operator new needs its own binary: the replacement is global.
rotorlab_add_test(test_sim_no_alloc SOURCES no_alloc_test.cc DEPS sim
                  LIBS rotorlab_test_allocation_counter LABELS unit)
# Regression invariants T-R1..T-R5 (spec §17.5) on the shipped scenario files; reads scenarios/
# from the repository root. Whole 40-100 s runs, hence integration rather than unit.
rotorlab_add_test(test_sim_regression SOURCES regression_test.cc DEPS sim config metrics
                  LABELS integration)
