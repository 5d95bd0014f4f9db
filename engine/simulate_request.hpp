#pragma once
// The simulate request, typed: every option of `tuner simulate` resolved from the values given
// (the command line, Python's keywords, a config object), each default inline, each value
// checked where it can be without the plugins. What needs them (the gains against the
// controller's parameters, the report's scenario, the plugin folders and the plant card on
// disk) is checked by the run. validate_simulate() lists every problem of a store, each naming
// its value and where it came from; resolve_simulate_request() throws the first of them, in the
// same order, so the command's one-line errors are those of the list's first line.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "problem_builder.hpp"
#include "request_options.hpp"
#include "request_steps.hpp"
#include "request_values.hpp"

namespace tuner::app {

struct SimulateRequest {
  std::vector<Given> plugin_dirs;  // as given: the run checks each folder, naming it
  std::optional<Given> plant_card;
  std::string plant = kDefaultPlant;
  std::string controller = kDefaultSimulateController;
  std::vector<Setting> settings;             // --set, then --duration, --dt, --theta0
  std::optional<std::vector<double>> gains;  // none: the controller's defaults
  std::string gains_where = "--gains";
  std::string scenario = "step";
  std::string scenario_where;  // empty: not given (with --from-report: the report's first)
  // A tune report whose plant, controller, settings, scenario and best gains are simulated.
  std::optional<std::string> from_report;
  std::string trajectory_path = "tuner-trajectory.csv";
  std::string summary_path = "tuner-summary.json";
};

// Every problem of `given` as a simulate request, in option order; empty when it resolves.
std::vector<std::string> validate_simulate(const RequestValues& given);

// The typed request; throws the first problem validate_simulate() lists, or with
// Problems::every all of them, one per line (UsageError).
SimulateRequest resolve_simulate_request(const RequestValues& given,
                                         Problems problems = Problems::first);

// The request in the config schema (the long options as keys). simulate_request_from_json
// (to_json(r)) resolves to r again (each value's where then names the config).
nlohmann::json to_json(const SimulateRequest& request);
// A config object read as a config file is (`where` names it in errors), resolved.
SimulateRequest simulate_request_from_json(const nlohmann::json& doc, const std::string& where);

}  // namespace tuner::app
