# The Python package's tests (pytest, Debian's python3-pytest), one CTest per file, label python.
# They import the package from build/python (as a user does with PYTHONPATH) and compare against
# the CLI at build/bin/rotorlab. Not built under the sanitizers (the module is not).
set(ROTORLAB_PYTHON_TESTS
    test_module test_simulate test_controllers test_experiment test_env test_vecenv test_docs
    test_install)
foreach(t IN LISTS ROTORLAB_PYTHON_TESTS)
  add_test(NAME Python.${t}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.${t} PROPERTIES
    LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;ROTORLAB_CLI=$<TARGET_FILE:rotorlab>;ROTORLAB_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
