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
# The flags of this build, for the experiment manifest (what compiled the numbers).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _rotorlab_build_type)
set(ROTORLAB_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_rotorlab_build_type}} -std=c++20")
string(STRIP "${ROTORLAB_CXX_FLAGS}" ROTORLAB_CXX_FLAGS)
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rotorlab_version.h @ONLY)

add_executable(rotorlab main.cc cmd_list.cc cmd_validate.cc cmd_simulate.cc cmd_analyze.cc
                        cmd_export_fll.cc cmd_run.cc cmd_report.cc progress.cc)
target_include_directories(rotorlab PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated
                                            ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotorlab PRIVATE rotorlab::sim rotorlab::experiment rotorlab::config rotorlab::io rotorlab::report
                      CLI11::CLI11)
rotorlab_target_defaults(rotorlab)
