#include "common_options.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli_text.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/registry.hpp"
#include "tuner/version.hpp"

namespace tuner::app {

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
