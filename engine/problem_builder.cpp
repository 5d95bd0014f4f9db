#include "problem_builder.hpp"

#include <algorithm>
#include <cmath>

#include "scenario_file.hpp"
#include "tuner/error.hpp"
#include "tuner/format.hpp"
#include "tuner/option_table.hpp"

namespace tuner::app {

std::vector<std::string> scenario_setting_keys(const PlantShape& shape) {
  std::vector<std::string> keys{"duration", "dt", "amplitude", "omega", "phase", "offset", "start"};
  for (const Quantity& q : shape.states) keys.push_back(q.name + "0");
  return keys;
}

namespace {

bool is_scenario_key(const std::string& key, const PlantShape& shape) {
  for (const auto& k : scenario_setting_keys(shape))
    if (k == key) return true;
  return false;
}

void apply_scenario_setting(Scenario& s, const Setting& set, const PlantShape& shape) {
  const std::string& k = set.key;
  const double v = set.value;
  if (k == "duration")
    s.duration = v;
  else if (k == "dt")
    s.dt = v;
  else if (k == "amplitude")
    s.reference.amplitude = v;
  else if (k == "omega")
    s.reference.omega = v;
  else if (k == "phase")
    s.reference.phase = v;
  else if (k == "offset")
    s.reference.offset = v;
  else if (k == "start")
    s.reference.start = v;
  else
    for (std::size_t i = 0; i < shape.size(); ++i)
      if (k == shape.states[i].name + "0") s.initial[i] = v;
}

// Plant values: the plugin's defaults, then `layers` in order, each value checked against the
// plant's range with the source that set it.
std::vector<double> plant_values(const ParameterList& params,
                                 const std::vector<std::vector<Setting>>& layers) {
  std::vector<double> values = default_values(params);
  for (const auto& layer : layers)
    for (const Setting& set : layer) {
      const auto index = find_parameter(params, set.key);
      if (!index)
        throw UsageError(set.where + ": the plant has no parameter '" + set.key +
                         "' (plant: " + parameter_names(params) + ")");
      const ParameterSpec& p = params[*index];
      if (!std::isfinite(set.value) || set.value < p.lower || set.value > p.upper)
        throw UsageError(set.where + ": " + out_of_range_message(p, set.value));
      values[*index] = set.value;
    }
  return values;
}

// `settings` over the scenario's own plant values: the scenario as it is run.
void merge_overrides(Scenario& scenario, const std::vector<Setting>& settings) {
  auto& own = scenario.plant_overrides;
  for (const Setting& set : settings) {
    const auto it = std::ranges::find(own, set.key, &std::pair<std::string, double>::first);
    if (it != own.end())
      it->second = set.value;
    else
      own.emplace_back(set.key, set.value);
  }
}

std::string known_setting_keys(const ParameterList& params, const PlantShape& shape) {
  std::string keys = parameter_names(params);
  for (const auto& k : scenario_setting_keys(shape)) keys += ", " + k;
  return keys + ", model.<plant parameter>";
}

// A plant whose shape() disagrees with its factory's in size would read past its state.
void check_created_shape(const Plant& plant, const PlantShape& shape) {
  const std::size_t n = plant.shape().size();
  if (n != shape.size())
    throw RunError("the plant's shape() has " + std::to_string(n) +
                   " states, its factory's shape() " + std::to_string(shape.size()));
}

// A controller factory that makes nothing even from its own defaults is a broken plugin: refused
// before any work (exit 3, naming the file) rather than failing every episode. A law that throws
// for its defaults is left to the episodes, which report the message per candidate.
void refuse_a_factory_that_makes_nothing(const PluginRegistry& registry, const std::string& name,
                                         const Problem& problem) {
  const ControllerSetup probe{problem.evaluation.model.get(),
                              problem.evaluation.cases.front().scenario.dt, &problem.shape};
  bool made = true;
  try {
    made = problem.controller_factory->create(default_values(problem.controller_parameters),
                                              probe) != nullptr;
  } catch (...) {  // whatever it is, the episodes will report it
  }
  if (made) return;
  std::string file = "?";
  for (const auto& p : registry.plugins())
    if (p.info().kind == PluginKind::controller && p.info().name == name) file = p.info().path;
  throw RunError(file + ": controller '" + name +
                 "' made no controller from its default parameters (its create() returned null)");
}

}  // namespace

Problem build_problem(const PluginRegistry& registry, const ProblemSpec& spec) {
  Problem out;
  out.plant_factory = registry.plant(spec.plant);
  out.controller_factory = registry.controller(spec.controller);
  out.plant = plugin_identity(*registry.find(PluginKind::plant, spec.plant));
  out.controller = plugin_identity(*registry.find(PluginKind::controller, spec.controller));
  out.evaluation.plant_plugin = plugin_label(*registry.find(PluginKind::plant, spec.plant));
  out.evaluation.controller_plugin =
      plugin_label(*registry.find(PluginKind::controller, spec.controller));
  out.shape = out.plant_factory->shape();
  // Once, before anything else is asked of the shape: a controller that cannot drive this plant
  // says so in one line.
  out.controller_factory->check_plant(out.shape);
  const ParameterList plant_params = out.plant_factory->parameters();

  std::vector<Setting> plant_settings, model_settings, scenario_settings;
  for (const Setting& set : spec.settings) {
    if (set.key.starts_with("model.")) {
      model_settings.push_back({set.key.substr(6), set.value, set.where});
    } else if (is_scenario_key(set.key, out.shape)) {
      scenario_settings.push_back(set);
    } else if (find_parameter(plant_params, set.key)) {
      plant_settings.push_back(set);
    } else {
      throw UsageError(set.where + ": unknown parameter '" + set.key +
                       "' (known: " + known_setting_keys(plant_params, out.shape) + ")");
    }
  }

  out.model_values = plant_values(plant_params, {model_settings});
  out.evaluation.model = make_plant(out.plant_factory, out.model_values);
  check_created_shape(*out.evaluation.model, out.shape);
  // Once, from the controller's model: defaults that depend on the dynamics (state-feedback's
  // LQR-derived gain) and a one-line refusal of a model no input can stabilize (lqr).
  out.controller_parameters = out.controller_factory->parameters_for_model(*out.evaluation.model);
  out.evaluation.controller = out.controller_factory;
  out.evaluation.objective = spec.objective;

  if (spec.scenarios.empty()) throw UsageError("no scenario given");
  for (const std::string& name : spec.scenarios) {
    Scenario scenario = resolve_scenario(name, out.shape, spec.plant);
    const std::string where =
        scenario.source == "built-in" ? "scenario '" + scenario.name + "'" : scenario.source;
    // The scenario as given, then with every setting applied at once: whether --duration and
    // --dt fit together does not depend on which came first, and a refusal names the settings.
    validate(scenario, where);
    fit_to_plant(scenario, out.shape, where);  // the initial state's size, before settings
    std::string settings_where;
    for (const Setting& set : scenario_settings) {
      apply_scenario_setting(scenario, set, out.shape);
      settings_where += (settings_where.empty() ? "" : ", ") + set.where;
    }
    if (!scenario_settings.empty()) validate(scenario, settings_where);
    for (const auto& c : out.evaluation.cases)
      if (c.scenario.name == scenario.name)
        throw UsageError("scenario '" + scenario.name + "' is given twice");
    std::vector<Setting> overrides;
    for (const auto& [key, value] : scenario.plant_overrides)
      overrides.push_back({key, value, where + ": plant"});
    // The scenario as run: its plant values are its own with --set's over them, so that the
    // report's copy of it (a scenario file) simulates the same plant.
    merge_overrides(scenario, plant_settings);
    const std::vector<std::vector<Setting>> sets =
        spec.variations.empty() ? std::vector<std::vector<Setting>>{{}} : spec.variations;
    for (const std::vector<Setting>& set : sets) {
      Scenario varied = scenario;
      merge_overrides(varied, set);
      const std::vector<double> values =
          plant_values(plant_params, {overrides, plant_settings, set});
      // The terminal limit is a plant parameter (a scenario, --set or --vary may change it).
      if (out.shape.terminal) {
        const auto at = find_parameter(plant_params, out.shape.terminal->limit_parameter);
        if (!at)
          throw UsageError(
              "plant '" + spec.plant + "': its terminal condition names the parameter '" +
              out.shape.terminal->limit_parameter +
              "', which it does not have (it has: " + parameter_names(plant_params) + ")");
        varied.terminal_limit = values[*at];
      }
      // The terminal windows, from the same values: a refusal names the plant and the values'
      // source, the bound's parameter and the rule.
      std::vector<std::string> names;
      for (const ParameterSpec& p : plant_params) names.push_back(p.name);
      varied.terminal_bounds = terminal_bounds(
          out.shape, names, values,
          "plant '" + spec.plant + "' in " + where + (plant_settings.empty() ? "" : " with --set"));
      fit_to_plant(varied, out.shape,
                   scenario_settings.empty() ? where : where + " with " + settings_where);
      out.evaluation.cases.push_back({varied, make_plant(out.plant_factory, values)});
      check_created_shape(*out.evaluation.cases.back().plant, out.shape);
      out.plant_values.push_back(values);
    }
  }
  refuse_a_factory_that_makes_nothing(registry, spec.controller, out);
  return out;
}

Problem problem_from_description(const PluginRegistry& registry, const ProblemDescription& d) {
  Problem out;
  // First: it refuses plugins other than the recorded ones, naming them.
  out.evaluation = build_evaluation_problem(registry, d);
  out.plant = d.plant;
  out.controller = d.controller;
  out.plant_factory = registry.plant(d.plant.name);
  out.controller_factory = registry.controller(d.controller.name);
  out.evaluation.controller = out.controller_factory;  // the full parameter vector
  out.shape = out.plant_factory->shape();
  out.controller_parameters = out.controller_factory->parameters_for_model(*out.evaluation.model);
  out.model_values = d.model_values;
  for (const ProblemDescription::Case& c : d.cases) out.plant_values.push_back(c.plant_values);
  return out;
}

ProblemDescription describe(const Problem& problem, const FreeGainMap& gains) {
  ProblemDescription d;
  d.plant = problem.plant;
  d.controller = problem.controller;
  d.model_values = problem.model_values;
  for (std::size_t j = 0; j < problem.evaluation.cases.size(); ++j)
    d.cases.push_back({problem.evaluation.cases[j].scenario, problem.plant_values[j]});
  d.gains = gains.layout();
  d.objective = problem.evaluation.objective;
  return d;
}

}  // namespace tuner::app
