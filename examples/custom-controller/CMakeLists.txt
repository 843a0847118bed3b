# An out-of-tree project built against an installed rotorlab (docs/extending-controller.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/rotorlab/is/installed
#   cmake --build build
# It builds
#   librotorlab_custom_pd.so  a plugin registering the controller `custom_pd`
#                             (rotorlab --plugin build/librotorlab_custom_pd.so ...)
#   step_hover                a program that flies a hover through the step API with its own law
cmake_minimum_required(VERSION 3.25)
project(rotorlab_custom_controller LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(rotorlab CONFIG REQUIRED)

# A plugin is a MODULE library: loaded at run time, never linked against.
add_library(rotorlab_custom_pd MODULE custom_pd.cc)
target_link_libraries(rotorlab_custom_pd PRIVATE rotorlab::rotorlab)
target_compile_options(rotorlab_custom_pd PRIVATE -Wall -Wextra -Wpedantic -Werror)

add_executable(step_hover step_hover.cc)
target_link_libraries(step_hover PRIVATE rotorlab::rotorlab)
target_compile_options(step_hover PRIVATE -Wall -Wextra -Wpedantic -Werror)
