# Controllers (spec §5-§8) and their pure laws. One entry per controller in controller_registry.cc.
rotorlab_add_module(control
  SOURCES pd_params.cc controller_registry.cc pd_controller.cc
          lqr_controller.cc
          pid_controller.cc
          pid_params.cc
          se3_controller.cc
          se3_params.cc
          sliding_mode_controller.cc
          sliding_mode_params.cc
          super_twisting_controller.cc
          super_twisting_params.cc
          laws/attitude_errors.cc
          laws/attitude_geometry.cc
          laws/command_filter.cc
          laws/linear_analysis.cc
          laws/lqr_design.cc
          laws/phase_plane.cc
          laws/riccati.cc
          laws/sliding_law.cc
          laws/tanh_mapping.cc
          laws/thrust_vector.cc
  DEPS core dynamics fuzzy)
rotorlab_sanitizer_compile_fast(laws/riccati.cc laws/linear_analysis.cc)
