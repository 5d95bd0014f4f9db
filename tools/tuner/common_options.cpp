#include "common_options.hpp"

#include <algorithm>
#include <iostream>
#include <optional>

#include "cli_text.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/version.hpp"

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

void print_registry_warnings(const PluginRegistry& registry) {
  for (const auto& w : registry.warnings())
    if (w.find("plugin folder does not exist") == std::string::npos)
      std::cerr << "tuner: warning: " << w << '\n';
}

namespace {

// The value given on the command line for an option that takes one, if any (while --help is
// handled CLI11 has read the values but not yet stored them).
std::optional<std::string> given_value(const CLI::App& app, const std::string& option) {
  const CLI::Option* o = app.get_option_no_throw(option);
  if (o == nullptr || o->results().empty()) return std::nullopt;
  return o->results().back();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// For --help: the plugins actually found (in the --plugin-dir folders given too) in the
// descriptions of --plant, --controller and --optimizer, and the chosen optimizer's population
// and iterations as the defaults of --population and --iterations.
void describe_found_plugins(CLI::App& app) {
  std::vector<std::filesystem::path> dirs;
  if (const CLI::Option* o = app.get_option_no_throw("--plugin-dir"))
    for (const auto& d : o->results()) dirs.emplace_back(d);
  const PluginRegistry registry(PluginRegistry::default_folders(dirs));
  const auto append_found = [&](const std::string& option, PluginKind kind) {
    if (CLI::Option* o = app.get_option_no_throw(option))
      o->description(o->get_description() + " (found: " + joined(registry.names(kind)) + ")");
  };
  append_found("--plant", PluginKind::plant);
  append_found("--controller", PluginKind::controller);
  append_found("--optimizer", PluginKind::optimizer);
  CLI::Option* population = app.get_option_no_throw("--population");
  CLI::Option* iterations = app.get_option_no_throw("--iterations");
  const CLI::Option* optimizer = app.get_option_no_throw("--optimizer");
  if (population == nullptr || iterations == nullptr || optimizer == nullptr) return;
  const std::string name = given_value(app, "--optimizer").value_or(optimizer->get_default_str());
  try {
    const auto factory = registry.optimizer(name);
    population->default_str(std::to_string(factory->default_population()))
        ->description("particles or nests (the default is " + name + "'s)");
    iterations->default_str(std::to_string(factory->default_iterations()))
        ->description("optimizer iterations T (the default is " + name + "'s)");
  } catch (const std::exception&) {  // an optimizer not found: the run will say so
  }
}

}  // namespace

bool parse_command_line(CLI::App& app, std::vector<std::string> args) {
  app.set_version_flag("--version", std::string("tuner ") + kToolVersion + " (engine API " +
                                        std::to_string(kApiVersion) + ")");
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed vector
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp&) {
    describe_found_plugins(app);
    std::cout << wrap_help(app.help());
    return false;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << '\n';
    return false;
  } catch (const CLI::ParseError& e) {
    throw UsageError(parse_error_message(e));
  }
  return true;
}

}  // namespace tuner::app
