#include "registry_setup.hpp"

#include <filesystem>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

PluginRegistry make_registry(const RequestValues& request, const std::vector<Given>& more_dirs) {
  std::vector<std::filesystem::path> dirs;
  std::vector<Given> given = request.list("plugin-dir");
  given.insert(given.end(), more_dirs.begin(), more_dirs.end());
  for (const Given& d : given) {
    std::error_code ec;
    if (!std::filesystem::is_directory(d.text, ec))
      throw UsageError(d.where + ": '" + d.text + "' is not a folder");
    dirs.emplace_back(d.text);
  }
  PluginRegistry registry(PluginRegistry::default_folders(dirs));
  if (const auto card = request.scalar("plant-card")) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(card->text, ec))
      throw UsageError(card->where + ": '" + card->text + "' is not a file");
    registry.set_plant_card(card->text);
  }
  return registry;
}

std::vector<Setting> problem_settings(const RequestValues& request) {
  std::vector<Setting> settings;
  for (const NamedNumber& n : named_numbers(request.list("set")))
    settings.push_back({n.name, n.value, n.where});
  for (const char* key : {"duration", "dt", "theta0"})
    if (const auto v = request.scalar(key))
      settings.push_back({key, parse_number(v->text, v->where), v->where});
  return settings;
}

void print_registry_warnings(const PluginRegistry& registry, std::ostream* err) {
  if (err == nullptr) return;
  for (const auto& w : registry.warnings())
    if (w.find("plugin folder does not exist") == std::string::npos)
      *err << "tuner: warning: " << w << '\n';
}

}  // namespace tuner::app
