# Plugins for the CLI's plugin tests (not built under the sanitizers: only the CLI loads them).
if(ROTORLAB_SANITIZE)
  return()
endif()
foreach(name test_plugin test_plugin_old_version no_entry)
  if(name STREQUAL "no_entry")
    add_library(rotorlab_${name} MODULE no_entry.cc)
  else()
    add_library(rotorlab_${name} MODULE test_plugin.cc)
    target_link_libraries(rotorlab_${name} PRIVATE rotorlab::rotorlab)
  endif()
  set_target_properties(rotorlab_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins)
  target_compile_options(rotorlab_${name} PRIVATE ${ROTORLAB_WARNINGS} -O1)
endforeach()
# Compiled against a version header that says 0.0.1: "built against another rotorlab version".
target_include_directories(rotorlab_test_plugin_old_version BEFORE PRIVATE
                           ${CMAKE_CURRENT_SOURCE_DIR}/fake_version)

# The step with a dlopen'd plugin's kinds allocates nothing: a program linked against the shared
# library (as the CLI is), so the plugin registers into the same registries.
rotorlab_add_test(test_plugin_no_alloc SOURCES plugin_no_alloc_test.cc
                  LIBS rotorlab::rotorlab rotorlab_test_allocation_counter LABELS integration)
target_compile_definitions(test_plugin_no_alloc PRIVATE
                           ROTORLAB_TEST_PLUGINS="${CMAKE_BINARY_DIR}/tests/plugins")
add_dependencies(test_plugin_no_alloc rotorlab_test_plugin)
