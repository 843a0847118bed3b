# Sensor models, scheduling, latency, faults and statistics (spec §3, §2.3, §2.5, D6 of §13).
rotorlab_add_test(test_sensors
  SOURCES
    sensor_params_test.cc
    sample_clock_test.cc
    noise_model_test.cc
    gps_test.cc
    sensor_suite_test.cc
  DEPS sensors LABELS unit)
# Counting operator new needs its own binary: the replacement is global.
rotorlab_add_test(test_sensors_no_alloc SOURCES no_alloc_test.cc DEPS sensors
                  LIBS rotorlab_test_allocation_counter LABELS unit)
