#pragma once
// Writing a rotorlab plugin: a shared library that registers controllers, trajectories and
// disturbances (docs/extending-controller.md walks through one). In one .cc file of the plugin:
//
//   #include <rotorlab/rotorlab.h>
//
//   ROTORLAB_PLUGIN(registrar) {
//     rotorlab::RegisterController<MyParams>(registrar.controllers(), {
//         .name = "my_pd", .description = "...", .make = ...});
//   }
//
// The macro defines the one exported entry point, `rotorlab_plugin_entry`. The host
// (rotorlab --plugin PATH, ROTORLAB_PLUGIN_PATH, rotorlab::LoadPlugin) calls it with its own
// version; the entry point compares it with the version the plugin was compiled against
// (ROTORLAB_VERSION_STRING of the installed headers) and refuses before it touches any C++ object
// when they differ, since the registries' layout is only stable within one version. Then it runs
// the body, which registers into a staging registrar; the host checks every new kind (its name is
// free, its defaults pass its declaration, its factory builds from them) before it adopts them all,
// or none.
//
// Public interface (installed, versioned by ROTORLAB_PLUGIN_ABI): a change that breaks it says so
// in its commit and in the docs.

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <exception>

#include "rotorlab/control/controller_registry.h"
#include "rotorlab/disturbance/disturbance_registry.h"
#include "rotorlab/trajectory/trajectory_registry.h"
#include "rotorlab/version.h"

namespace rotorlab {

// Where a plugin registers its kinds: registries of its own, which the host adopts after checking.
class PluginRegistrar {
 public:
  PluginRegistrar() = default;
  PluginRegistrar(const PluginRegistrar&) = delete;
  PluginRegistrar& operator=(const PluginRegistrar&) = delete;

  KindRegistry<ControllerKind>& controllers() { return controllers_; }
  KindRegistry<TrajectoryKind>& trajectories() { return trajectories_; }
  KindRegistry<DisturbanceKind>& disturbances() { return disturbances_; }

 private:
  KindRegistry<ControllerKind> controllers_{"controller"};
  KindRegistry<TrajectoryKind> trajectories_{"trajectory"};
  KindRegistry<DisturbanceKind> disturbances_{"disturbance"};
};

// The entry point's signature: returns 0 on success, else writes a one-line reason into `error`.
using PluginEntry = int (*)(const char* host_version, int host_abi, PluginRegistrar* registrar,
                            char* error, std::size_t error_size);
inline constexpr const char* kPluginEntrySymbol = "rotorlab_plugin_entry";

namespace plugin_internal {

inline void WriteError(char* error, std::size_t size, const char* text) {
  if (size == 0) return;
  std::snprintf(error, size, "%s", text);
}

template <class Body>
int RunEntry(const char* host_version, int host_abi, PluginRegistrar* registrar, char* error,
             std::size_t error_size, Body body) {
  if (host_abi != ROTORLAB_PLUGIN_ABI || std::strcmp(host_version, ROTORLAB_VERSION_STRING) != 0) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "built against rotorlab %s (plugin ABI %d), but this is rotorlab %s (plugin ABI "
                  "%d): rebuild the plugin against this version",
                  ROTORLAB_VERSION_STRING, ROTORLAB_PLUGIN_ABI, host_version, host_abi);
    WriteError(error, error_size, text);
    return 1;
  }
  try {
    body(*registrar);
    return 0;
  } catch (const std::exception& e) {
    WriteError(error, error_size, e.what());
  } catch (...) {
    WriteError(error, error_size, "the plugin's registration threw a non-standard exception");
  }
  return 1;
}

}  // namespace plugin_internal
}  // namespace rotorlab

// Defines the plugin's entry point; the block that follows is its registration body, with
// `registrar_name` (a rotorlab::PluginRegistrar&) in scope.
#define ROTORLAB_PLUGIN(registrar_name)                                                            \
  static void rotorlab_plugin_register(::rotorlab::PluginRegistrar& registrar_name);               \
  extern "C" __attribute__((visibility("default"))) int rotorlab_plugin_entry(                     \
      const char* host_version, int host_abi, ::rotorlab::PluginRegistrar* registrar, char* error, \
      std::size_t error_size) {                                                                    \
    return ::rotorlab::plugin_internal::RunEntry(host_version, host_abi, registrar, error,         \
                                                 error_size, &rotorlab_plugin_register);           \
  }                                                                                                \
  static void rotorlab_plugin_register(::rotorlab::PluginRegistrar& registrar_name)
