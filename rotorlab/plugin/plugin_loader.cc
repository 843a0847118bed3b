#include "rotorlab/plugin/plugin_loader.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>

#include "rotorlab/core/fnv1a.h"
#include "rotorlab/disturbance/disturbance.h"
#include "rotorlab/plugin/plugin.h"
#include "rotorlab/trajectory/trajectory.h"
#include "rotorlab/version.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

std::mutex& LoaderMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<std::unique_ptr<LoadedPlugin>>& Loaded() {
  static auto* loaded = new std::vector<std::unique_ptr<LoadedPlugin>>();
  return *loaded;
}

[[noreturn]] void Fail(const std::string& shown, const std::string& reason) {
  throw PluginError(fmt::format("{}: plugin: {}", shown, reason));
}

std::string IssuesText(const ValidationIssues& issues) {
  std::string out;
  for (const ValidationIssue& i : issues) out += (out.empty() ? "" : "; ") + FormatIssue(i);
  return out;
}

// The checks every new kind passes before any is adopted: a free name, defaults that pass the
// kind's own declaration, and a factory that builds from those defaults.
template <class K>
void CheckKinds(const std::string& shown, const KindRegistry<K>& staged,
                const KindRegistry<K>& global,
                const std::function<void(const K&)>& build_from_defaults) {
  for (const KindInfo* info : staged.All()) {
    const K& kind = static_cast<const K&>(*info);
    const std::string what = fmt::format("{} '{}'", staged.role(), kind.name);
    if (kind.name.empty()) Fail(shown, fmt::format("a {} without a name", staged.role()));
    if (const KindInfo* taken = global.FindInfo(kind.name)) {
      Fail(shown, fmt::format("{} clashes with the {} {} of the same name", what, taken->origin,
                              staged.role()));
    }
    if (kind.schema == nullptr || kind.defaults == nullptr) {
      Fail(shown, fmt::format("{} was not registered through Register* (no declaration)", what));
    }
    if (const ValidationIssues issues = kind.Validate(kind.defaults); !issues.empty()) {
      Fail(shown,
           fmt::format("{}: its defaults fail its declaration: {}", what, IssuesText(issues)));
    }
    try {
      build_from_defaults(kind);
    } catch (const std::exception& e) {
      Fail(shown, fmt::format("{}: its factory throws on its defaults: {}", what, e.what()));
    } catch (...) {
      Fail(shown, fmt::format("{}: its factory throws on its defaults", what));
    }
  }
}

template <class K>
void Adopt(KindRegistry<K>& staged, KindRegistry<K>& global, const std::string& origin,
           std::vector<std::string>& names) {
  for (std::unique_ptr<K>& kind : staged.TakeAll()) {
    kind->origin = origin;
    names.push_back(fmt::format("{} {}", global.role(), kind->name));
    global.Add(std::move(kind));
  }
}

ControllerContext DefaultContext() {
  ControllerContext c;
  c.model = PaperAirframe();
  return c;
}

}  // namespace

std::string PluginFileHash(const fs::path& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw PluginError(
        fmt::format("{}: plugin: cannot read: {}", path.string(), std::strerror(errno)));
  }
  Fnv1a64 hash;
  char buffer[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    hash.Add(std::string_view(buffer, n));
  }
  std::fclose(file);
  return hash.Hex();
}

const LoadedPlugin& LoadPlugin(const fs::path& path) {
  std::lock_guard lock(LoaderMutex());
  const std::string shown = path.string();
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) Fail(shown, "no such file");
  if (fs::is_directory(status)) {
    Fail(shown, "is a folder, not a shared library (ROTORLAB_PLUGIN_PATH takes folders)");
  }
  if (!fs::is_regular_file(status)) Fail(shown, "not a regular file");
  const fs::path absolute = fs::canonical(path, ec);
  if (ec) Fail(shown, fmt::format("cannot resolve the path: {}", ec.message()));
  for (const auto& loaded : Loaded()) {
    if (loaded->path == absolute.string()) return *loaded;
  }

  // dlopen accepts any ELF object; say plainly when the file is not one at all.
  {
    std::FILE* file = std::fopen(absolute.c_str(), "rb");
    if (file == nullptr) Fail(shown, fmt::format("cannot read: {}", std::strerror(errno)));
    char magic[4] = {};
    const std::size_t n = std::fread(magic, 1, 4, file);
    std::fclose(file);
    if (n != 4 || std::memcmp(magic,
                              "\x7f"
                              "ELF",
                              4) != 0) {
      Fail(shown, "not a shared library (no ELF header)");
    }
  }
  auto loaded = std::make_unique<LoadedPlugin>();
  loaded->path = absolute.string();
  loaded->content_hash = PluginFileHash(absolute);

  // RTLD_LOCAL: the plugin's own symbols stay its own; it binds to the host's librotorlab.
  void* handle = dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    Fail(shown, fmt::format("cannot load: {}", why != nullptr ? why : "unknown dlopen error"));
  }
  auto entry = reinterpret_cast<PluginEntry>(dlsym(handle, kPluginEntrySymbol));
  if (entry == nullptr) {
    dlclose(handle);
    Fail(shown, fmt::format("no entry point '{}' (define one with ROTORLAB_PLUGIN, "
                            "rotorlab/plugin/plugin.h)",
                            kPluginEntrySymbol));
  }
  // From here on the handle stays open even on failure: the staged kinds hold the plugin's code
  // until they are destroyed.
  auto staged = std::make_unique<PluginRegistrar>();
  char error[1024] = "";
  const std::string host = VersionString();
  if (entry(host.c_str(), ROTORLAB_PLUGIN_ABI, staged.get(), error, sizeof error) != 0) {
    Fail(shown, error[0] != '\0' ? std::string(error) : "its registration failed");
  }
  if (staged->controllers().All().empty() && staged->trajectories().All().empty() &&
      staged->disturbances().All().empty()) {
    Fail(shown, "registers no controller, trajectory or disturbance");
  }
  CheckKinds<ControllerKind>(shown, staged->controllers(), ControllerKind::Registry(),
                             [](const ControllerKind& k) {
                               if (!k.make(k.defaults, DefaultContext())) {
                                 throw std::runtime_error("it returned no controller");
                               }
                             });
  CheckKinds<TrajectoryKind>(shown, staged->trajectories(), TrajectoryKind::Registry(),
                             [](const TrajectoryKind& k) {
                               const auto t = k.make(k.defaults);
                               if (!t) throw std::runtime_error("it returned no trajectory");
                               const Reference r = t->Sample(0.0);
                               if (!r.p_W.allFinite() || !std::isfinite(r.yaw)) {
                                 throw std::runtime_error("its reference at t = 0 is not finite");
                               }
                             });
  CheckKinds<DisturbanceKind>(
      shown, staged->disturbances(), DisturbanceKind::Registry(),
      [](const DisturbanceKind& k) { k.make(k.defaults, PaperAirframe(), 0); });
  Adopt(staged->controllers(), ControllerKind::Registry(), loaded->path, loaded->kinds);
  Adopt(staged->trajectories(), TrajectoryKind::Registry(), loaded->path, loaded->kinds);
  Adopt(staged->disturbances(), DisturbanceKind::Registry(), loaded->path, loaded->kinds);
  Loaded().push_back(std::move(loaded));
  return *Loaded().back();
}

std::vector<const LoadedPlugin*> LoadPluginPath(const std::string& list) {
  std::vector<const LoadedPlugin*> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t colon = std::min(list.find(':', start), list.size());
    const std::string entry = list.substr(start, colon - start);
    start = colon + 1;
    if (entry.empty()) continue;
    std::error_code ec;
    if (fs::is_directory(entry, ec)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(entry, ec)) {
        if (e.path().extension() == ".so" && e.is_regular_file()) files.push_back(e.path());
      }
      if (ec) {
        throw PluginError(fmt::format("{}: plugin folder: cannot list: {}", entry, ec.message()));
      }
      std::sort(files.begin(), files.end());
      for (const fs::path& f : files) out.push_back(&LoadPlugin(f));
    } else {
      out.push_back(&LoadPlugin(entry));
    }
  }
  return out;
}

std::vector<const LoadedPlugin*> LoadedPlugins() {
  std::lock_guard lock(LoaderMutex());
  std::vector<const LoadedPlugin*> out;
  for (const auto& p : Loaded()) out.push_back(p.get());
  return out;
}

}  // namespace rotorlab
