# One folder per module; each test executable is labelled unit | property | golden | integration.
add_subdirectory(support)
add_subdirectory(plugins)
add_subdirectory(core)
add_subdirectory(dynamics)
add_subdirectory(trajectory)
add_subdirectory(disturbance)
add_subdirectory(sensors)
add_subdirectory(estimation)
add_subdirectory(fuzzy)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(metrics)
add_subdirectory(optim)
add_subdirectory(experiment)
add_subdirectory(config)
add_subdirectory(io)
add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(install)
if(TARGET rotorlab_python)
  add_subdirectory(python)
endif()

# `make fuzz`'s runner refuses a FUZZ_SECONDS that libFuzzer would read as "for ever" (issue 18 §9):
# one line, exit 2, before it looks for the fuzz build.
add_test(NAME FuzzScript.RefusesAFuzzSecondsThatIsNotAWholeNumberOfSeconds
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_script_test.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(FuzzScript.RefusesAFuzzSecondsThatIsNotAWholeNumberOfSeconds
                     PROPERTIES LABELS unit)
