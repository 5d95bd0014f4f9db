#include "registry_setup.hpp"

#include <filesystem>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

PluginRegistry make_registry(const RequestValues& request, const std::vector<Given>& more_dirs) {
  return make_registry(request.list("plugin-dir"), request.scalar("plant-card"), more_dirs);
}

PluginRegistry make_registry(const std::vector<Given>& plugin_dirs,
                             const std::optional<Given>& plant_card,
                             const std::vector<Given>& more_dirs) {
  std::vector<std::filesystem::path> dirs;
  std::vector<Given> given = plugin_dirs;
  given.insert(given.end(), more_dirs.begin(), more_dirs.end());
  for (const Given& d : given) {
    std::error_code ec;
    if (!std::filesystem::is_directory(d.text, ec))
      throw UsageError(d.where + ": '" + d.text + "' is not a folder");
    dirs.emplace_back(d.text);
  }
  PluginRegistry registry(PluginRegistry::default_folders(dirs));
  if (plant_card) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(plant_card->text, ec))
      throw UsageError(plant_card->where + ": '" + plant_card->text + "' is not a file");
    registry.set_plant_card(plant_card->text);
  }
  return registry;
}

std::vector<Setting> problem_settings(const RequestValues& request) {
  std::vector<Setting> settings = set_settings(request);
  for (const char* key : kSettingShorthands)
    if (std::optional<Setting> s = shorthand_setting(request, key)) settings.push_back(*s);
  return settings;
}

std::vector<Setting> set_settings(const RequestValues& request) {
  std::vector<Setting> settings;
  for (const NamedNumber& n : named_numbers(request.list("set")))
    settings.push_back({n.name, n.value, n.where});
  return settings;
}

std::optional<Setting> shorthand_setting(const RequestValues& request, const char* key) {
  const auto v = request.scalar(key);
  if (!v) return std::nullopt;
  return Setting{key, parse_number(v->text, v->where), v->where};
}

void print_registry_warnings(const PluginRegistry& registry, std::ostream* err) {
  if (err == nullptr) return;
  for (const auto& w : registry.warnings())
    if (w.find("plugin folder does not exist") == std::string::npos)
      *err << "tuner: warning: " << w << '\n';
}

}  // namespace tuner::app
