# Edge module: YAML scenario files <-> ScenarioParams, experiment files -> ExperimentPlan. Debian's
# yaml-cpp 0.7 exports the target `yaml-cpp` (no namespace).

# ---- built-in scenarios and experiments (builtin.h) ----
# The CLI runs the shipped files from any working directory, so their text is compiled in. The
# files are listed by hand (the repository does not use file(GLOB)); tests/config/builtin_test.cc
# fails when a file in scenarios/ or experiments/ is missing here. The embedding sorts each list,
# because BuiltinScenarios() promises name order.
set(ROTORLAB_BUILTIN_SCENARIOS
    s0-nominal s1-paper s1-strong s2-wind s3-payload s4-rotor-loss s5-circle s6-diamond s7-step
    s8-hummingbird-wind s9-crazyflie-circle xcheck-hummingbird-wind)
set(ROTORLAB_BUILTIN_EXPERIMENTS reproduce)

# Raw string literals need no escaping; a file that contains the closing sequence is refused
# rather than silently mis-embedded.
set(_rotorlab_raw_delimiter "rotorlab_yaml")

# Sets `out_var` to one initializer per file of `dir`: {"stem", R"d(text)d"sv},
function(_rotorlab_embed_yaml out_var dir)
  set(entries "")
  set(names ${ARGN})
  if(NOT names)
    # C++ has no empty arrays; the template declares one table per directory.
    message(FATAL_ERROR "_rotorlab_embed_yaml: no files listed for ${dir}/")
  endif()
  list(SORT names)
  foreach(name IN LISTS names)
    set(file "${PROJECT_SOURCE_DIR}/${dir}/${name}.yaml")
    if(NOT EXISTS "${file}")
      message(FATAL_ERROR "rotorlab/config/CMakeLists.txt lists ${dir}/${name}.yaml, which does not exist")
    endif()
    # Re-run the configure step, and so regenerate the source, whenever the file changes.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
    file(READ "${file}" text)
    string(FIND "${text}" ")${_rotorlab_raw_delimiter}\"" clash)
    if(NOT clash EQUAL -1)
      message(FATAL_ERROR "${dir}/${name}.yaml contains ')${_rotorlab_raw_delimiter}\"', which "
                          "would end the raw string it is embedded in")
    endif()
    string(APPEND entries
           "    {\"${name}\", R\"${_rotorlab_raw_delimiter}(${text})${_rotorlab_raw_delimiter}\"sv},\n")
  endforeach()
  set(${out_var} "${entries}" PARENT_SCOPE)
endfunction()

_rotorlab_embed_yaml(ROTORLAB_BUILTIN_SCENARIO_ENTRIES scenarios ${ROTORLAB_BUILTIN_SCENARIOS})
_rotorlab_embed_yaml(ROTORLAB_BUILTIN_EXPERIMENT_ENTRIES experiments ${ROTORLAB_BUILTIN_EXPERIMENTS})
# configure_file rewrites the output only when its text changes, so an unrelated re-configure does
# not rebuild it. Substituted values are not scanned again, so YAML text passes through as is.
configure_file(builtin.cc.in "${CMAKE_CURRENT_BINARY_DIR}/builtin.cc" @ONLY)

rotorlab_add_module(config
  SOURCES command_reader.cc comparability.cc config_error.cc experiment_reader.cc param_docs.cc
          scenario_reader.cc yaml_document.cc
          scenario_writer.cc
          "${CMAKE_CURRENT_BINARY_DIR}/builtin.cc"
  DEPS core dynamics trajectory disturbance control sim experiment optim
  PUBLIC_LIBS yaml-cpp)
