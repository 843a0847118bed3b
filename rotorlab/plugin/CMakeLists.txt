# Edge module: loading plugin shared libraries (dlopen) into the runtime registries.
rotorlab_add_module(plugin
  SOURCES plugin_loader.cc
  DEPS core dynamics trajectory disturbance control
  PUBLIC_LIBS ${CMAKE_DL_LIBS})
