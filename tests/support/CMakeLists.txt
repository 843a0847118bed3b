add_library(rotorlab_test_allocation_counter STATIC allocation_counter.cc)
target_include_directories(rotorlab_test_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
rotorlab_target_defaults(rotorlab_test_allocation_counter)

# Header-only: the figure data file reader shared by the report's unit and CLI tests.
add_library(rotorlab_test_figure_data INTERFACE)
target_include_directories(rotorlab_test_figure_data INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# Header-only helpers of the simulation tests (sim_runs.h).
add_library(rotorlab_test_sim_runs INTERFACE)
target_include_directories(rotorlab_test_sim_runs INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
