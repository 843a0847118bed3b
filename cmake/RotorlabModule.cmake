# Warnings as errors on our own targets only; third-party headers come in as SYSTEM includes.
set(ROTORLAB_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wshadow)
# The fuzz build (fuzz/, clang) keeps the warnings but not -Werror: the GCC builds enforce them,
# and a clang-only warning must not stop a fuzzing run.
if(ROTORLAB_FUZZ)
  list(REMOVE_ITEM ROTORLAB_WARNINGS -Werror)
endif()

function(rotorlab_target_defaults target)
  target_compile_options(${target} PRIVATE ${ROTORLAB_WARNINGS})
  target_compile_features(${target} PUBLIC cxx_std_20)
  if(ROTORLAB_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()

# The dense linear algebra of design-time code (Riccati, Hamiltonian Schur, complex SVD) takes
# minutes per file to compile with the sanitizers at -O1 and runs only at construction, so the
# sanitizer build compiles those files at -O0. Call from the CMakeLists of the files' directory.
function(rotorlab_sanitizer_compile_fast)
  if(ROTORLAB_SANITIZE)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -O0)
  endif()
endfunction()

# rotorlab_add_module(NAME SOURCES a.cc b.cc DEPS other_module ...)
# Creates library target rotorlab_<NAME> with alias rotorlab::<NAME>; headers are included as
# "rotorlab/<NAME>/<file>.h" from the repository root.
function(rotorlab_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PUBLIC_LIBS" ${ARGN})
  add_library(rotorlab_${name} STATIC ${ARG_SOURCES})
  add_library(rotorlab::${name} ALIAS rotorlab_${name})
  # Compiled once for both the tests' static archives and the shared librotorlab.so.
  set_target_properties(rotorlab_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(rotorlab_${name} PRIVATE -fno-semantic-interposition)
  target_include_directories(rotorlab_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  foreach(dep IN LISTS ARG_DEPS)
    target_link_libraries(rotorlab_${name} PUBLIC rotorlab::${dep})
  endforeach()
  target_link_libraries(rotorlab_${name} PUBLIC ${ARG_PUBLIC_LIBS})
  rotorlab_target_defaults(rotorlab_${name})
endfunction()

# rotorlab_add_test(NAME SOURCES ... DEPS ... LABELS unit|property|golden|integration [EDGE]
#                   [TIMEOUT s])
# EDGE marks the unit tests of the file writers and the report (rotorlab/io, rotorlab/report):
# they format text with the standard library and fmt and hold no raw buffers or per-step code, so
# the sanitizer build (`make test-asan`, CI's second stage) leaves them out, a third of its build
# time; they run in every `make test`.
# TIMEOUT: CTest's limit for each of its tests (default CTest's own), for tests that start other
# programs that could hang (mpirun).
function(rotorlab_add_test name)
  cmake_parse_arguments(ARG "EDGE" "TIMEOUT" "SOURCES;DEPS;LIBS;LABELS" ${ARGN})
  if(ARG_EDGE AND ROTORLAB_SANITIZE)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  foreach(dep IN LISTS ARG_DEPS)
    target_link_libraries(${name} PRIVATE rotorlab::${dep})
  endforeach()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  rotorlab_target_defaults(${name})
  # Test code itself needs no -O3 (the libraries under test keep it): -O1 compiles the gtest-heavy
  # test files about a quarter faster, which matters for CI's time budget. Under the sanitizers
  # (where the libraries are at -O1) test files are compiled at -O0, another third faster.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>
                                         $<$<BOOL:${ROTORLAB_SANITIZE}>:-O0>)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # The sanitizer stage of CI builds only the unit tests (`make test-asan`).
  if("unit" IN_LIST ARG_LABELS)
    add_dependencies(rotorlab_unit_tests ${name})
  endif()
  # Each label list stays one argument (a list spliced into PROPERTIES would split it).
  set(timeout "")
  if(ARG_TIMEOUT)
    set(timeout TIMEOUT ${ARG_TIMEOUT})
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS "${ARG_LABELS}" ${timeout}
                       DISCOVERY_TIMEOUT 60)
endfunction()
