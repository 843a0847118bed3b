# Dynamics: mixer, plant models, integrator and parameter validation (spec §2, §13, §17.1).
rotorlab_add_test(test_dynamics
  SOURCES mixer_test.cc plant_test.cc quadrotor_params_test.cc aero_test.cc
  DEPS dynamics LABELS unit)
# Integrator properties: RK4 convergence order and agreement with Boost.Odeint's dopri5.
rotorlab_add_test(test_dynamics_property
  SOURCES integrator_property_test.cc
  DEPS dynamics LABELS property)
