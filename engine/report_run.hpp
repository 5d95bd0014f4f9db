#pragma once
// A tune report read back as the run it records, for `tuner simulate --from-report`: its plant,
// controller, settings, plugin folders, scenarios and best gains, each checked on the way in so
// that an error names the report and the field.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "problem_builder.hpp"
#include "request_values.hpp"
#include "tuner/constraint.hpp"

namespace tuner::app {

struct ReportRun {
  std::string what;  // "report 'r.json'": the source every error names
  std::string plant, controller;
  std::vector<Setting> settings;   // config.set (and the --duration/--dt/--theta0 shorthands)
  std::vector<Given> plugin_dirs;  // config.plugin-dir
  std::vector<std::string> scenario_names;    // the report's scenarios, in run order
  std::vector<std::string> scenario_sources;  // config.scenario: each one's name or file
  std::vector<std::string> constraints;       // config.constraint, as written
  nlohmann::json doc;                         // the whole report
};

// Reads and checks a report (not JSON, not a tune report, fields missing or of the wrong type:
// UsageError naming the file and the field).
ReportRun read_report_run(const std::string& path);

// The index of `scenario` among the report's scenarios (the first without one); throws
// UsageError listing the ones it has.
std::size_t report_scenario_index(const ReportRun& run, const std::optional<Given>& scenario);

// The report's best gains in the order of `params`; throws UsageError for a missing one.
std::vector<double> report_gains(const ReportRun& run, const ParameterList& params);

// The report's constraints (config.constraint), parsed; an error names the report's key.
std::vector<Constraint> report_constraints(const ReportRun& run);

// Throws UsageError, naming the report's key, when its plant or controller is not installed.
void check_report_plugins(const ReportRun& run, const PluginRegistry& registry);

// Throws UsageError unless the problem's one case builds the report's scenario `index` as the
// report ran it (the scenario and, when the report records them, every plant value): a scenario
// file or plugin default changed since would otherwise simulate another episode unnoticed.
void check_same_scenario(const ReportRun& run, std::size_t index, const Problem& problem);

}  // namespace tuner::app
