cmake_minimum_required(VERSION 3.25)
project(rotorlab VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Simulate, compare and tune quadrotor flight controllers under disturbances")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(ROTORLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ROTORLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

include(cmake/RotorlabModule.cmake)

if(ROTORLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Every test executable labelled `unit` (rotorlab_add_test adds itself).
  add_custom_target(rotorlab_unit_tests)
endif()

# Dependency order (architecture.md): core <- dynamics, trajectory, disturbance <- control <- sim <- edge.
add_subdirectory(rotorlab/core)
add_subdirectory(rotorlab/dynamics)
add_subdirectory(rotorlab/trajectory)
add_subdirectory(rotorlab/disturbance)
add_subdirectory(rotorlab/sensors)
add_subdirectory(rotorlab/estimation)
add_subdirectory(rotorlab/fuzzy)
add_subdirectory(rotorlab/control)
add_subdirectory(rotorlab/sim)
add_subdirectory(rotorlab/metrics)
add_subdirectory(rotorlab/io)
add_subdirectory(rotorlab/config)
add_subdirectory(apps/rotorlab)
if(ROTORLAB_BUILD_TESTS)
  add_subdirectory(tests)
endif()
