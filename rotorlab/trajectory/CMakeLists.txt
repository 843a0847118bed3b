rotorlab_add_module(trajectory
  SOURCES
    trajectory_params.cc
    trajectory_registry.cc
    helix_trajectory.cc
    circle_trajectory.cc
    diamond_trajectory.cc
    hover_trajectory.cc
    lemniscate_trajectory.cc
    feasibility.cc
  DEPS core dynamics)
