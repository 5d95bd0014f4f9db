#pragma once
// From what the user typed to an EvaluationProblem: plugins, plant values, scenarios.
#include <string>
#include <vector>

#include "tuner/evaluator.hpp"
#include "tuner/free_gains.hpp"
#include "tuner/problem_description.hpp"
#include "tuner/registry.hpp"

namespace tuner::app {

// One `key=value` the user gave, and where ("--set M=5", "config file a.json: set.M").
struct Setting {
  std::string key;
  double value = 0.0;
  std::string where;
};

// Keys a Setting may name besides the plant's parameters: the scenario's times and reference,
// and <state name>0 for each state's initial value ("model.<plant parameter>" sets the
// controller's model instead of the simulated plant).
std::vector<std::string> scenario_setting_keys(const PlantShape& shape);

struct ProblemSpec {
  std::string plant = "twsb";
  std::string controller;
  std::vector<std::string> scenarios{"step"};  // built-in names or .json files
  std::vector<Setting> settings;
  Objective objective;
  // Plant uncertainty: parameter sets (plant_variations.hpp), each applied over the scenario's
  // plant values and --set. Empty: one case per scenario; else one per scenario and set,
  // scenario-major (case j is scenario j / sets, set j % sets), each keeping its scenario's name.
  std::vector<std::vector<Setting>> variations;
};

struct Problem {
  PluginIdentity plant, controller;  // the plugins the factories came from
  std::shared_ptr<const PlantFactory> plant_factory;
  std::shared_ptr<const ControllerFactory> controller_factory;
  PlantShape shape;                     // the plant's, checked
  ParameterList controller_parameters;  // the controller's for this model (parameters_for_model)
  EvaluationProblem evaluation;         // with the controller's full parameter vector
  std::vector<double> model_values;     // the controller model's plant parameters
  // Per case, in the order of evaluation.cases: every plant parameter as simulated (the plant's
  // defaults, then the scenario's plant values, then --set), in the plant's parameter order.
  std::vector<std::vector<double>> plant_values;
};

// Throws UsageError naming the bad value and its source.
Problem build_problem(const PluginRegistry& registry, const ProblemSpec& spec);

// The problem a description recorded (a checkpoint's), from the plugins of `registry`:
// build_evaluation_problem's plants, with the controller's full parameter vector, and the
// controller's parameters for the recorded model. Its errors propagate (RunError).
Problem problem_from_description(const PluginRegistry& registry,
                                 const ProblemDescription& description);

// The plain-data description of `problem` searched over `gains` (free parameters, scales, fixed
// values, pinned rows), from which any process builds the same evaluation problem.
ProblemDescription describe(const Problem& problem, const FreeGainMap& gains);

}  // namespace tuner::app
