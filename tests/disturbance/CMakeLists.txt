# Disturbance, fault and uncertainty models (spec §13, §2.5, §14 M7).
rotorlab_add_test(test_disturbance
  SOURCES
    paper_random_disturbance_test.cc
    wind_disturbance_test.cc
    event_disturbances_test.cc
    parameter_mismatch_test.cc
    disturbance_params_test.cc
  DEPS disturbance LABELS unit)
