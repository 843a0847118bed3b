# The install tree and the out-of-tree example built against it (issue 14, docs/extending-controller.md).
# A shell script, not GoogleTest: it drives cmake, the compiler and the installed CLI.
if(ROTORLAB_SANITIZE)
  return()
endif()
add_test(NAME Install.ExampleBuildsAndRunsAgainstTheInstallTree
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Install.ExampleBuildsAndRunsAgainstTheInstallTree PROPERTIES
                     LABELS integration TIMEOUT 900)
