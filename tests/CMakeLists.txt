# One folder per module; each test executable is labelled unit | property | golden | integration.
add_subdirectory(core)
add_subdirectory(dynamics)
add_subdirectory(trajectory)
add_subdirectory(disturbance)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(config)
add_subdirectory(cli)
