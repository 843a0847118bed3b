# libFuzzer targets for the readers of user input (docs/fuzzing.md): `make fuzz` configures this
# folder in its own build tree (build-fuzz, the `fuzz` preset: clang, ROTORLAB_FUZZ=ON) and runs
# each target for FUZZ_SECONDS. Only the reader modules (config: scenarios, experiments, --set;
# io: result.json) are instrumented for coverage and AddressSanitizer and compiled at -O1; the rest
# of the tree they link is compiled at -O0 by the preset, because CI's time is short.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ROTORLAB_FUZZ needs clang (libFuzzer): configure with the `fuzz` preset")
endif()

set(ROTORLAB_FUZZ_INSTRUMENT -O1 -gline-tables-only -fsanitize=fuzzer-no-link,address
                             -fno-omit-frame-pointer)
foreach(module IN ITEMS config io)
  target_compile_options(rotorlab_${module} PRIVATE ${ROTORLAB_FUZZ_INSTRUMENT})
endforeach()

set(ROTORLAB_FUZZERS scenario_reader experiment_reader set_parser run_result)
add_custom_target(rotorlab_fuzzers)
foreach(name IN LISTS ROTORLAB_FUZZERS)
  add_executable(fuzz_${name} fuzz_${name}.cc)
  target_link_libraries(fuzz_${name} PRIVATE rotorlab::config rotorlab::io)
  rotorlab_target_defaults(fuzz_${name})
  target_compile_options(fuzz_${name} PRIVATE ${ROTORLAB_FUZZ_INSTRUMENT})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(rotorlab_fuzzers fuzz_${name})
endforeach()
