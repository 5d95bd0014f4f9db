#include "tuner/registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <system_error>

#include "file_plant.hpp"
#include "plugin_boundary.hpp"
#include "plugin_permissions.hpp"
#include "tuner/error.hpp"

namespace tuner {

namespace fs = std::filesystem;

const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::plant:
      return "plant";
    case PluginKind::controller:
      return "controller";
    case PluginKind::optimizer:
      return "optimizer";
  }
  return "unknown";
}

std::string plugin_label(const PluginInfo& info) {
  return std::string(to_string(info.kind)) + " '" + info.name + "' (" + info.path.string() + ")";
}

namespace {

bool is_elf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in && magic[0] == 0x7f && magic[1] == 'E' && magic[2] == 'L' && magic[3] == 'F';
}

bool known_kind(std::uint32_t kind) {
  return kind == static_cast<std::uint32_t>(PluginKind::plant) ||
         kind == static_cast<std::uint32_t>(PluginKind::controller) ||
         kind == static_cast<std::uint32_t>(PluginKind::optimizer);
}

// Boost.DLL clears dlerror() and reports every failure as "Bad file descriptor"; asking the
// loader again gives its own reason (a missing symbol, an executable, a wrong architecture).
std::string loader_message(const fs::path& path, const std::error_code& ec) {
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle != nullptr) {
    ::dlclose(handle);
    return ec.message();
  }
  const char* reason = ::dlerror();
  return reason != nullptr ? reason : ec.message();
}

// Every library this process loads stays mapped until it exits: the list is never destroyed and
// nothing in it is unloaded. A plugin's exception object, its vtable and what() text, a
// type_info, a std::function or a string literal it hands out all live in its library; with the
// library mapped they stay valid wherever and whenever they surface (docs/design.md, "Plugins").
void keep_loaded(std::shared_ptr<boost::dll::shared_library> library) {
  static std::mutex mutex;
  static auto* const kept = new std::vector<std::shared_ptr<boost::dll::shared_library>>;
  const std::lock_guard lock(mutex);
  kept->push_back(std::move(library));
}

}  // namespace

LoadedPlugin LoadedPlugin::load(const fs::path& path) {
  const std::string where = path.string();
  std::error_code exists_error;
  if (!fs::is_regular_file(path, exists_error)) throw RunError(where + ": no such plugin file");
  if (!is_elf(path)) throw RunError(where + ": not a shared object");

  // rtld_now: a plugin with an unresolved symbol fails here, not in the middle of a run.
  auto library = std::make_shared<boost::dll::shared_library>();
  std::error_code ec;
  library->load(path, ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec) throw RunError(where + ": cannot be loaded (" + loader_message(path, ec) + ")");
  keep_loaded(library);
  if (!library->has(TUNER_PLUGIN_ENTRY_NAME))
    throw RunError(where + ": not a tuner plugin (no '" TUNER_PLUGIN_ENTRY_NAME "' entry point)");

  // Declared noexcept by TUNER_PLUGIN; a hand-written entry point may still throw.
  using Entry = const tuner_plugin_descriptor*();
  const tuner_plugin_descriptor* d = nullptr;
  try {
    d = library->get<Entry>(TUNER_PLUGIN_ENTRY_NAME)();
  } catch (...) {
    throw RunError(where + ": the plugin's entry point threw an exception");
  }
  if (d == nullptr) throw RunError(where + ": the plugin's entry point returned no descriptor");
  // The API version first: nothing else in the descriptor can be trusted before it matches.
  if (d->api_version != kApiVersion)
    throw RunError(where + ": built against engine API version " + std::to_string(d->api_version) +
                   ", this engine has API version " + std::to_string(kApiVersion) +
                   "; rebuild the plugin");
  if (!known_kind(d->kind))
    throw RunError(where + ": names plugin kind " + std::to_string(d->kind) +
                   ", which this engine does not know (plant = 1, controller = 2, optimizer = 3)");
  if (d->name == nullptr || *d->name == '\0' || d->create == nullptr || d->destroy == nullptr)
    throw RunError(where + ": the plugin descriptor has no name or no create/destroy function");

  LoadedPlugin plugin;
  plugin.info_.path = path;
  plugin.info_.kind = static_cast<PluginKind>(d->kind);
  plugin.info_.name = d->name;
  plugin.info_.version = d->version ? d->version : "";
  plugin.info_.description = d->description ? d->description : "";
  plugin.info_.api_version = d->api_version;
  plugin.descriptor_ = d;
  return plugin;
}

std::shared_ptr<const PluginFactory> LoadedPlugin::make_factory() const {
  char error[512] = {};
  void* raw = nullptr;
  try {  // TUNER_PLUGIN's create() throws nothing; a hand-written one might
    raw = descriptor_->create(error, sizeof error);
  } catch (...) {
    std::strncpy(error, "its create() threw an exception", sizeof error - 1);
  }
  if (raw == nullptr)
    throw RunError(info_.path.string() + ": " + to_string(info_.kind) + " plugin '" + info_.name +
                   "' failed to create its factory: " + (error[0] ? error : "no reason given"));
  // The library stays loaded (keep_loaded), so the deleter may run at any time, on any thread.
  std::shared_ptr<const PluginFactory> factory(
      static_cast<PluginFactory*>(raw), [destroy = descriptor_->destroy](const PluginFactory* f) {
        destroy(const_cast<PluginFactory*>(f));
      });
  return detail::guard_factory(std::move(factory), info_);
}

std::vector<fs::path> PluginRegistry::default_folders(const std::vector<fs::path>& plugin_dirs) {
  std::vector<fs::path> folders = plugin_dirs;
  if (const char* env = std::getenv("TUNER_PLUGIN_PATH")) {
    std::string paths = env;
    std::size_t start = 0;
    while (start <= paths.size()) {
      const std::size_t colon = paths.find(':', start);
      const std::string item =
          paths.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      if (!item.empty()) folders.emplace_back(item);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  // Beside the core library: <libdir>/libtuner-core.so -> <libdir>/tuner/plugins, the same in
  // the build and the install tree (also where libdir is lib/x86_64-linux-gnu), with no
  // environment variable.
  std::error_code ec;
  const fs::path core = fs::weakly_canonical(boost::dll::this_line_location(), ec);
  folders.push_back(core.parent_path() / "tuner" / "plugins");
  return folders;
}

PluginRegistry::PluginRegistry(std::vector<fs::path> folders)
    : plant_files_(std::make_shared<PlantFiles>()) {
  for (const fs::path& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
      warnings_.push_back(folder.string() + ": plugin folder does not exist");
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder, ec))
      if (entry.path().extension() == ".so") files.push_back(entry.path());
    std::sort(files.begin(), files.end());  // a stable order whatever the file system says
    detail::warn_if_writable_by_others(folder, files, warnings_);
    for (const fs::path& file : files) {
      try {
        LoadedPlugin plugin = LoadedPlugin::load(file);
        const auto same = std::find_if(plugins_.begin(), plugins_.end(), [&](const auto& p) {
          return p.info().kind == plugin.info().kind && p.info().name == plugin.info().name;
        });
        if (same != plugins_.end()) {
          warnings_.push_back(file.string() + ": " + to_string(plugin.info().kind) + " '" +
                              plugin.info().name + "' is also in " + same->info().path.string() +
                              ", which is used");
          continue;
        }
        plugins_.push_back(std::move(plugin));
      } catch (const RunError& e) {
        warnings_.push_back(e.what());
        rejected_.emplace_back(file, e.what());
      }
    }
  }
}

std::vector<std::string> PluginRegistry::names(PluginKind kind) const {
  std::vector<std::string> names;
  for (const auto& p : plugins_)
    if (p.info().kind == kind) names.push_back(p.info().name);
  return names;
}

struct PluginRegistry::PlantFiles {
  std::mutex mutex;
  std::map<std::string, std::pair<std::shared_ptr<const PlantFactory>, PluginInfo>> read;
};

void PluginRegistry::set_plant_card(fs::path card) { plant_card_ = std::move(card); }

const std::pair<std::shared_ptr<const PlantFactory>, PluginInfo>& PluginRegistry::plant_file(
    const std::string& name) const {
  const std::lock_guard<std::mutex> lock(plant_files_->mutex);
  const auto it = plant_files_->read.find(name);
  if (it != plant_files_->read.end()) return it->second;
  std::shared_ptr<const PlantFactory> factory = fmu::plant_file_factory(name, plant_card_);
  PluginInfo info;
  info.path = fs::absolute(name);
  info.kind = PluginKind::plant;
  info.name = name;
  info.version = "file";
  info.description = name.ends_with(".fmu") ? "FMI 2.0 FMU" : "linear state-space model";
  info.api_version = kApiVersion;
  return plant_files_->read.emplace(name, std::make_pair(std::move(factory), std::move(info)))
      .first->second;
}

const PluginInfo* PluginRegistry::find(PluginKind kind, const std::string& name) const {
  if (kind == PluginKind::plant && fmu::is_plant_file(name)) return &plant_file(name).second;
  for (const auto& p : plugins_)
    if (p.info().kind == kind && p.info().name == name) return &p.info();
  return nullptr;
}

std::shared_ptr<const PluginFactory> PluginRegistry::factory(PluginKind kind,
                                                             const std::string& name) const {
  for (const auto& p : plugins_)
    if (p.info().kind == kind && p.info().name == name) return p.make_factory();
  // A file named after the plugin that was refused: say why, rather than "unknown".
  for (const auto& [path, reason] : rejected_)
    if (path.stem().string() == "tuner-" + name || path.stem().string() == name)
      throw RunError(reason);
  std::string known;
  for (const auto& n : names(kind)) known += (known.empty() ? "" : ", ") + n;
  throw UsageError(std::string("unknown ") + to_string(kind) + " '" + name +
                   "' (installed: " + (known.empty() ? "none" : known) + ")");
}

namespace {
// make_factory() has checked the kind: the cast cannot fail.
template <class T>
std::shared_ptr<const T> as(const std::shared_ptr<const PluginFactory>& f) {
  return std::dynamic_pointer_cast<const T>(f);
}
}  // namespace

std::shared_ptr<const PlantFactory> PluginRegistry::plant(const std::string& name) const {
  if (fmu::is_plant_file(name)) return plant_file(name).first;
  return as<PlantFactory>(factory(PluginKind::plant, name));
}
std::shared_ptr<const ControllerFactory> PluginRegistry::controller(const std::string& name) const {
  return as<ControllerFactory>(factory(PluginKind::controller, name));
}
std::shared_ptr<const OptimizerFactory> PluginRegistry::optimizer(const std::string& name) const {
  return as<OptimizerFactory>(factory(PluginKind::optimizer, name));
}

std::shared_ptr<const Plant> make_plant(const std::shared_ptr<const PlantFactory>& factory,
                                        std::span<const double> values) {
  std::unique_ptr<Plant> plant = factory->create(values);
  if (!plant) throw RunError("the plant factory returned no plant");
  return plant;
}

}  // namespace tuner
