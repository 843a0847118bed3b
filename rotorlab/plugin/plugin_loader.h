#pragma once
// Loading plugins (plugin.h says how to write one). Edge code: it reads files and calls dlopen.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorlab {

// A plugin that could not be loaded; what() is one line naming the file and the reason.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadedPlugin {
  std::string path;                // absolute
  std::string content_hash;        // FNV-1a 64 of the file's bytes, 16 hex digits
  std::vector<std::string> kinds;  // "controller custom_pd", ...
};

// Loads one shared library and adopts the kinds it registers into the process-wide registries:
// all of them after every check passed, or none (PluginError). Loading the same file (by absolute
// path) twice is a no-op that returns the first load. A loaded plugin stays for the life of the
// process (its code backs the registered kinds).
const LoadedPlugin& LoadPlugin(const std::filesystem::path& path);

// Every entry of a ROTORLAB_PLUGIN_PATH-style list (colon-separated `.so` files or folders of
// them; a folder's `*.so` files load in name order). Empty entries are skipped.
std::vector<const LoadedPlugin*> LoadPluginPath(const std::string& list);

// Every plugin loaded so far, in load order.
std::vector<const LoadedPlugin*> LoadedPlugins();

// The content hash LoadPlugin records, for a file on disk (to compare with a manifest's).
std::string PluginFileHash(const std::filesystem::path& path);

}  // namespace rotorlab
