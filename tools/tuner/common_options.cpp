#include "common_options.hpp"

#include <algorithm>
#include <iostream>

#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

void add_problem_options(CLI::App& app, Request& request, const std::string& default_controller) {
  request.add_list(app, "plugin-dir", "also load plugins from DIR (searched first)");
  request.add_scalar(app, "plant", "plant plugin", "twsb");
  request.add_scalar(app, "controller", "controller plugin", default_controller);
  request.add_list(app, "set",
                   "KEY=VALUE: a plant parameter (M=10), a scenario parameter (duration=5, "
                   "theta0=0.1, amplitude=2) or the controller's model (model.M=10)");
  request.add_scalar(app, "duration", "episode duration in s (the scenario's: 10)");
  request.add_scalar(app, "dt", "integration and control step in s (the scenario's: 0.001)");
  request.add_scalar(app, "theta0", "initial tilt in rad (0)");
}

PluginRegistry make_registry(const Request& request) {
  std::vector<std::filesystem::path> dirs;
  for (const Given& d : request.list("plugin-dir")) {
    std::error_code ec;
    if (!std::filesystem::is_directory(d.text, ec))
      throw UsageError(d.where + ": '" + d.text + "' is not a folder");
    dirs.emplace_back(d.text);
  }
  PluginRegistry registry(PluginRegistry::default_folders(dirs));
  return registry;
}

std::vector<Setting> problem_settings(const Request& request) {
  std::vector<Setting> settings;
  for (const NamedNumber& n : named_numbers(request.list("set")))
    settings.push_back({n.name, n.value, n.where});
  for (const char* key : {"duration", "dt", "theta0"})
    if (const auto v = request.scalar(key))
      settings.push_back({key, parse_number(v->text, v->where), v->where});
  return settings;
}

void print_registry_warnings(const PluginRegistry& registry) {
  for (const auto& w : registry.warnings())
    if (w.find("plugin folder does not exist") == std::string::npos)
      std::cerr << "tuner: warning: " << w << '\n';
}

bool parse_command_line(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return false;
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  return true;
}

}  // namespace tuner::app
