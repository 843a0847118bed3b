rotorlab_add_test(test_control SOURCES controller_contract_test.cc pd_controller_test.cc
                  sliding_adaptation_test.cc DEPS control LABELS unit)
# Sliding-mode laws and cascade (spec §6, §7, §8; tests T-C1, T-C4, T-C5, T-C8).
rotorlab_add_test(test_control_sliding
  SOURCES sliding_law_test.cc tanh_mapping_test.cc command_filter_test.cc
          sliding_mode_controller_test.cc
  DEPS control fuzzy LABELS unit)
# Closed loop on the default helix scenario (truth states, no noise): 60 s per controller.
rotorlab_add_test(test_control_sliding_closed_loop
  SOURCES sliding_closed_loop_test.cc
  DEPS control fuzzy sim LABELS integration)

# Tests of the LQR part (issue 3); included from tests/control/CMakeLists.txt. lqr_test.cc also
# flies the default helix in closed loop, which needs the simulator (module sim, built on control).
rotorlab_add_test(test_control_lqr
                  SOURCES riccati_test.cc lqr_test.cc linear_analysis_test.cc
                  DEPS control sim LABELS unit)

# Baseline controllers (pid, se3, stsmc) and their pure laws (laws/thrust_vector.h,
# laws/attitude_geometry.h): sign conventions and limits, hover, reset/clone, and a 60-s closed loop
# on the default helix each (truth states, no noise; about a second in all).
rotorlab_add_test(test_control_baseline
  SOURCES baseline_laws_test.cc pid_controller_test.cc se3_controller_test.cc
          super_twisting_controller_test.cc
  DEPS control sim LABELS unit)

rotorlab_sanitizer_compile_fast(riccati_test.cc linear_analysis_test.cc)
