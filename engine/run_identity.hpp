#pragma once
// What makes two tune runs the same, written once: the identity a plan gives its run, and the
// two views of it that the run's files record. A checkpoint's header holds checkpoint_view (a
// resume and a campaign compare it: check_same_run); a report holds report_view's parts (a
// campaign compares a report it finds with the run it plans; `--config REPORT` and
// `simulate --from-report` read its config back).
#include <nlohmann/json.hpp>

namespace tuner::app {

struct RunIdentity {
  // The request as planned: identity_json (tune_request.hpp) with what planning resolved in
  // place of what was given (the whole box, every optimizer option, the iterations and
  // population, the starting rows as values).
  nlohmann::json config;
  nlohmann::json problem;    // the problem description, to_json(ProblemDescription)
  nlohmann::json optimizer;  // to_json(PluginIdentity) of the optimizer
  nlohmann::json scenarios;  // scenario_json of each scenario, in run order
  nlohmann::json plugins;    // plugin_json of the run's plant, controller and optimizer

  // The config without the time limit (it bounds one session, not the search), with the plugin
  // folders (a resume uses them unless --plugin-dir names others); the problem by kind, name,
  // version and API version of its plugins, and the optimizer: no plugin file is named, so the
  // same plugins resume wherever they are installed.
  nlohmann::json checkpoint_view() const;
  // The config without time limit and plugin folders, the scenarios, the plugins without their
  // files: what two reports of the same run share wherever they were made.
  nlohmann::json report_view() const;
};

// checkpoint_view of a run whose parts are given (a checkpoint's recorded header, read back).
nlohmann::json checkpoint_view(nlohmann::json config, nlohmann::json problem,
                               nlohmann::json optimizer);
// report_view of a report document (its config, scenarios and plugins).
nlohmann::json report_view(const nlohmann::json& report);

}  // namespace tuner::app
