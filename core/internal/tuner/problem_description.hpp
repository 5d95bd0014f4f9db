#pragma once
// A plain-data description of a tuning problem: everything any process needs to build the same
// EvaluationProblem, and nothing that only one process can hold (no plugin object, no pointer).
// The CLI builds it once from what the user typed; a checkpoint records it; a distributed
// evaluator sends it to its workers, which build their local problem with
// build_evaluation_problem() from the plugins they loaded.
//
// Its JSON form keeps every double exactly (nlohmann's shortest round-trip form; infinities and
// NaN as the strings "inf", "-inf", "nan"), so every process simulates the same episodes.
// nlohmann_json is not in libtuner-core's interface: a program that includes this header links
// nlohmann_json::nlohmann_json itself.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tuner/evaluator.hpp"
#include "tuner/export.hpp"
#include "tuner/free_gains.hpp"
#include "tuner/objective.hpp"
#include "tuner/plugin.hpp"
#include "tuner/registry.hpp"
#include "tuner/scenario.hpp"

namespace tuner {

// A plugin as every process must have loaded it.
struct PluginIdentity {
  PluginKind kind = PluginKind::plant;
  std::string name;
  std::string version;
  std::uint32_t api_version = 0;
};

struct ProblemDescription {
  PluginIdentity plant, controller;  // what every process must load
  // The controller's model of the plant: every plant parameter, in the plant's order.
  std::vector<double> model_values;
  struct Case {
    Scenario scenario;                 // as run: settings applied, terminal limit set
    std::vector<double> plant_values;  // every plant parameter as this scenario simulates it
  };
  std::vector<Case> cases;  // in evaluation order
  // The controller's parameters, which are searched and on which scale, the fixed values and the
  // pinned warm-start rows: what makes the free-gains expansion identical in every process.
  FreeGainLayout gains;
  Objective objective;  // cost terms, constraints, aggregate
  // Evaluate lane groups where the plugins offer lanes (EvaluationProblem::lanes): part of the
  // problem, since a lane's result agrees with the scalar one only to rounding.
  bool lanes = false;
};

// The identity of a plugin the registry loaded, and its JSON form (kind, name, version,
// api_version), as the description holds it.
TUNER_CORE_EXPORT PluginIdentity plugin_identity(const PluginInfo& info);
TUNER_CORE_EXPORT nlohmann::json to_json(const PluginIdentity& plugin);

TUNER_CORE_EXPORT nlohmann::json to_json(const ProblemDescription& description);
// Throws UsageError "WHERE: KEY: what is wrong" naming the first bad key (a dotted path such as
// "cases[1].scenario.dt") for a value that is missing, of the wrong type or out of its domain.
TUNER_CORE_EXPORT ProblemDescription problem_description_from_json(const nlohmann::json& doc,
                                                                   const std::string& where);

// Loads nothing: finds the plant and the controller in `registry`, checks their name, version
// and API version against the description (RunError naming the plugin otherwise, or naming the
// plugin missing), and builds the local problem: the model, one plant per case, and the
// controller factory over the free gains (restrict_to_free). Throws RunError for a description
// that does not fit the plugins (a plant value count or state size other than the plant's).
TUNER_CORE_EXPORT EvaluationProblem build_evaluation_problem(const PluginRegistry& registry,
                                                             const ProblemDescription& description);

}  // namespace tuner
