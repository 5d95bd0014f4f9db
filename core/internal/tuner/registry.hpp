#pragma once
// Finding and loading plugins with Boost.DLL.
//
// Folders are searched in this order, the first plugin of a kind and name winning:
// --plugin-dir folders, then $TUNER_PLUGIN_PATH (colon-separated), then the plugin folder of the
// core library (<prefix>/lib/tuner/plugins for <prefix>/lib/libtuner-core.so, in the build and
// install trees). A file that cannot be used (not a shared object, no entry point, another API
// version, an unknown kind) is skipped with a warning that names it; asking for it by name then
// fails with that reason. A second plugin of the same kind and name is skipped with a warning
// naming both files. A factory that throws or returns nothing is found only when it is created
// (RunError naming the file): `tuner plugins` prints it under the plugin, `tuner` refuses to
// start when it is the plugin asked for.
//
// A library once loaded is never unloaded (until the process exits), so the registry, its
// factories and the objects made from them may be destroyed in any order, and whatever a plugin
// hands out (an exception, a type_info, a string) stays valid. Every factory the registry hands
// out is guarded (core/src/plugin_boundary.hpp): an exception from a plugin's parameters(), a
// plant's or optimizer's create(), the optimizer factory's defaults and every Optimizer member
// reaches the caller as UsageError (for a UsageError) or RunError (anything else) whose one line
// names the plugin's kind, name and file and its message.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tuner/controller.hpp"
#include "tuner/export.hpp"
#include "tuner/optimizer.hpp"
#include "tuner/plant.hpp"
#include "tuner/plugin.hpp"

namespace tuner {

TUNER_CORE_EXPORT const char* to_string(PluginKind kind);

struct PluginInfo {
  std::filesystem::path path;
  PluginKind kind = PluginKind::plant;
  std::string name;
  std::string version;
  std::string description;
  std::uint32_t api_version = 0;
};

// How messages name a plugin: "plant 'twsb' (/usr/lib/tuner/plugins/tuner-twsb.so)".
TUNER_CORE_EXPORT std::string plugin_label(const PluginInfo& info);

// One loaded shared object and its descriptor. Copies share the library.
class TUNER_CORE_EXPORT LoadedPlugin {
 public:
  // Loads `path` and checks its descriptor; throws RunError naming the file and the reason
  // (not a shared object, no entry point, another API version, an unknown kind).
  static LoadedPlugin load(const std::filesystem::path& path);

  const PluginInfo& info() const { return info_; }
  // A new, guarded factory from the plugin, of the plugin's kind. Throws RunError if the plugin's
  // create() fails or makes a factory of another kind.
  std::shared_ptr<const PluginFactory> make_factory() const;

 private:
  PluginInfo info_;
  const tuner_plugin_descriptor* descriptor_ = nullptr;  // in a library that stays loaded
};

class TUNER_CORE_EXPORT PluginRegistry {
 public:
  explicit PluginRegistry(std::vector<std::filesystem::path> folders);

  // --plugin-dir folders, then $TUNER_PLUGIN_PATH, then the folder of the core library.
  static std::vector<std::filesystem::path> default_folders(
      const std::vector<std::filesystem::path>& plugin_dirs);

  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }
  // Files skipped, each "path: reason", and duplicate names.
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Factories by name; throw UsageError listing the names of that kind that exist. A plant name
  // ending in .fmu or .json is a file: an FMI 2.0 FMU or a linear model (docs/fmu.md), read once
  // and kept, so every call for it shares one factory (and one unpacked FMU).
  std::shared_ptr<const PlantFactory> plant(const std::string& name) const;
  std::shared_ptr<const ControllerFactory> controller(const std::string& name) const;
  std::shared_ptr<const OptimizerFactory> optimizer(const std::string& name) const;

  std::vector<std::string> names(PluginKind kind) const;
  // The plugin the factories of that kind and name come from (the first one found); null if none.
  // For a plant file: its description (path, name = the file as given); throws as plant() does.
  const PluginInfo* find(PluginKind kind, const std::string& name) const;

  // The plant card (--plant-card) for an FMU given as --plant; without one the card beside the
  // FMU (model.fmu.json) if there is one.
  void set_plant_card(std::filesystem::path card);

 private:
  struct PlantFiles;  // the plant files read so far (core/src/registry.cpp)
  const std::pair<std::shared_ptr<const PlantFactory>, PluginInfo>& plant_file(
      const std::string& name) const;
  std::shared_ptr<PlantFiles> plant_files_;
  std::optional<std::filesystem::path> plant_card_;
  std::shared_ptr<const PluginFactory> factory(PluginKind kind, const std::string& name) const;
  std::vector<LoadedPlugin> plugins_;
  std::vector<std::string> warnings_;
  std::vector<std::pair<std::filesystem::path, std::string>> rejected_;
};

// A plant made by a factory (RunError if it makes none), shared read-only by the episodes.
TUNER_CORE_EXPORT std::shared_ptr<const Plant> make_plant(
    const std::shared_ptr<const PlantFactory>& factory, std::span<const double> values);

}  // namespace tuner
