# The rotorlab Python package (issue 15, docs/python.md): one pybind11 extension, _rotorlab, on
# librotorlab.so (so that plugins loaded from Python register into the same registries as its
# own code), and the pure-Python part in python/rotorlab/. `make build` assembles the package in
# build/python/rotorlab/ (PYTHONPATH=build/python from the repository root needs nothing else: the
# extension's RPATH finds build/lib); `cmake --install` puts it in the prefix's site-packages,
# lib/python3.X/site-packages/rotorlab, whose extension finds the installed library.
#
# Debian's interpreter by default (a pyenv or other python3 first on PATH may lack NumPy or the
# headers): -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the rotorlab module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(ROTORLAB_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/rotorlab)
pybind11_add_module(rotorlab_python MODULE NO_EXTRAS src/module.cc src/controller.cc src/env.cc)
set_target_properties(rotorlab_python PROPERTIES
  OUTPUT_NAME _rotorlab
  LIBRARY_OUTPUT_DIRECTORY ${ROTORLAB_PYTHON_DIR}
  # pybind11 hides the module's symbols; its code still calls the library's exported ones.
  CXX_VISIBILITY_PRESET hidden
  BUILD_RPATH "$ORIGIN/../../lib")
# The manifest's description of the build: the CLI's generated header (git describe, compiler,
# flags), so that run_experiment(out=...) records what `rotorlab run` records.
target_include_directories(rotorlab_python PRIVATE ${PROJECT_BINARY_DIR}/apps/rotorlab/generated)
target_link_libraries(rotorlab_python PRIVATE rotorlab::rotorlab)
target_compile_options(rotorlab_python PRIVATE ${ROTORLAB_WARNINGS})
add_dependencies(rotorlab_python rotorlab)  # the generated version header comes with the CLI

# The pure-Python files, copied next to the extension whenever they change.
set(ROTORLAB_PYTHON_SOURCES rotorlab/__init__.py rotorlab/env.py)
set(_rotorlab_py_outputs "")
foreach(f IN LISTS ROTORLAB_PYTHON_SOURCES)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f}
                             ${CMAKE_BINARY_DIR}/python/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f}
                     COMMENT "Copying python/${f}")
  list(APPEND _rotorlab_py_outputs ${CMAKE_BINARY_DIR}/python/${f})
endforeach()
# Where this build's NumPy lives, for an interpreter without one (rotorlab/__init__.py).
get_filename_component(ROTORLAB_NUMPY_PATH "${Python3_NumPy_INCLUDE_DIRS}/../../.." ABSOLUTE)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/_build_info.py.in
     "# Written by CMake (python/CMakeLists.txt).\nNUMPY_PATH = \"@ROTORLAB_NUMPY_PATH@\"\nPYTHON = \"@Python3_EXECUTABLE@\"\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/_build_info.py.in ${ROTORLAB_PYTHON_DIR}/_build_info.py @ONLY)
add_custom_target(rotorlab_python_files ALL DEPENDS ${_rotorlab_py_outputs})
add_dependencies(rotorlab_python rotorlab_python_files)

# ---- install: PREFIX/lib/python3.X/site-packages/rotorlab ----
set(ROTORLAB_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE PATH "Where `cmake --install` puts the rotorlab Python package (relative to the prefix)")
file(RELATIVE_PATH _rotorlab_py_to_lib "/${ROTORLAB_PYTHON_INSTALL_DIR}/rotorlab" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(rotorlab_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_rotorlab_py_to_lib}")
install(TARGETS rotorlab_python LIBRARY DESTINATION ${ROTORLAB_PYTHON_INSTALL_DIR}/rotorlab)
install(FILES ${ROTORLAB_PYTHON_SOURCES} ${ROTORLAB_PYTHON_DIR}/_build_info.py
        DESTINATION ${ROTORLAB_PYTHON_INSTALL_DIR}/rotorlab)
