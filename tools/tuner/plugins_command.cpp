// tuner plugins: what is installed, with parameters.
#include <iomanip>
#include <iostream>
#include <optional>

#include "cli_binding.hpp"
#include "commands.hpp"
#include "common_options.hpp"
#include "plugins_listing.hpp"
#include "registry_setup.hpp"
#include "report.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"

namespace tuner::app {

namespace {

// One line per part of a plant's shape, for a person.
void print_shape(const PlantShape& shape) {
  const auto quantity = [](const Quantity& q) {
    return q.name + (q.unit.empty() ? "" : " [" + q.unit + "]");
  };
  std::string states;
  for (const Quantity& q : shape.states) states += (states.empty() ? "" : ", ") + quantity(q);
  std::cout << "    states (" << shape.size() << "): " << states
            << "\n    input: " << quantity(shape.input)
            << (shape.input_limit_parameter.empty()
                    ? ""
                    : " (limit " + shape.input_limit_parameter + ")")
            << "; tracks " << shape.states[shape.tracked_state].name;
  if (shape.terminal)
    std::cout << "; " << shape.terminal->what << " at |" << shape.states[shape.terminal->state].name
              << "| >= " << shape.terminal->limit_parameter;
  for (const TerminalWindow& w : shape.terminal_windows) {
    const std::string& state = shape.states[w.state].name;
    std::cout << "; " << w.what << " at ";
    if (!w.lower_parameter.empty()) std::cout << state << " <= " << w.lower_parameter;
    if (!w.lower_parameter.empty() && !w.upper_parameter.empty()) std::cout << " or ";
    if (!w.upper_parameter.empty()) std::cout << state << " >= " << w.upper_parameter;
  }
  if (shape.default_step != 1.0) std::cout << "; default step " << shape.default_step;
  std::string scenarios;
  for (const Scenario& s : generic_scenarios())
    scenarios += (scenarios.empty() ? "" : ", ") + s.name;
  for (const PlantScenario& s : shape.scenarios) scenarios += ", " + s.name;
  std::cout << "\n    scenarios: " << scenarios << '\n';
}

// One line per parameter: name, default, range or search box, scale, unit, description.
void print_parameters(const ParameterList& params, const char* range_label) {
  for (const auto& q : params)
    std::cout << "    " << std::left << std::setw(14) << q.name << std::setw(10)
              << format_number(q.default_value) << range_label << " [" << format_number(q.lower)
              << ", " << format_number(q.upper) << "] "
              << (q.scale == ParameterScale::log ? "log  " : "")
              << (q.unit.empty() ? "" : q.unit + "  ") << q.description << '\n';
}

int plugins_command(std::vector<std::string> args) {
  CLI::App app{"List the plugins the engine finds, with their parameters.", "tuner plugins"};
  const CliBinding binding(app, plugins_options());
  if (!parse_command_line(app, std::move(args))) return 0;
  const RequestValues request = binding.given();
  const PluginRegistry registry = make_registry(request);
  if (const auto plant = request.scalar("plant"); plant && !request.flag("json")) {
    // One plant, what the engine found in it: for a file, what the model and its card give.
    const auto factory = registry.plant(plant->text);
    const PluginInfo* info = registry.find(PluginKind::plant, plant->text);
    std::cout << "plant " << plant->text << ": " << info->description << "\n    "
              << info->path.string() << '\n';
    print_shape(factory->shape());
    print_parameters(factory->parameters(), "range");
    return 0;
  }

  if (request.flag("json")) {
    write_json(std::cout, plugins_listing(registry));
    return 0;
  }
  print_registry_warnings(registry, &std::cerr);
  for (PluginKind kind : {PluginKind::plant, PluginKind::controller, PluginKind::optimizer}) {
    std::cout << to_string(kind) << "s:\n";
    for (const auto& p : registry.plugins()) {
      if (p.info().kind != kind) continue;
      std::cout << "  " << p.info().name << ' ' << p.info().version << " (API "
                << p.info().api_version << "): " << p.info().description << "\n    "
                << p.info().path.string() << '\n';
      std::string extra;
      ParameterList params;
      std::optional<PlantShape> shape;
      try {
        params = plugin_parameters(p, &extra, &shape);
      } catch (const std::exception& e) {
        std::cout << "    error: " << e.what() << '\n';
        continue;
      }
      if (shape) print_shape(*shape);
      if (!extra.empty()) std::cout << "    defaults: " << extra << '\n';
      print_parameters(params, kind == PluginKind::controller ? "search" : "range");
    }
  }
  return 0;
}

}  // namespace

int run_plugins(std::vector<std::string> args) { return plugins_command(std::move(args)); }

}  // namespace tuner::app
