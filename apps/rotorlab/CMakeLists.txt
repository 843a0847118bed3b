# The CLI: thin on top of the library. Each subcommand lives in its own file.
find_package(Git QUIET)
set(ROTORLAB_GIT_DESCRIBE "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE ROTORLAB_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(NOT ROTORLAB_GIT_DESCRIBE)
    set(ROTORLAB_GIT_DESCRIBE "unknown")
  endif()
endif()
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rotorlab_version.h @ONLY)

add_executable(rotorlab main.cc cmd_list.cc cmd_validate.cc cmd_simulate.cc cmd_analyze.cc
                        cmd_export_fll.cc)
target_include_directories(rotorlab PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated
                                            ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotorlab PRIVATE rotorlab::sim rotorlab::experiment rotorlab::config rotorlab::io CLI11::CLI11)
rotorlab_target_defaults(rotorlab)
