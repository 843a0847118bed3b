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

# MPI for `rotorlab sweep --mpi` (issue 7): Debian's OpenMPI (libopenmpi-dev). The project enables
# no C compiler, so the CXX component; only its C API is used (MPI_CXX_SKIP_MPICXX leaves out the
# deprecated C++ bindings). mpi_world.cc alone includes <mpi.h>, so it alone is compiled with MPI's
# flags (a private dependency of a static library reaches the executable as a link dependency
# only); MPI_Init runs only with --mpi.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(rotorlab_cli_mpi STATIC mpi_world.cc)
target_include_directories(rotorlab_cli_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotorlab_cli_mpi PRIVATE rotorlab::rotorlab MPI::MPI_CXX)
rotorlab_target_defaults(rotorlab_cli_mpi)

add_executable(rotorlab main.cc cmd_list.cc cmd_describe.cc cmd_validate.cc cmd_simulate.cc
                        cmd_replay.cc cmd_analyze.cc cmd_export_fll.cc cmd_run.cc cmd_sweep.cc
                        cmd_merge.cc cmd_tune.cc cmd_report.cc cmd_view.cc experiment_session.cc
                        progress.cc cli_support.cc study_tuning.cc)
# CLI11 (Debian's 2.1, header-only) costs ~10 s of compile per file that parses options, nearly all
# of the CLI's build time: compiling the subcommands in two unity batches instead of 14 files saves
# CI two minutes (nine files a batch, so that the 18 stay two batches). Keep file-local names
# unique across apps/rotorlab (anonymous namespaces merge).
set_target_properties(rotorlab PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 9)
target_include_directories(rotorlab PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated
                                            ${CMAKE_CURRENT_SOURCE_DIR})
# The shared library, so that plugins the CLI loads bind to the same registries.
target_link_libraries(rotorlab PRIVATE rotorlab::rotorlab CLI11::CLI11 yaml-cpp rotorlab_cli_mpi)
rotorlab_target_defaults(rotorlab)
set_target_properties(rotorlab PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS rotorlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
