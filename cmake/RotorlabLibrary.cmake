# The installable library (issue 14): every module's objects in one shared library,
# librotorlab.so, with the imported target rotorlab::rotorlab, a CMake package and a pkg-config
# file. The CLI and the Python module link it, and so do plugins: a plugin loaded into the CLI
# binds to the same registries. The per-module static libraries stay for the tests (one small
# executable per module) and are compiled once, position-independent, for both.
# lib/, not Debian's multiarch lib/<triplet>/, unless the user says otherwise: the package files
# are found under P/lib whatever prefix P `cmake --install --prefix` is given.
if(NOT DEFINED CMAKE_INSTALL_LIBDIR)
  set(CMAKE_INSTALL_LIBDIR lib CACHE PATH "Object code libraries (lib)")
endif()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ROTORLAB_MODULES core dynamics trajectory disturbance sensors estimation fuzzy control sim
                     metrics optim experiment io report config plugin)
# rotorlab.cc includes the umbrella header, so the library's build also proves it compiles alone.
# The modules' object files (the same ones their static archives hold) make up the library.
add_library(rotorlab_library SHARED rotorlab/rotorlab.cc)
add_library(rotorlab::rotorlab ALIAS rotorlab_library)
foreach(module IN LISTS ROTORLAB_MODULES)
  target_sources(rotorlab_library PRIVATE $<TARGET_OBJECTS:rotorlab_${module}>)
  add_dependencies(rotorlab_library rotorlab_${module})
endforeach()
# What the modules link (their PUBLIC_LIBS), now on the library (found here too: a find_package in
# a module folder is visible in that folder only).
find_package(NLopt 2.6 REQUIRED CONFIG)
find_package(Threads REQUIRED)
target_link_libraries(rotorlab_library
  PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp NLopt::nlopt Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(rotorlab_library PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>"
  "$<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
# The library's calls to its own functions bind inside it (no PLT hop, no interposition), and a
# symbol missing from it is a link error here rather than a load error in a user's program.
target_link_options(rotorlab_library PRIVATE -Wl,-Bsymbolic-functions -Wl,--no-undefined)
set_target_properties(rotorlab_library PROPERTIES
  OUTPUT_NAME rotorlab
  EXPORT_NAME rotorlab
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
rotorlab_target_defaults(rotorlab_library)

# ---- install ----
install(TARGETS rotorlab_library EXPORT rotorlabTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The public headers: every module's, but the config module's internal helpers.
install(DIRECTORY rotorlab/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotorlab
        FILES_MATCHING PATTERN "*.h"
        PATTERN "yaml_text.h" EXCLUDE
        PATTERN "yaml_document.h" EXCLUDE
        PATTERN "read_text.h" EXCLUDE
        PATTERN "params_text.h" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/generated/rotorlab/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rotorlab)
# The shipped scenarios and experiments (the CLI embeds them too, so it needs no data path).
install(DIRECTORY scenarios experiments DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorlab)

install(EXPORT rotorlabTargets NAMESPACE rotorlab::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotorlab FILE rotorlabTargets.cmake)
configure_package_config_file(cmake/rotorlabConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rotorlabConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotorlab)
# A plugin must be built against the very version it loads into (plugin.h checks), hence exact.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rotorlabConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ExactVersion)
install(FILES ${PROJECT_BINARY_DIR}/rotorlabConfig.cmake
              ${PROJECT_BINARY_DIR}/rotorlabConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rotorlab)
# pkg-config: relocatable (${pcfiledir}), so `cmake --install --prefix P` needs no reconfigure.
file(RELATIVE_PATH ROTORLAB_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
configure_file(cmake/rotorlab.pc.in ${PROJECT_BINARY_DIR}/rotorlab.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rotorlab.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
