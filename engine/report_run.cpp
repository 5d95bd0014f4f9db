#include "report_run.hpp"

#include <filesystem>

#include "margin_constraints.hpp"
#include "registry_setup.hpp"
#include "report.hpp"
#include "report_file.hpp"
#include "tuner/error.hpp"

namespace tuner::app {

namespace {

using nlohmann::json;

const json& field(const json& parent, const char* key, json::value_t type,
                  const std::string& where) {
  const auto it = parent.find(key);
  if (it == parent.end()) throw UsageError(where + " has no \"" + key + "\": not a tune report");
  if (it->type() != type)
    throw UsageError(where + "." + key + " is a " + it->type_name() + ", not a report's " +
                     json(type).type_name());
  return *it;
}

std::vector<std::string> strings(const json& array, const std::string& where) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < array.size(); ++i) {
    if (!array[i].is_string())
      throw UsageError(where + "[" + std::to_string(i) + "] is not a string");
    out.push_back(array[i].get<std::string>());
  }
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

ReportRun read_report_run(const std::string& path) {
  ReportRun run;
  run.what = "--from-report '" + path + "'";
  run.doc = read_report(path, run.what,
                        {"command", "config", "scenarios", "plant_values", "result.best"});
  const json& doc = run.doc;
  if (!doc.is_object() || doc.value("command", json()) != "tune")
    throw UsageError(run.what + ": not a tuner tune report (no \"command\": \"tune\")");
  const json& config = field(doc, "config", json::value_t::object, run.what);
  // The problem options as the command line would give them, parsed by the same code, so that
  // a bad value names the report's key ("--from-report 'r.json': config: set.M").
  RequestValues request(problem_options(""));
  json problem = json::object();
  for (const char* key : {"plant", "controller", "set", "plugin-dir"})
    if (config.contains(key)) problem[key] = config[key];
  request.load_config(problem, run.what + ": config");
  run.plant = request.text("plant", "twsb");
  run.controller = request.text("controller", "");
  if (run.controller.empty()) throw UsageError(run.what + ": config has no \"controller\"");
  run.settings = problem_settings(request);
  run.plugin_dirs = request.list("plugin-dir");
  run.scenario_sources =
      strings(field(config, "scenario", json::value_t::array, run.what + ": config"),
              run.what + ": config.scenario");
  // A scenario file given relative to the folder the run started in: found from there, or
  // else beside the report (where a run writes it by default).
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (std::string& source : run.scenario_sources) {
    const std::filesystem::path file(source);
    std::error_code ec;
    if (source.ends_with(".json") && file.is_relative() && !std::filesystem::exists(file, ec) &&
        std::filesystem::exists(folder / file, ec))
      source = (folder / file).string();
  }
  if (config.contains("constraint"))
    run.constraints = strings(field(config, "constraint", json::value_t::array, run.what),
                              run.what + ": config.constraint");
  const json& scenarios = field(doc, "scenarios", json::value_t::array, run.what);
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const std::string where = run.what + ": scenarios[" + std::to_string(i) + "]";
    if (!scenarios[i].is_object()) throw UsageError(where + " is not an object");
    run.scenario_names.push_back(
        field(scenarios[i], "name", json::value_t::string, where).get<std::string>());
  }
  if (run.scenario_names.size() != run.scenario_sources.size())
    throw UsageError(run.what + ": " + std::to_string(run.scenario_names.size()) +
                     " scenarios for the " + std::to_string(run.scenario_sources.size()) +
                     " of config.scenario");
  const json& result = field(doc, "result", json::value_t::object, run.what);
  const json& best = field(result, "best", json::value_t::object, run.what + ": result");
  field(best, "gains", json::value_t::object, run.what + ": result.best");
  return run;
}

std::size_t report_scenario_index(const ReportRun& run, const std::optional<Given>& scenario) {
  if (!scenario) return 0;
  for (std::size_t i = 0; i < run.scenario_names.size(); ++i)
    if (run.scenario_names[i] == scenario->text) return i;
  throw UsageError(scenario->where + ": " + run.what + " has no scenario '" + scenario->text +
                   "' (it has: " + joined(run.scenario_names) + ")");
}

std::vector<double> report_gains(const ReportRun& run, const ParameterList& params) {
  const json& gains = run.doc["result"]["best"]["gains"];
  std::vector<double> values;
  for (const ParameterSpec& p : params) {
    const auto it = gains.find(p.name);
    if (it == gains.end() || !it->is_number())
      throw UsageError(run.what + ": result.best.gains has no number for " + p.name +
                       " (controller '" + run.controller + "')");
    values.push_back(it->get<double>());
  }
  return values;
}

std::vector<Constraint> report_constraints(const ReportRun& run) {
  std::vector<Constraint> constraints;
  for (std::size_t i = 0; i < run.constraints.size(); ++i) {
    // A margin's constraint holds for the linearized loop, not for an episode: the report's
    // stability object judges it.
    if (parse_margin_constraint(run.constraints[i], run.what)) continue;
    constraints.push_back(parse_constraint(
        run.constraints[i], run.what + ": config.constraint[" + std::to_string(i) + "]",
        /*watched=*/""));  // checked against the plant when the report's run was made
  }
  return constraints;
}

void check_report_plugins(const ReportRun& run, const PluginRegistry& registry) {
  try {
    registry.plant(run.plant);
  } catch (const UsageError& e) {
    throw UsageError(run.what + ": config.plant: " + e.what());
  }
  try {
    registry.controller(run.controller);
  } catch (const UsageError& e) {
    throw UsageError(run.what + ": config.controller: " + e.what());
  }
}

void check_same_scenario(const ReportRun& run, std::size_t index, const Problem& problem) {
  const std::string& name = run.scenario_names[index];
  const json& recorded = run.doc["scenarios"][index];
  const json built = scenario_json(problem.evaluation.cases.front().scenario, problem.shape);
  std::string differs;
  for (const auto& [key, value] : built.items())
    if (recorded.value(key, json()) != value) differs += (differs.empty() ? "" : ", ") + key;
  const json* values = nullptr;
  if (run.doc.contains("plant_values") && run.doc["plant_values"].is_object() &&
      run.doc["plant_values"].contains(name))
    values = &run.doc["plant_values"][name];
  const json built_values =
      gains_json(problem.plant_factory->parameters(), problem.plant_values.front());
  if (values && *values != built_values)
    differs += std::string(differs.empty() ? "" : ", ") + "plant_values";
  if (differs.empty()) return;
  throw UsageError(run.what + ": scenario '" + name + "' (config.scenario[" +
                   std::to_string(index) + "] '" + run.scenario_sources[index] +
                   "') no longer builds as the report ran it: its " + differs +
                   " differ (a scenario file or the plant plugin changed since)");
}

}  // namespace tuner::app
