rotorlab_add_module(control
  SOURCES controller_params.cc controller_registry.cc pd_controller.cc
  DEPS core dynamics)
