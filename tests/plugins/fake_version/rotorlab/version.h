#pragma once
// Stands in for rotorlab/version.h when the test plugin is built "against another version"
// (tests/plugins/CMakeLists.txt): the plugin must refuse to load into this rotorlab.
#include <string>

#define ROTORLAB_VERSION_MAJOR 0
#define ROTORLAB_VERSION_MINOR 0
#define ROTORLAB_VERSION_PATCH 1
#define ROTORLAB_VERSION_STRING "0.0.1"
#define ROTORLAB_PLUGIN_ABI 1

namespace rotorlab {
std::string VersionString();
}  // namespace rotorlab
